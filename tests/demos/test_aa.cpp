// aa on real GL pixels: the exact variant draws the CPU's box-filtered image back bit for bit; every
// technique renders the same scene apart from anti-aliasing (pixels three or more pixels away from
// any edge equal the exact image within 1 LSB); each technique comes closer to the exact image than
// one sample per pixel, accumulation the closer the more passes; the memory each reports is the
// buffers it made; one sample per pixel asks for no buffer; a pass count without jitter offsets is a
// usage error; the benchmark's Pareto front.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using AaDemo = DemoClass;
#include "aa.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 128;

DemoHarness harness(const std::string& technique) {
  return DemoHarness(std::make_unique<AaDemo>(), "accumulation_8", {{"technique", technique}, {"labels", "off"}}, kSize,
                     kSize);
}

TEST(Aa, ExactVariantIsTheCpuImage) {
  DemoHarness h = harness("exact");
  const cglab::aa::BoxFiltered exact = cglab::aa::box_filter(cglab::aa::aa_test_scene(kSize, kSize));
  EXPECT_EQ(h.draw().rgb, exact.rounded().rgb);
  EXPECT_LT(h.metric("rmse_lsb"), 0.5);
}

TEST(Aa, EveryTechniqueRendersTheSameSceneAwayFromEdges) {
  const cglab::aa::BoxFiltered exact = cglab::aa::box_filter(cglab::aa::aa_test_scene(kSize, kSize));
  const cglab::Image expected = exact.rounded();
  const auto near_edge = [&](int x, int row) {
    for (int j = -2; j <= 2; ++j) {
      for (int i = -2; i <= 2; ++i) {
        const int xx = x + i, rr = row + j;
        if (xx >= 0 && rr >= 0 && xx < kSize && rr < kSize && exact.is_edge(xx, rr)) return true;
      }
    }
    return false;
  };
  const double none_rmse = [&] {
    DemoHarness h = harness("none");
    h.draw();
    return h.metric("rmse_lsb");
  }();
  for (const char* technique : {"none", "accumulation", "ssaa", "msaa", "post_aa", "msaa_post_aa"}) {
    DemoHarness h = harness(technique);
    const cglab::Image frame = h.draw();
    int checked = 0, off = 0;
    for (int row = 0; row < kSize; ++row) {
      for (int x = 0; x < kSize; ++x) {
        if (near_edge(x, row)) continue;
        ++checked;
        for (int c = 0; c < 3; ++c) off += std::abs(frame.pixel(x, row)[c] - expected.pixel(x, row)[c]) > 1;
      }
    }
    EXPECT_GT(checked, kSize * kSize / 3) << technique;  // 47 % of the pixels at 128x128
    EXPECT_EQ(off, 0) << technique;
    if (std::string(technique) != "none") {
      EXPECT_LT(h.metric("rmse_lsb"), none_rmse) << technique;
    }
  }
}

TEST(Aa, OneSamplePerPixelAsksForNoBuffer) {
  DemoHarness h = harness("none");
  EXPECT_EQ(h.demo().needs(h.params()), cglab::FramebufferNeeds{});
  h.draw();
  EXPECT_EQ(h.metric("memory_bytes"), 0);
  EXPECT_EQ(h.metric("touched_pixels"), 0);
}

TEST(Aa, MorePassesComeCloserToTheExactImage) {
  double last = 1e9;
  for (const char* passes : {"2", "8", "66"}) {
    DemoHarness h(std::make_unique<AaDemo>(), "accumulation_8", {{"passes", passes}, {"labels", "off"}}, kSize, kSize);
    h.draw();
    EXPECT_EQ(h.metric("passes"), std::stoi(passes));
    EXPECT_LT(h.metric("rmse_lsb"), last) << passes;
    last = h.metric("rmse_lsb");
  }
}

TEST(Aa, MemoryIsTheBuffersEachTechniqueMakes) {
  const double pixels = double(kSize) * kSize;
  DemoHarness ssaa = harness("ssaa");  // factor 4: 16 RGBA8 sub-pixels per pixel
  ssaa.draw();
  EXPECT_EQ(ssaa.metric("memory_bytes"), pixels * 16 * 4);
  DemoHarness msaa = harness("msaa");
  msaa.draw();
  const double samples = msaa.metric("memory_bytes") / (pixels * 4);
  EXPECT_GE(samples, 4);  // GL_RENDERBUFFER_SAMPLES: at least the 4 asked for
  DemoHarness both = harness("msaa_post_aa");
  both.draw();
  // The multisampled buffer, the post filter's RGBA8 copy of the frame and its 8-bit stencil.
  EXPECT_EQ(both.metric("memory_bytes"), pixels * (samples * 4 + 4 + 1));
  EXPECT_GT(both.metric("touched_pixels"), 0);
  EXPECT_LT(both.metric("touched_pixels"), pixels / 2);
  DemoHarness accumulation = harness("accumulation");
  accumulation.draw();
  // Four channels of 16 bits (OSMesa's native buffer) or of 32-bit floats (the emulation).
  const double bytes_per_pixel = accumulation.metric("memory_bytes") / pixels;
  EXPECT_TRUE(bytes_per_pixel == 8 || bytes_per_pixel == 16) << bytes_per_pixel;
}

TEST(Aa, PassesWithoutJitterOffsetsAreAUsageError) {
  EXPECT_THROW(DemoHarness(std::make_unique<AaDemo>(), "accumulation_8", {{"passes", "5"}}, kSize, kSize),
               cglab::UsageError);
}

TEST(Aa, ParetoFrontKeepsWhatNothingBeatsInTimeAndError) {
  // (ms, error): the second is beaten by the first in both, the fourth ties the third's time with
  // a larger error; the last is slower but closer than all.
  EXPECT_EQ(cglab::aa::pareto_front({{1, 10}, {2, 11}, {3, 5}, {3, 6}, {9, 1}}),
            (std::vector<bool>{true, false, true, false, true}));
  EXPECT_EQ(cglab::aa::pareto_front({{1, 1}, {1, 1}}), (std::vector<bool>{true, true}));  // equals beat neither
}

}  // namespace
