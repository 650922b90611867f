// color/halftone_picture.h on the CPU alone: pattern tiles and a dithered row painted from the
// model pass every check, and one flipped pixel fails it.
#include <gtest/gtest.h>

#include <cmath>

#include "color/halftone_picture.h"

namespace cglab {
namespace {

Image blank(int width, int height) { return {width, height, std::vector<std::uint8_t>(size_t(width) * height * 3)}; }
std::uint8_t* window_pixel(Image& image, int x, int y) { return image.pixel(x, image.height - 1 - y); }

TEST(HalftonePicture, AFramePaintedFromTheModelPassesAndAFlippedPixelFails) {
  const int width = 256, height = 256, n = 4, zoom = 3;
  Image patterns = blank(width, height);
  const halftone::DitherMatrix m = halftone::dither_matrix(n);
  const halftone::PatternGrid grid = halftone::pattern_grid(n, zoom, width, height);
  const int t = color::text_pixels(height);
  for (int k = 0; k <= n * n; ++k) {
    const color::Rect r = grid.tile(k, width, height, t);
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        const bool lit = m.lit(k, (x - r.x) / grid.zoom, (y - r.y) / grid.zoom);
        for (int c = 0; c < 3; ++c) window_pixel(patterns, x, y)[c] = lit ? 255 : 0;
      }
    }
  }
  const halftone::PatternCheck good = halftone::check_patterns(patterns, n, zoom);
  EXPECT_EQ(good.distinct_means, n * n + 1);
  EXPECT_EQ(good.mean_max_error, 0);
  EXPECT_EQ(good.pixels_not_as_modelled, 0);
  const color::Rect first = grid.tile(0, width, height, t);
  window_pixel(patterns, first.x, first.y)[0] = 255;  // level 0 lights nothing
  EXPECT_EQ(halftone::check_patterns(patterns, n, zoom).pixels_not_as_modelled, 1);

  Image dither = blank(width, height);
  const halftone::DitherMatrix d8 = halftone::dither_matrix(8);
  const color::Rect row = halftone::dither_layout(width, height, zoom).dithered;
  for (int y = row.y; y < row.y + row.height; ++y) {
    for (int x = row.x; x < row.x + row.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        window_pixel(dither, x, y)[c] = std::uint8_t(halftone::dithered_model(d8, row, halftone::kGrey, c, x, y));
      }
    }
  }
  const halftone::DitherCheck ok = halftone::check_dither(dither, 8, halftone::kGrey, zoom);
  EXPECT_EQ(ok.pixels_not_as_modelled, 0);
  EXPECT_EQ(ok.window_columns, 32);
  EXPECT_LE(ok.local_mean_max_error, 1.0 / 64);  // within one level (1/n²) of the gradient
  window_pixel(dither, row.x + 5, row.y + 5)[2] ^= 0xff;
  EXPECT_EQ(halftone::check_dither(dither, 8, halftone::kGrey, zoom).pixels_not_as_modelled, 1);
}

}  // namespace
}  // namespace cglab
