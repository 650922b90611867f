// color/model_pictures.h on the CPU alone: the orbit view undoes itself, the cube and hexcone
// colours at their corners, the L*a*b* grid draws only in-gamut cells, and a frame painted with the
// model's colours has no error while one wrong pixel is found (and left out under a label).
#include <gtest/gtest.h>

#include <cmath>

#include "color/model_pictures.h"

namespace cglab {
namespace {

Image blank(int width, int height) { return {width, height, std::vector<std::uint8_t>(size_t(width) * height * 3)}; }
std::uint8_t* window_pixel(Image& image, int x, int y) { return image.pixel(x, image.height - 1 - y); }

TEST(ModelPictures, TheOrbitViewTakesWindowPointsBackToTheModel) {
  const color::OrbitView view{320, 200, 25, -35};
  for (const color::Vec3 m : {color::Vec3{0.3, -0.2, 0.1}, color::Vec3{-0.42, 0.42, -0.42}, color::Vec3{0, 0.5, 0}}) {
    const color::Vec3 w = view.window_of(m), back = view.model_at(w.x, w.y, w.z);
    EXPECT_NEAR(back.x, m.x, 1e-12);
    EXPECT_NEAR(back.y, m.y, 1e-12);
    EXPECT_NEAR(back.z, m.z, 1e-12);
    EXPECT_GE(w.z, 0);
    EXPECT_LE(w.z, 1);
  }
  EXPECT_TRUE(view.faces_eye({0, 0, 1}));
  EXPECT_FALSE(view.faces_eye({0, 0, -1}));
}

TEST(ModelPictures, CornersHaveTheModelsColours) {
  for (int k = 0; k < 8; ++k) {
    const color::Vec3 c = color::corner_coordinates(k);
    const color::Rgb rgb = color::cube_colour(false, c), cmy = color::cube_colour(true, c);
    EXPECT_EQ(rgb.r + cmy.r, 1);  // C = 1 - R
    EXPECT_EQ(rgb.g + cmy.g, 1);
    EXPECT_EQ(rgb.b + cmy.b, 1);
  }
  for (int i = 0; i < 6; ++i) {  // the rim: S = V = 1 at hue 60°·i
    const color::Rgb rim = color::hexcone_colour(color::hexagon_corner(i)), hue = color::hsv_to_rgb({60.0 * i, 1, 1});
    EXPECT_NEAR(rim.r, hue.r, 1e-9) << i;
    EXPECT_NEAR(rim.g, hue.g, 1e-9) << i;
    EXPECT_NEAR(rim.b, hue.b, 1e-9) << i;
  }
  const color::Rgb apex = color::hexcone_colour({0, color::kApex, 0}), top = color::hexcone_colour({0, color::kTop, 0});
  EXPECT_EQ(apex.r + apex.g + apex.b, 0);
  EXPECT_EQ(top.r + top.g + top.b, 3);
}

TEST(ModelPictures, TheLabGridDrawsOnlyCellsInsideSrgb) {
  const color::LabGrid grid(50, 16);
  int drawn = 0;
  for (int j = 0; j < grid.cells; ++j) {
    for (int i = 0; i < grid.cells; ++i) {
      if (!grid.cell_drawn(i, j)) continue;
      ++drawn;
      EXPECT_TRUE(color::in_gamut(grid.vertex[size_t(j) * (grid.cells + 1) + i]));
    }
  }
  EXPECT_GT(drawn, 0);
  EXPECT_LT(drawn, grid.cells * grid.cells);  // a* and b* of ±110 reach outside sRGB at L* = 50
}

TEST(ModelPictures, AFramePaintedFromTheModelHasNoErrorAndAWrongPixelIsFound) {
  const int width = 96, height = 64;
  Image image = blank(width, height);
  std::vector<float> depth(size_t(width) * height, 1.0f);
  // The cube's front face z = +side/2 (seen at rot 0, 0 from the eye) painted with its colours.
  const color::OrbitView front{width, height, 0, 0};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const color::Vec3 m = front.model_at(x + 0.5, y + 0.5, 0.5);
      if (std::abs(m.x) > color::kCubeSide / 2 || std::abs(m.y) > color::kCubeSide / 2) continue;
      const color::Vec3 on_face{m.x, m.y, color::kCubeSide / 2};
      depth[size_t(y) * width + x] = float(front.window_of(on_face).z);
      const color::Rgb8 c = color::to_bytes(
          color::cube_colour(false, {on_face.x / color::kCubeSide + 0.5, on_face.y / color::kCubeSide + 0.5, 1}));
      window_pixel(image, x, y)[0] = std::uint8_t(c.r);
      window_pixel(image, x, y)[1] = std::uint8_t(c.g);
      window_pixel(image, x, y)[2] = std::uint8_t(c.b);
    }
  }
  const auto none = [](int, int) { return false; };
  const color::ErrorSum right = color::compare_solid(image, depth, "rgb_cube", front, none);
  EXPECT_GT(right.count, 500);
  EXPECT_LE(right.max, 1);  // the float depth's rounding moves a point by far less than a colour step
  window_pixel(image, width / 2, height / 2)[1] ^= 0x40;
  EXPECT_EQ(color::compare_solid(image, depth, "rgb_cube", front, none).max, 64);
  EXPECT_EQ(color::compare_solid(image, depth, "rgb_cube", front,
                                 [&](int x, int y) { return x == width / 2 && y == height / 2; })
                .max,
            right.max);
}

}  // namespace
}  // namespace cglab
