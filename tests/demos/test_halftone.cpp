// halftone on real pixels: glBitmap's patterns give n²+1 distinct levels, each tile's mean is
// exactly its level k/n² and every pixel is the dither matrix's; glPolygonStipple's dithered
// gradient is the ordered-dithering model pixel for pixel, and its local mean follows the gradient
// within the quantisation step 1/(2n²) — which plain thresholding misses by far.
#include <gtest/gtest.h>

#include <set>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using HalftoneDemo = DemoClass;
#include "halftone.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::window_pixel;
constexpr int kSize = 256;

TEST(Halftone, PatternsHaveNSquaredPlusOneLevelsWithExactMeans) {
  for (int n = 1; n <= 8; ++n) {
    for (int zoom : {1, 3}) {
      DemoHarness h(std::make_unique<HalftoneDemo>(), "patterns_4x4",
                    {{"n", std::to_string(n)}, {"zoom", std::to_string(zoom)}, {"labels", "off"}}, kSize, kSize);
      const cglab::Image image = h.draw();
      const PatternGrid grid = pattern_grid(n, zoom, kSize, kSize);
      const halftone::DitherMatrix m = halftone::dither_matrix(n);
      std::set<long> lit_counts;
      for (int k = 0; k <= n * n; ++k) {
        const Rect r = grid.tile(k, kSize, kSize, text_pixels(kSize));
        ASSERT_GE(r.width, n * grid.zoom) << n;
        ASSERT_EQ(r.width % (n * grid.zoom), 0);
        long lit = 0, other = 0;
        for (int y = r.y; y < r.y + r.height; ++y) {
          for (int x = r.x; x < r.x + r.width; ++x) {
            const std::uint8_t* p = window_pixel(image, x, y);
            lit += p[0] == 255 && p[1] == 255 && p[2] == 255;
            other += !(p[0] == 0 && p[1] == 0 && p[2] == 0) && !(p[0] == 255 && p[1] == 255 && p[2] == 255);
            ASSERT_EQ(p[0] == 255, m.lit(k, (x - r.x) / grid.zoom, (y - r.y) / grid.zoom))
                << n << " " << k << " " << x << "," << y;
          }
        }
        EXPECT_EQ(other, 0) << "bi-level: black or white only";
        // mean = lit / area = k / n² exactly
        EXPECT_EQ(lit * n * n, long(k) * r.width * r.height) << "n " << n << " level " << k;
        lit_counts.insert(lit);
      }
      EXPECT_EQ(lit_counts.size(), size_t(n * n + 1)) << n;
      EXPECT_EQ(h.metric("distinct_pattern_means"), n * n + 1);
      EXPECT_EQ(h.metric("pattern_mean_max_error"), 0);
    }
  }
}

struct DitherCheck {
  double local_mean_error, bound;
  long not_modelled;
};

DitherCheck dither(const std::string& variant) {
  DemoHarness h(std::make_unique<HalftoneDemo>(), variant, {{"labels", "off"}}, kSize, kSize);
  h.draw();
  return {h.metric("local_mean_max_error"), h.metric("quantisation_bound"), long(h.metric("pixels_not_as_modelled"))};
}

TEST(Halftone, DitheredGradientIsTheModelAndFollowsTheGradient) {
  for (const char* variant : {"dither_2x2", "dither_4x4", "dither_8x8", "dither_8x8_colour"}) {
    const DitherCheck c = dither(variant);
    EXPECT_EQ(c.not_modelled, 0) << variant;
    // Within one level step 1/n² of the gradient over every window of 4n columns: the rounding to
    // levels costs up to 1/(2n²), the levels changing inside a cell the rest (measured: up to 1.64
    // times 1/(2n²), for the 8×8 matrix, whose level changes every 4 columns here).
    EXPECT_LE(c.local_mean_error, 2 * c.bound) << variant;
    RecordProperty(std::string(variant) + "_local_mean_error", std::to_string(c.local_mean_error));
  }
}

TEST(Halftone, ThresholdingMissesTheGradient) {
  const DitherCheck c = dither("threshold");
  EXPECT_EQ(c.not_modelled, 0);
  EXPECT_GT(c.local_mean_error, 0.4) << "a window in the dark half is all black, its gradient up to 0.5";
  EXPECT_GT(c.local_mean_error, 2 * dither("dither_2x2").bound) << "the dither check would fail it";
}

// The stipple is anchored to the window: shifting a strip by whole cells changes nothing, so the
// dithered row is one matrix tiled over the window, not one per strip.
TEST(Halftone, StippleIsAnchoredToTheWindow) {
  DemoHarness h(std::make_unique<HalftoneDemo>(), "dither_8x8", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const Rect d = dither_layout(kSize, kSize, 3).dithered;
  const halftone::DitherMatrix m = halftone::dither_matrix(8);
  // A column of level k at window x repeats the matrix column x mod 8 from window row 0.
  for (int x = d.x; x < d.x + d.width; x += 37) {
    const int k = halftone::level_of(gradient_at(d, x), 8);
    for (int y = d.y; y < d.y + d.height; ++y) EXPECT_EQ(window_pixel(image, x, y)[0] == 255, m.at(x, y) < k);
  }
}

TEST(Halftone, InsetMagnifiesTheDitheredRow) {
  DemoHarness h(std::make_unique<HalftoneDemo>(), "dither_4x4", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const DitherLayout l = dither_layout(kSize, kSize, 3);
  for (int y = l.magnified.y; y < l.magnified.y + l.magnified.height; ++y) {
    for (int x = l.magnified.x; x < l.magnified.x + l.magnified.width; ++x) {
      const int sx = l.dithered.x + (x - l.magnified.x) / l.zoom, sy = l.dithered.y + (y - l.magnified.y) / l.zoom;
      ASSERT_EQ(window_pixel(image, x, y)[0], window_pixel(image, sx, sy)[0]) << x << "," << y;
    }
  }
}

}  // namespace
