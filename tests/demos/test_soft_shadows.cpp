// soft_shadows on real pixels: the floor under n points of the area light is the average of n hard
// shadows, so a floor pixel must hold ((n - k)·lit + k·shadowed)/n with k the number of light
// points a box hides from the floor point under the pixel centre (accum/shadow_scene.h's hidden_points:
// the convex hull of each box's corners projected from the light point). lit and shadowed are read
// from the hard shadow of one point. Checked for 1, 24 and 66 points, on the context's own
// accumulation buffer and on the emulation; the stencil keeps every shadowed pixel darkened once.
#include <gtest/gtest.h>
#include <numbers>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using SoftShadowsDemo = DemoClass;
#include "soft_shadows.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

// The floor point seen through the window pixel position (x, y), or false where the view ray
// misses the floor.
bool floor_at(double x, double y, int width, int height, glm::dvec2& floor_point) {
  const glm::dmat4 inverse =
      glm::inverse(glm::perspective(kFovY * std::numbers::pi / 180, double(width) / height, kNear, kFar) *
                   glm::lookAt(kEye, kLookAt, glm::dvec3{0, 1, 0}));
  const glm::dvec4 far = inverse * glm::dvec4(2 * x / width - 1, 2 * y / height - 1, 1, 1);
  const glm::dvec3 dir = glm::dvec3(far) / far.w - kEye;
  if (dir.y >= 0) return false;
  const double t = -kEye.y / dir.y;
  floor_point = {kEye.x + t * dir.x, kEye.z + t * dir.z};
  return std::abs(floor_point.x) < kFloorHalf && std::abs(floor_point.y) < kFloorHalf;
}

// Whether the view ray through the pixel centre meets a box before the floor (then it shows the box).
bool box_in_front(double x, double y) {
  for (const Box& box : kBoxes) {
    std::vector<glm::dvec2> outline;  // the box's picture: the hull of its projected corners
    for (const glm::dvec3& c : corners(box)) outline.push_back(window_of(c, kSize, kSize));
    if (cglab::shadow::in_convex_hull(outline, {x, y})) return true;
  }
  return false;
}

struct Levels {
  int lit, shadowed;  // red channel of the floor in light and in a hard shadow
};

Levels hard_shadow_levels() {
  DemoHarness h(std::make_unique<SoftShadowsDemo>(), "harter_schatten", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const std::vector<glm::dvec3> light = light_points(1, 0);
  Levels levels{-1, -1};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      glm::dvec2 q;
      if (!floor_at(x + 0.5, y + 0.5, kSize, kSize, q) || box_in_front(x + 0.5, y + 0.5)) continue;
      const int red = image.pixel(x, kSize - 1 - y)[0];
      (hidden_points(light, q) ? levels.shadowed : levels.lit) = red;
    }
  }
  return levels;
}

void expect_shadow_average(const Levels& levels, const cglab::Settings& settings) {
  DemoHarness h(std::make_unique<SoftShadowsDemo>(), "weicher_schatten", settings, kSize, kSize);
  const cglab::Image image = h.draw();
  const int n = SoftShadowsDemo::passes(h.params());
  const std::vector<glm::dvec3> lights = light_points(n, h.params().num("light_size"));
  int umbra = 0, penumbra = 0, off_by_more = 0, checked = 0;
  for (int y = 0; y < kSize; y += 2) {
    for (int x = 0; x < kSize; x += 2) {
      glm::dvec2 q;
      if (!floor_at(x + 0.5, y + 0.5, kSize, kSize, q) || box_in_front(x + 0.5, y + 0.5)) continue;
      const int k = hidden_points(lights, q);
      const double want = (double(n - k) * levels.lit + double(k) * levels.shadowed) / n;
      const int got = image.pixel(x, kSize - 1 - y)[0];
      // A pixel centre within rounding of a shadow edge may fall to either side for one point.
      ASSERT_LE(std::abs(got - want), double(levels.lit - levels.shadowed) / n + 1.5)
          << n << " points, pixel " << x << "," << y << ", " << k << " hidden";
      off_by_more += std::abs(got - want) > 1.5;
      umbra += k == n;
      penumbra += k > 0 && k < n;
      ++checked;
    }
  }
  EXPECT_LE(off_by_more, checked / 100) << "at most 1% of the pixels sit on a shadow edge";
  EXPECT_GT(umbra, 30);
  if (n > 1) {
    EXPECT_GT(penumbra, 30);
  }
  EXPECT_EQ(h.metric("passes_rendered"), n);
}

TEST(SoftShadows, FloorPixelsAverageTheHardShadowsOfTheLightPoints) {
  const Levels levels = hard_shadow_levels();
  ASSERT_GE(levels.shadowed, 0);
  ASSERT_GE(levels.lit, 0);
  EXPECT_NEAR(levels.lit, kFloor[0] * 255, 1);
  EXPECT_NEAR(levels.shadowed, kFloor[0] * (1 - kDarkness) * 255, 1) << "darkened once";
  for (const char* accum : {"auto", "emulated"}) {
    expect_shadow_average(levels, {{"labels", "off"}, {"accum", accum}});
    expect_shadow_average(levels, {{"labels", "off"}, {"accum", accum}, {"passes", "66"}, {"light_size", "3"}});
  }
  expect_shadow_average(levels, {{"labels", "off"}, {"light_size", "0"}});
}

TEST(SoftShadows, WithoutStencilEachShadowedPixelIsBlendedTwice) {
  DemoHarness h(std::make_unique<SoftShadowsDemo>(), "ohne_stencil", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const std::vector<glm::dvec3> light = light_points(1, 0);
  const double once = kFloor[0] * (1 - kDarkness) * 255, twice = once * (1 - kDarkness);
  int shadowed = 0, blended_twice = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      glm::dvec2 q;
      if (!floor_at(x + 0.5, y + 0.5, kSize, kSize, q) || box_in_front(x + 0.5, y + 0.5)) continue;
      if (!hidden_points(light, q)) continue;
      const int red = image.pixel(x, kSize - 1 - y)[0];
      EXPECT_GT(std::abs(red - once), 1.5) << "darkened only once at " << x << "," << y;
      blended_twice += std::abs(red - twice) <= 1;
      ++shadowed;
    }
  }
  EXPECT_GT(shadowed, 500);
  EXPECT_GE(blended_twice, shadowed * 98 / 100) << "the faces towards and away from the light both blend";
}

TEST(SoftShadows, APointLightIsOneImageWithoutAccumulationBuffer) {
  DemoHarness point(std::make_unique<SoftShadowsDemo>(), "harter_schatten", {}, 64, 64);
  EXPECT_EQ(point.framebuffer().accum_bits, 0);
  point.draw();
  EXPECT_EQ(point.metric("passes_rendered"), 1);
  EXPECT_EQ(point.metric("accum_bits"), 0);
}

}  // namespace
