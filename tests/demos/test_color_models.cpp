// color_models on real pixels: GL's per-vertex interpolation over the cube faces and the hexcone's
// triangles is the colour model itself (every covered pixel, taken back to model coordinates
// through the depth buffer, within 1 LSB of color/color_models.h); the same pixels compared with
// the wrong model are far off, so the check can fail. The L*a*b* grid's error shrinks with its
// cells; the swatch holds the calculator's bytes.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using ColorModelsDemo = DemoClass;
#include "color_models.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

struct Check {
  double max_error, mean_error, pixels;
};

Check render(const std::string& variant, const cglab::Settings& settings = {}) {
  DemoHarness h(std::make_unique<ColorModelsDemo>(), variant, settings, kSize, kSize);
  h.draw();
  return {h.metric("max_error_lsb"), h.metric("mean_error_lsb"), h.metric("compared_pixels")};
}

TEST(ColorModels, CubesAndHexconeAreTheirModelsPixelByPixel) {
  for (const char* variant : {"rgb_cube", "cmy_cube", "hsv_hexcone"}) {
    for (const auto& [rx, ry] : {std::pair{"25", "-35"}, {"35", "0"}, {"-40", "120"}, {"90", "0"}}) {
      const Check c = render(variant, {{"rot_x", rx}, {"rot_y", ry}});
      EXPECT_GT(c.pixels, 9000) << variant << " " << rx << " " << ry;
      EXPECT_LE(c.max_error, 1) << variant << " " << rx << " " << ry;
      EXPECT_LT(c.mean_error, 0.5) << variant;
    }
  }
  // With the labels on, only the pixels under them are left out.
  EXPECT_LE(render("rgb_cube", {{"labels", "on"}}).max_error, 1);
}

// The same comparison against the other cube's colours: the RGB cube is not the CMY cube.
TEST(ColorModels, TheComparisonFailsForTheWrongModel) {
  DemoHarness h(std::make_unique<ColorModelsDemo>(), "cmy_cube", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const cglab::BufferValues<float> depth = cglab::read_depth(kSize, kSize);
  const OrbitView view{kSize, kSize, 25, -35};
  long far_off = 0, covered = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double d = depth.at(x, y);
      if (d >= 1) continue;
      const Vec3 m = view.model_at(x + 0.5, y + 0.5, d);
      const cglab::color::Rgb8 wrong = cglab::color::to_bytes(
          cube_colour(false, {m.x / kCubeSide + 0.5, m.y / kCubeSide + 0.5, m.z / kCubeSide + 0.5}));
      const std::uint8_t* p = image.pixel(x, kSize - 1 - y);
      ++covered;
      far_off += std::abs(p[0] - wrong.r) > 16 || std::abs(p[1] - wrong.g) > 16 || std::abs(p[2] - wrong.b) > 16;
    }
  }
  EXPECT_GT(far_off, covered * 9 / 10);
}

TEST(ColorModels, HexconeFromAboveShowsHueAndSaturation) {
  DemoHarness h(std::make_unique<ColorModelsDemo>(), "hsv_hexcone", {{"rot_x", "90"}, {"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const OrbitView view{kSize, kSize, 90, 0};
  // The top's centre is white (S = 0), the corners the pure hues of the slide: 0° red, 120° green, 240° blue.
  // (The pixel next to the centre vertex has S of about 0.01: 252.)
  const Vec3 centre = view.window_of({0, kTop, 0});
  const std::uint8_t* white = image.pixel(int(centre.x), kSize - 1 - int(centre.y));
  for (int c = 0; c < 3; ++c) EXPECT_GE(white[c], 250);
  for (const auto& [i, rgb] : {std::pair{0, std::array{255, 0, 0}}, {2, {0, 255, 0}}, {4, {0, 0, 255}}}) {
    const Vec3 corner = hexagon_corner(i);
    const Vec3 inside = view.window_of({corner.x * 0.97, kTop, corner.z * 0.97});
    const std::uint8_t* p = image.pixel(int(inside.x), kSize - 1 - int(inside.y));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], rgb[c], 12) << "corner " << i;
  }
}

// Finer grids: a smaller mean error and fewer in-gamut pixels left out at the gamut's edge. (The
// largest error is not monotonic: a finer grid also covers more of the edge, where the colour bends
// most.)
TEST(ColorModels, LabGridErrorShrinksWithItsCells) {
  double previous_mean = 1e9, previous_missing = 1e9;
  for (const char* cells : {"8", "32", "128", "512"}) {
    DemoHarness h(std::make_unique<ColorModelsDemo>(), "lab_slice", {{"cells", cells}, {"labels", "off"}}, kSize,
                  kSize);
    h.draw();
    EXPECT_GT(h.metric("compared_pixels"), 1000) << cells;
    EXPECT_LT(h.metric("mean_error_lsb"), previous_mean) << cells;
    EXPECT_LT(h.metric("in_gamut_pixels_not_drawn"), previous_missing) << cells;
    previous_mean = h.metric("mean_error_lsb");
    previous_missing = h.metric("in_gamut_pixels_not_drawn");
    if (std::string(cells) == "512") {
      EXPECT_LE(h.metric("max_error_lsb"), 1) << "cells smaller than pixels";
    }
  }
  DemoHarness h(std::make_unique<ColorModelsDemo>(), "lab_slice", {}, kSize, kSize);
  h.draw();
  const double gamut = h.metric("gamut_fraction");
  EXPECT_GT(gamut, 0.1);
  EXPECT_LT(gamut, 0.6);
  // The variant text of lab_slice_light: far towards yellow, hardly towards blue.
  DemoHarness light(std::make_unique<ColorModelsDemo>(), "lab_slice_light", {}, kSize, kSize);
  light.draw();
  EXPECT_GT(light.metric("gamut_b_max"), 3 * -light.metric("gamut_b_min"));
  RecordProperty("L85_b_range",
                 std::to_string(light.metric("gamut_b_min")) + " " + std::to_string(light.metric("gamut_b_max")));
}

TEST(ColorModels, SwatchHoldsTheCalculatorsBytes) {
  DemoHarness h(std::make_unique<ColorModelsDemo>(), "hsv_example", {}, kSize, kSize);
  h.draw();
  EXPECT_EQ(h.metric("swatch_r"), 128);
  EXPECT_EQ(h.metric("swatch_g"), 128);
  EXPECT_EQ(h.metric("swatch_b"), 0);
  EXPECT_EQ(h.metric("c"), 0.5);
  EXPECT_EQ(h.metric("x"), 0.5);
  EXPECT_EQ(h.metric("m"), 0);
  const std::vector<std::string> lines = swatch_lines({60, 1, 0.5});
  EXPECT_NE(std::find(lines.begin(), lines.end(), "rounded, halves up: rgb=128,128,0"), lines.end());
}

// GL's own conversion of the float 0.5 to an 8-bit channel (glColor3d, no rounding by us): a fact
// of the implementation, recorded for docs/color.md.
TEST(ColorModels, GLsOwnRoundingOfHalf) {
  DemoHarness h(std::make_unique<ColorModelsDemo>(), "hsv_example", {{"labels", "off"}}, 4, 4);
  h.draw();
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3d(0.5, 127.4 / 255, 126.6 / 255);
  glRectd(-1, -1, 1, 1);
  GLubyte p[3] = {0, 0, 0};
  glReadPixels(1, 1, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ(p[1], 127);
  EXPECT_EQ(p[2], 127);
  RecordProperty("gl_byte_of_0.5", p[0]);
  EXPECT_TRUE(p[0] == 127 || p[0] == 128);
}

}  // namespace
