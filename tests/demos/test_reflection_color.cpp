// reflection_color on real pixels: where a sphere's normal faces the light, GL's lighting gives
// exactly L·R per channel (the surface's colour under white light is its reflection coefficients);
// each bar is the light L_c split into the reflected L_c·R_c and the absorbed L_c·(1 − R_c), so
// under white light A + R fills the bar.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using ReflectionColorDemo = DemoClass;
#include "reflection_color.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::window_pixel;
constexpr int kSize = 256;

TEST(ReflectionColor, SphereFacingTheLightIsLightTimesReflection) {
  for (const char* variant : {"white_light", "red_light", "green_light", "yellow_light", "dim_white"}) {
    DemoHarness h(std::make_unique<ReflectionColorDemo>(), variant, {{"labels", "off"}}, kSize, kSize);
    const cglab::Image image = h.draw();
    const auto l = ReflectionColor::light(h.params());
    const auto s = ReflectionColor::surfaces(h.params());
    for (size_t i = 0; i < s.size(); ++i) {
      const Column c = column(int(i), int(s.size()), kSize, kSize);
      const std::uint8_t* p = window_pixel(image, int(c.cx), int(c.cy));
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(p[ch], 255 * l[ch] * s[i].reflect[ch], 1.0) << variant << " " << s[i].name << " channel " << ch;
      }
    }
    EXPECT_LE(h.metric("centre_max_error_lsb"), 1) << variant;
    EXPECT_LE(h.metric("bar_max_error_pixels"), 0.5) << variant;
  }
}

TEST(ReflectionColor, UnderWhiteLightTheColourIsTheCoefficients) {
  DemoHarness h(std::make_unique<ReflectionColorDemo>(), "white_light", {{"labels", "off"}}, kSize, kSize);
  h.draw();
  for (const Surface& s : ReflectionColor::surfaces(h.params())) {
    for (int ch = 0; ch < 3; ++ch) {
      // Within one 8-bit step: the centre pixel lies between vertices, whose normals tilt by a few degrees.
      EXPECT_NEAR(h.metric(std::string(s.name) + "_seen_" + "rgb"[ch]), s.reflect[ch], 1.0 / 255 + 1e-9) << s.name;
    }
  }
}

TEST(ReflectionColor, ColouredLightLeavesOnlyItsChannels) {
  DemoHarness h(std::make_unique<ReflectionColorDemo>(), "red_light", {{"labels", "off"}}, kSize, kSize);
  h.draw();
  for (const char* name : {"red", "green", "yellow", "white"}) {
    EXPECT_EQ(h.metric(std::string(name) + "_seen_g"), 0) << name;
    EXPECT_EQ(h.metric(std::string(name) + "_seen_b"), 0) << name;
  }
  EXPECT_LT(h.metric("green_seen_r"), 0.16) << "the green surface is almost black in red light";
  EXPECT_GT(h.metric("white_seen_r"), 0.89) << "white looks red";
}

TEST(ReflectionColor, AbsorbedPlusReflectedFillsEachBarUnderWhiteLight) {
  DemoHarness h(std::make_unique<ReflectionColorDemo>(), "white_light", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const auto s = ReflectionColor::surfaces(h.params());
  for (size_t i = 0; i < s.size(); ++i) {
    const Rect area = column(int(i), int(s.size()), kSize, kSize).bars;
    for (int ch = 0; ch < 3; ++ch) {
      const Rect b = bar(area, ch);
      int reflected = 0, absorbed = 0, other = 0;
      for (int y = b.y; y < b.y + b.height; ++y) {
        const std::uint8_t* p = window_pixel(image, b.x + b.width / 2, y);
        const bool channel = p[ch] == 255 && p[(ch + 1) % 3] == 0 && p[(ch + 2) % 3] == 0;
        const bool dark = p[0] == p[1] && p[1] == p[2] && p[0] < 40;
        reflected += channel;
        absorbed += dark;
        other += !channel && !dark;
      }
      EXPECT_EQ(other, 0) << "under white light no part of a bar is left without light";
      EXPECT_EQ(reflected + absorbed, b.height);
      EXPECT_NEAR(reflected, s[i].reflect[ch] * b.height, 0.5 + 1e-9) << s[i].name << " " << ch;
      EXPECT_NEAR(absorbed, (1 - s[i].reflect[ch]) * b.height, 0.5 + 1e-9) << s[i].name << " " << ch;
    }
  }
}

}  // namespace
