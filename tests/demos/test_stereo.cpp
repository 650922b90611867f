// stereo on real GL pixels: in the anaglyph each card's cyan (right-eye) picture is shifted from
// its red (left-eye) picture by the off-axis projection's parallax e·(1 - c/z): zero on the convergence plane,
// crossed in front, uncrossed behind. glColorMask keeps the eyes apart: the anaglyph's red channel
// is exactly the left eye's picture, its green and blue exactly the right eye's.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using StereoDemo = DemoClass;
#include "stereo.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

TEST(Stereo, AnaglyphParallaxIsSeparationTimesOneMinusConvergenceOverDistance) {
  for (const auto& [separation, convergence] : {std::pair{0.3, 6.0}, {0.5, 6.0}, {0.3, 3.5}, {0.2, 12.0}}) {
    DemoHarness h(std::make_unique<StereoDemo>(), "anaglyph",
                  {{"eye_separation", std::to_string(separation)}, {"convergence", std::to_string(convergence)}}, kSize,
                  kSize);
    const cglab::Image image = h.draw();
    for (int card = 0; card < 3; ++card) {
      const double z = kCardDistance[card];
      const double window_width = 2 * convergence * std::tan(kFovY / 2);  // the convergence plane, aspect 1
      const double want = separation * (1 - convergence / z) / window_width * kSize;
      const double got = measured_parallax_px(image, card);
      EXPECT_NEAR(got, want, 0.75) << "card at z=" << z << ", e=" << separation << ", c=" << convergence;
      if (z == convergence) {
        EXPECT_NEAR(got, 0, 0.1) << "on the convergence plane both eyes agree";
      }
    }
  }
}

TEST(Stereo, ColorMaskKeepsTheEyesInTheirChannels) {
  DemoHarness anaglyph(std::make_unique<StereoDemo>(), "anaglyph", {}, kSize, kSize);
  const cglab::Image both = anaglyph.draw();
  DemoHarness left(std::make_unique<StereoDemo>(), "left_eye", {}, kSize, kSize);
  const cglab::Image left_image = left.draw();
  DemoHarness right(std::make_unique<StereoDemo>(), "right_eye", {}, kSize, kSize);
  const cglab::Image right_image = right.draw();
  long red_differs = 0, cyan_differs = 0;
  for (size_t i = 0; i < both.rgb.size(); i += 3) {
    red_differs += both.rgb[i] != left_image.rgb[i];
    cyan_differs += both.rgb[i + 1] != right_image.rgb[i + 1] || both.rgb[i + 2] != right_image.rgb[i + 2];
  }
  EXPECT_EQ(red_differs, 0);
  EXPECT_EQ(cyan_differs, 0) << "the depth clear between the eyes lets the right eye draw everything";
}

TEST(Stereo, MetricsReportTheMeasuredAndPredictedParallax) {
  DemoHarness h(std::make_unique<StereoDemo>(), "anaglyph", {}, kSize, kSize);
  h.draw();
  EXPECT_EQ(h.metric("stereo_buffers"), 0) << "headless contexts have no stereo buffer";
  EXPECT_LT(h.metric("near_card_parallax_px"), -5) << "crossed in front of the convergence plane";
  EXPECT_GT(h.metric("far_card_parallax_px"), 5) << "uncrossed behind it";
  for (const char* card : {"near_card", "middle_card", "far_card"}) {
    EXPECT_NEAR(h.metric(std::string(card) + "_parallax_px"), h.metric(std::string(card) + "_predicted_px"), 0.75);
  }
}

// What the headless contexts can show of "stereo where offered": the demo asks for it, gets none,
// and draws the anaglyph instead (the window's fallback to mono is checked in tests/cli).
TEST(Stereo, AsksForStereoAndDrawsTheAnaglyphWithoutIt) {
  DemoHarness h(std::make_unique<StereoDemo>(), "anaglyph", {}, kSize, kSize);
  EXPECT_TRUE(StereoDemo().needs(h.params()).stereo_if_offered);
  const cglab::Image image = h.draw();
  ASSERT_FALSE(h.framebuffer().stereo);
  EXPECT_EQ(h.metric("stereo_buffers"), 0);
  long red_only = 0, cyan_only = 0;  // the near and far cards' fringes
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    const bool red = image.rgb[i] > 128, cyan = image.rgb[i + 1] > 128 && image.rgb[i + 2] > 128;
    red_only += red && !cyan;
    cyan_only += cyan && !red;
  }
  EXPECT_GT(red_only, 50);
  EXPECT_GT(cyan_only, 50);
}

}  // namespace
