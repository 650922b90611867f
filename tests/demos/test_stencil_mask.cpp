// stencil_mask on real GL pixels, driven through its own code: pass 1 leaves exactly the star
// (a polygon computed here from the star's corners) as stencil bit 1; the stencil view is white
// exactly there; with the stencil test the scene shows inside the star and nothing outside, and
// NOTEQUAL turns that round; the metric is the star's share of the frame; the depth test decides
// which of the triangle and the disc is in front, and only then has dpfail fragments to act on.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "support/demo_harness.h"
#include "toolkit/readback.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using StencilMaskDemo = DemoClass;
#include "stencil_mask.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;
constexpr double kPixel = 2.0 / kSize;  // one pixel in the aspect ortho's units (aspect 1)

struct Point {
  double x, y;
};

// The star of shapes::star(radius, 0.42): tips at `radius`, inner corners at 0.42 radius.
std::vector<Point> star_corners(double radius) {
  std::vector<Point> p;
  for (int i = 0; i < 10; ++i) {
    const double a = std::numbers::pi / 2 + i * std::numbers::pi / 5, r = i % 2 == 0 ? radius : radius * 0.42;
    p.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return p;
}

// +1 well inside the polygon, -1 well outside, 0 within 1.5 pixels of an edge.
int side(const std::vector<Point>& poly, Point q) {
  bool inside = false;
  double nearest = 1e9;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point a = poly[i], b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t = std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    nearest = std::min(nearest, std::hypot(q.x - a.x - t * dx, q.y - a.y - t * dy));
  }
  if (nearest < 1.5 * kPixel) return 0;
  return inside ? 1 : -1;
}

Point centre_of(int x, int row) { return {(x + 0.5) * kPixel - 1, 1 - (row + 0.5) * kPixel}; }

bool black(const std::uint8_t* p) { return p[0] == 0 && p[1] == 0 && p[2] == 0; }

TEST(StencilMask, StencilBufferHoldsTheStarAndTheViewShowsIt) {
  for (const char* radius : {"0.85", "0.5"}) {
    DemoHarness h(std::make_unique<StencilMaskDemo>(), "stencil_buffer", {{"star_radius", radius}}, kSize, kSize);
    const cglab::Image image = h.draw();
    const cglab::BufferValues<std::uint8_t> stencil = cglab::read_stencil(kSize, kSize);
    const std::vector<Point> star = star_corners(std::stod(radius));
    int inside = 0;
    for (int row = 0; row < kSize; ++row) {
      for (int x = 0; x < kSize; ++x) {
        const std::uint8_t* p = image.pixel(x, row);
        const bool bit = stencil.at(x, kSize - 1 - row) & 1;
        ASSERT_EQ(p[0] == 255 && p[1] == 255 && p[2] == 255, bit)
            << "white exactly where bit 0 is 1: " << x << "," << row;
        const int s = side(star, centre_of(x, row));
        if (s != 0) {
          ASSERT_EQ(bit, s > 0) << "radius " << radius << ", pixel " << x << "," << row;
        }
        inside += s > 0;
      }
    }
    EXPECT_GT(inside, 1000);
  }
}

TEST(StencilMask, TheStencilTestShowsTheSceneOnlyInsideTheStar) {
  DemoHarness without(std::make_unique<StencilMaskDemo>(), "color_without_stencil", {}, kSize, kSize);
  const cglab::Image scene = without.draw();
  DemoHarness with(std::make_unique<StencilMaskDemo>(), "color_with_stencil", {}, kSize, kSize);
  const cglab::Image masked = with.draw();
  DemoHarness outside(std::make_unique<StencilMaskDemo>(), "color_with_stencil", {{"func", "notequal"}}, kSize, kSize);
  const cglab::Image inverted = outside.draw();
  const std::vector<Point> star = star_corners(0.85);
  for (int row = 0; row < kSize; ++row) {
    for (int x = 0; x < kSize; ++x) {
      ASSERT_FALSE(black(scene.pixel(x, row))) << "the scene covers the frame";
      const int s = side(star, centre_of(x, row));
      if (s == 0) continue;
      const cglab::Image& shown = s > 0 ? masked : inverted;
      const cglab::Image& empty = s > 0 ? inverted : masked;
      ASSERT_TRUE(std::equal(shown.pixel(x, row), shown.pixel(x, row) + 3, scene.pixel(x, row))) << x << "," << row;
      ASSERT_TRUE(black(empty.pixel(x, row))) << x << "," << row;
    }
  }
}

TEST(StencilMask, OnesFractionIsTheStarsShareOfTheFrame) {
  DemoHarness h(std::make_unique<StencilMaskDemo>(), "color_with_stencil", {}, kSize, kSize);
  h.draw();
  // Ten triangles of the fan, each with a tip, an inner corner and the angle π/5 between them.
  const double area = 10 * 0.5 * 0.85 * (0.85 * 0.42) * std::sin(std::numbers::pi / 5);
  EXPECT_NEAR(h.metric("stencil_ones_fraction"), area / 4, 0.002);
}

TEST(StencilMask, TheDepthTestDecidesWhichShapeIsInFront) {
  // A point inside both the triangle (drawn first, z 0.5) and the disc (drawn after it, z 0).
  const int x = int((-0.05 + 1) / kPixel), row = int((1 - -0.2) / kPixel);
  DemoHarness off(std::make_unique<StencilMaskDemo>(), "color_without_stencil", {}, kSize, kSize);
  const cglab::Image without_depth = off.draw();
  EXPECT_GT(without_depth.pixel(x, row)[1], 200) << "depth test off: the disc, drawn last, covers the triangle";
  DemoHarness on(std::make_unique<StencilMaskDemo>(), "color_without_stencil", {{"depth_test", "on"}}, kSize, kSize);
  const cglab::Image with_depth = on.draw();
  EXPECT_GT(with_depth.pixel(x, row)[0], 200) << "depth test on: the nearer triangle hides the disc";
  EXPECT_LT(with_depth.pixel(x, row)[1], 120);
}

TEST(StencilMask, DpfailActsOnlyWhereTheDepthTestFails) {
  // INVERT on dpfail flips bit 0 only where the disc is behind the triangle inside the star.
  const int x = int((-0.05 + 1) / kPixel), y = kSize - 1 - int((1 - -0.2) / kPixel);
  DemoHarness off(std::make_unique<StencilMaskDemo>(), "stencil_buffer", {{"dpfail", "invert"}}, kSize, kSize);
  off.draw();
  EXPECT_EQ(cglab::stencil_at(x, y) & 1, 1) << "without the depth test no fragment takes dpfail";
  DemoHarness on(std::make_unique<StencilMaskDemo>(), "stencil_buffer", {{"dpfail", "invert"}, {"depth_test", "on"}},
                 kSize, kSize);
  on.draw();
  EXPECT_EQ(cglab::stencil_at(x, y) & 1, 0) << "the disc's fragment behind the triangle inverted bit 0";
  const int disc_x = int((0.2 + 1) / kPixel), disc_y = kSize - 1 - int((1 - 0.2) / kPixel);  // star and disc only
  EXPECT_EQ(cglab::stencil_at(disc_x, disc_y) & 1, 1) << "where nothing hides the disc, dppass keeps bit 0";
}

}  // namespace
