// motion_blur on real pixels: the exercise's processing steps average the scene at n instants of
// the shutter interval. So a pixel the blades pass over must hold ((n - k)·background + k·blade)/n
// with k the number of instants at which its centre lies on a blade (the demo's own instant() and
// on_blade()), on the context's own accumulation buffer and on the emulation; the static stand
// and scale are the same as in one image; a scene that does not move is one image.
#include <gtest/gtest.h>
#include <numbers>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using MotionBlurDemo = DemoClass;
#include "motion_blur.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;
constexpr double kEdge = 2.0 / kSize / 50;  // 1/50 pixel in scene units

// Whether the scene point p (use_aspect_ortho units) lies on a blade of the fan turned by `angle`,
// each blade grown by `grow` on every side (negative: shrunk).
bool on_blade(glm::dvec2 p, double angle, double grow) {
  const glm::dvec2 d = p - kHub;
  for (int b = 0; b < kBlades; ++b) {
    const double a = (angle + 90 + 360.0 * b / kBlades) * std::numbers::pi / 180;
    const double along = d.x * std::cos(a) + d.y * std::sin(a), across = -d.x * std::sin(a) + d.y * std::cos(a);
    if (along > kBladeInner - grow && along < kBladeOuter + grow && std::abs(across) < kBladeHalfWidth + grow) {
      return true;
    }
  }
  return false;
}

// The scene point (use_aspect_ortho units) at the centre of window pixel (x, y), y up.
glm::dvec2 scene_of(int x, int y) { return {(x + 0.5) / kSize * 2 - 1, (y + 0.5) / kSize * 2 - 1}; }

void expect_time_average(const cglab::Settings& settings, double t0) {
  DemoHarness h(std::make_unique<MotionBlurDemo>(), "bewegungsunschaerfe", settings, kSize, kSize);
  const cglab::Image image = h.draw(t0);
  const int n = MotionBlurDemo::passes(h.params());
  const double speed = h.params().num("speed"), shutter = h.params().num("shutter");
  const int background = int(std::lround(kBackground[0] * 255)), blade = int(std::lround(kBlade[0] * 255));
  int partial = 0, checked = 0;
  for (int y = 0; y < kSize; y += 3) {
    for (int x = 0; x < kSize; x += 3) {
      const glm::dvec2 p = scene_of(x, y);
      const double r = glm::length(p - kHub);
      if (r < kHubRadius + 0.02 || r > kBladeOuter + 0.02 || std::abs(p.x - kHub.x) < 0.06) continue;  // hub, stand
      // k counted with the blades shrunk and grown by 1/50 pixel: the rasteriser snaps vertices to
      // 1/256 pixel, so a pixel centre that close to an edge may fall on either side.
      int k_least = 0, k_most = 0;
      for (int i = 0; i < n; ++i) {
        const double angle = fan_angle(speed, instant(t0, shutter, i, n));
        k_least += on_blade(p, angle, -kEdge);
        k_most += on_blade(p, angle, kEdge);
      }
      const int got = image.pixel(x, kSize - 1 - y)[0];
      const double least = (double(n - k_least) * background + double(k_least) * blade) / n;
      const double most = (double(n - k_most) * background + double(k_most) * blade) / n;
      ASSERT_GE(got, least - 1.0) << n << " instants, pixel " << x << "," << y << ": on a blade at " << k_least;
      ASSERT_LE(got, most + 1.0) << n << " instants, pixel " << x << "," << y << ": on a blade at " << k_most;
      const int k = k_least;
      partial += k > 0 && k < n;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  if (n > 1) {
    EXPECT_GT(partial, 50) << "the blades smear";
  }
  EXPECT_EQ(h.metric("passes_rendered"), n);
}

TEST(MotionBlur, PixelsAverageTheInstantsOfTheShutterInterval) {
  for (const char* accum : {"auto", "emulated"}) {
    expect_time_average({{"labels", "off"}, {"accum", accum}}, 0);
    expect_time_average({{"labels", "off"}, {"accum", accum}, {"passes", "4"}}, 0.4);
    expect_time_average({{"labels", "off"}, {"accum", accum}, {"passes", "48"}, {"shutter", "0.75"}}, 0);
  }
  expect_time_average({{"labels", "off"}, {"passes", "1"}}, 0.1);
}

TEST(MotionBlur, StaticPartsStaySharp) {
  DemoHarness one(std::make_unique<MotionBlurDemo>(), "ein_zeitpunkt", {{"labels", "off"}}, kSize, kSize);
  DemoHarness blurred(std::make_unique<MotionBlurDemo>(), "bewegungsunschaerfe", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image a = one.draw(), b = blurred.draw();
  int compared = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const glm::dvec2 p = scene_of(x, y);
      const double r = glm::length(p - kHub);
      const bool stand = std::abs(p.x - kHub.x) < 0.06 && p.y < kHub.y - kBladeOuter - 0.02;
      const bool scale = r > kBladeOuter + 0.03;
      if (!stand && !scale) continue;
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(a.pixel(x, kSize - 1 - y)[c], b.pixel(x, kSize - 1 - y)[c], 1) << x << "," << y;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(MotionBlur, AStaticSceneIsOneImageWithoutAccumulationBuffer) {
  for (const cglab::Settings& s : {cglab::Settings{{"speed", "0"}}, cglab::Settings{{"shutter", "0"}}}) {
    DemoHarness h(std::make_unique<MotionBlurDemo>(), "bewegungsunschaerfe", s, 64, 64);
    EXPECT_EQ(h.framebuffer().accum_bits, 0);
    h.draw();
    EXPECT_EQ(h.metric("passes_rendered"), 1);
    EXPECT_EQ(h.metric("accum_bits"), 0) << "no glAccum at all";
  }
  DemoHarness moving(std::make_unique<MotionBlurDemo>(), "bewegungsunschaerfe", {}, 64, 64);
  moving.draw();
  EXPECT_EQ(moving.metric("passes_rendered"), 16);
}

}  // namespace
