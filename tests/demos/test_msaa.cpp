// msaa on real GL pixels: the resolve averages the samples — along the bar's near-horizontal edge
// every pixel is (k·bar + (4-k)·background)/4 for a whole k, and all five levels occur; with
// GL_MULTISAMPLE disabled every sample takes the centre's value and the resolve gives the picture of
// one sample per pixel, bit for bit; the shader runs about once per pixel while the occlusion query
// counts 4 samples (SSAA 2x2 shades every one of them); more samples than GL_MAX_SAMPLES is a
// runtime error; one sample asks for no buffer.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using MsaaDemo = DemoClass;
#include "msaa.cpp"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using SsaaDemo = DemoClass;
#include "ssaa.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 128;

DemoHarness harness(const cglab::Settings& settings) {
  cglab::Settings s = settings;
  s.emplace_back("labels", "off");
  return DemoHarness(std::make_unique<MsaaDemo>(), "msaa_4", s, kSize, kSize);
}

TEST(Msaa, ResolveAveragesFourSamplesAlongTheBarsEdge) {
  DemoHarness h = harness({});
  const cglab::Image frame = h.draw();
  const cglab::aa::FlatScene scene = cglab::aa::aa_test_scene(kSize, kSize);
  const cglab::aa::FlatPolygon& bar = scene.polygons[scene.polygons.size() - 2];
  const cglab::aa::Point a = bar.vertices[0], b = bar.vertices[1];  // the lower edge
  std::set<int> levels;
  for (int x = int(a.x) + 2; x < int(b.x) - 2; ++x) {
    const double y_edge = a.y + (b.y - a.y) * (x + 0.5 - a.x) / (b.x - a.x);
    for (int y = int(y_edge) - 1; y <= int(y_edge) + 1; ++y) {
      const std::uint8_t* p = frame.pixel(x, kSize - 1 - y);
      const double k = 4.0 * (p[1] - scene.background[1]) / (bar.colour[1] - scene.background[1]);
      EXPECT_NEAR(k, std::round(k), 4.0 / std::abs(bar.colour[1] - scene.background[1]) * 1.01)
          << "pixel " << x << "," << y << ": green " << int(p[1]);
      for (int c = 0; c < 3; ++c) {
        const double expected = (std::round(k) * bar.colour[c] + (4 - std::round(k)) * scene.background[c]) / 4;
        EXPECT_NEAR(p[c], expected, 1.01) << "pixel " << x << "," << y << " channel " << c;
      }
      levels.insert(int(std::round(k)));
    }
  }
  EXPECT_EQ(levels.size(), 5u);
}

TEST(Msaa, MultisampleDisabledResolvesToOneSamplePerPixel) {
  DemoHarness disabled = harness({{"multisample", "off"}});
  DemoHarness single = harness({{"samples", "1"}});
  const cglab::Image a = disabled.draw(), b = single.draw();
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_NEAR(disabled.metric("samples_per_polygon_pixel"), 1, 0.05);
}

TEST(Msaa, ShadesOncePerPixelWhereSupersamplingShadesEverySample) {
  DemoHarness msaa = harness({});
  msaa.draw();
  EXPECT_NEAR(msaa.metric("samples_per_polygon_pixel"), 4, 0.1) << "the occlusion query counts samples";
  if (msaa.metric("shader_invocations") < 0) GTEST_SKIP() << "no GL_ARB_pipeline_statistics_query";
  DemoHarness ssaa(std::make_unique<SsaaDemo>(), "ssaa_2x2", {{"labels", "off"}}, kSize, kSize);
  ssaa.draw();
  const double msaa_per_pixel = msaa.metric("invocations_per_polygon_pixel");
  const double ssaa_per_pixel = ssaa.metric("shader_invocations") / ssaa.metric("polygon_pixels");
  EXPECT_GT(ssaa_per_pixel, 3.5) << "SSAA 2x2 shades all four sub-pixels";
  EXPECT_LT(msaa_per_pixel, 0.75 * ssaa_per_pixel)
      << "MSAA shades once per pixel (plus what the driver's blocks along the edges add)";
}

TEST(Msaa, MoreSamplesThanTheContextHasIsAnError) {
  DemoHarness h = harness({{"samples", "32"}});
  try {
    h.draw();
    FAIL() << "32 samples rendered";
  } catch (const cglab::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("GL_MAX_SAMPLES"), std::string::npos) << e.what();
  }
}

TEST(Msaa, OneSampleAsksForNoBuffer) {
  DemoHarness h = harness({{"samples", "1"}});
  EXPECT_EQ(h.demo().needs(h.params()), cglab::FramebufferNeeds{});
  h.draw();
  EXPECT_EQ(h.metric("memory_bytes"), 0);
}

}  // namespace
