// fragment_tests on real GL pixels, driven through its own code: at points chosen from the scene's
// geometry the stencil holds what the stages let through (0 where the scissor or the alpha test
// rejected the probe, 1 where it reached the stencil test, 2 on the stripe, where it failed it and
// sfail counted), and the colour is the checkerboard, the occluder or the probe blended with
// alpha over what is behind it, as each variant switches a stage off; the scissor test keeps the
// stencil untouched only while it is on (it comes first), and dithering changes no byte here, as
// the demo's text says.
#include <gtest/gtest.h>

#include <cmath>

#include "support/demo_harness.h"
#include "toolkit/readback.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using FragmentTestsDemo = DemoClass;
#include "fragment_tests.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

struct Rgb {
  double r, g, b;
};
const Rgb kProbe{1.0, 0.45, 0.05}, kOccluder{0.15, 0.25, 0.85}, kDarkTile{0.30, 0.55, 0.55};

// The window pixel whose centre is nearest to NDC (x, y).
int px(double ndc) { return int((ndc + 1) / 2 * kSize); }

void expect_colour(const cglab::Image& image, double x, double y, Rgb want, const std::string& what) {
  const std::uint8_t* p = image.pixel(px(x), kSize - 1 - px(y));
  EXPECT_NEAR(p[0], 255 * want.r, 2) << what;
  EXPECT_NEAR(p[1], 255 * want.g, 2) << what;
  EXPECT_NEAR(p[2], 255 * want.b, 2) << what;
}

// The probe's alpha at the centre of the pixel column of x, blended over `under`.
Rgb blended(double x, Rgb under) {
  const double centre = (px(x) + 0.5) / kSize * 2 - 1, a = (centre - kProbeLeft) / (kProbeRight - kProbeLeft);
  return {a * kProbe.r + (1 - a) * under.r, a * kProbe.g + (1 - a) * under.g, a * kProbe.b + (1 - a) * under.b};
}

int stencil(double x, double y) { return cglab::stencil_at(px(x), px(y)); }

TEST(FragmentTests, StencilCountsWhatReachedTheStencilTest) {
  DemoHarness h(std::make_unique<FragmentTestsDemo>(), "all_stages_stencil", {}, kSize, kSize);
  h.draw();
  EXPECT_EQ(stencil(-0.6, 0), 0) << "alpha <= 0.25: rejected before the stencil test";
  EXPECT_EQ(stencil(0.05, 0), 1) << "passed, counted by dppass";
  EXPECT_EQ(stencil(0.35, 0), 1) << "behind the occluder: failed the depth test, counted by dpfail";
  EXPECT_EQ(stencil(-0.2, 0), 2) << "on the stripe: failed EQUAL 0, counted by sfail";
  EXPECT_EQ(stencil(-0.2, 0.8), 1) << "the stripe above the probe";
  EXPECT_EQ(stencil(0.85, 0), 0) << "right of the scissor box";
  EXPECT_EQ(stencil(0.05, 0.45), 0) << "above the scissor box";
  const double total =
      h.metric("pixels_with_stencil_0") + h.metric("pixels_with_stencil_1") + h.metric("pixels_with_stencil_2");
  EXPECT_EQ(total, kSize * kSize);
}

TEST(FragmentTests, WithoutTheAlphaTestTheTransparentEndReachesTheStencil) {
  DemoHarness h(std::make_unique<FragmentTestsDemo>(), "no_alpha_test_stencil", {}, kSize, kSize);
  h.draw();
  EXPECT_EQ(stencil(-0.6, 0), 1);
}

TEST(FragmentTests, ColoursOfEveryStageCombination) {
  DemoHarness all(std::make_unique<FragmentTestsDemo>(), "all_stages", {}, kSize, kSize);
  const cglab::Image image = all.draw();
  expect_colour(image, 0.35, 0.05, kOccluder, "behind the occluder: the occluder");
  expect_colour(image, 0.05, 0.05, blended(0.05, kDarkTile), "the probe blended over a dark tile");
  expect_colour(image, -0.2 + 0.03, 0.05, {0.85, 0.82, 0.70}, "the stripe: no probe, a light tile");
  expect_colour(image, -0.7 + 0.05, 0.05, {0.85, 0.82, 0.70}, "alpha-rejected: a light tile");

  DemoHarness no_depth(std::make_unique<FragmentTestsDemo>(), "no_depth_test", {}, kSize, kSize);
  expect_colour(no_depth.draw(), 0.35, 0.05, blended(0.35, kOccluder), "without depth test: blended over it");

  DemoHarness no_blend(std::make_unique<FragmentTestsDemo>(), "no_blend", {}, kSize, kSize);
  expect_colour(no_blend.draw(), 0.05, 0.05, kProbe, "without blending: opaque orange");

  DemoHarness no_stencil(std::make_unique<FragmentTestsDemo>(), "no_stencil_test", {}, kSize, kSize);
  expect_colour(no_stencil.draw(), -0.2 + 0.03, 0.05, blended(-0.17, {0.85, 0.82, 0.70}), "the stripe is drawn");

  DemoHarness no_scissor(std::make_unique<FragmentTestsDemo>(), "no_scissor_test", {}, kSize, kSize);
  expect_colour(no_scissor.draw(), 0.85, 0.05, blended(0.85, {0.85, 0.82, 0.70}), "right of where the box was");
}

TEST(FragmentTests, WithoutTheScissorTestTheRightEndReachesTheStencil) {
  DemoHarness h(std::make_unique<FragmentTestsDemo>(), "all_stages_stencil", {{"scissor_test", "off"}}, kSize, kSize);
  h.draw();
  EXPECT_EQ(stencil(0.85, 0), 1) << "right of where the box was: now counted";
  EXPECT_EQ(stencil(0.05, 0.45), 1) << "above where the box was: now counted";
}

TEST(FragmentTests, DitheringChangesNoByteOnThese8BitBuffers) {
  DemoHarness on(std::make_unique<FragmentTestsDemo>(), "all_stages", {}, kSize, kSize);
  const cglab::Image with = on.draw();
  DemoHarness off(std::make_unique<FragmentTestsDemo>(), "all_stages", {{"dither", "off"}}, kSize, kSize);
  EXPECT_EQ(off.draw().rgb, with.rgb);
}

}  // namespace
