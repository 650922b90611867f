// intensity on real pixels: each band holds the encoded level; read back and decoded, the linear
// bands step by 1/(n-1) and the logarithmic bands by the ratio r, within the 8-bit quantisation;
// the steps in CIE lightness L* are more even for the logarithmic row.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using IntensityDemo = DemoClass;
#include "intensity.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

TEST(Intensity, BandsHoldTheirLevels) {
  for (const char* variant : {"linear_and_logarithmic", "many_levels", "few_levels", "framebuffer_values"}) {
    DemoHarness h(std::make_unique<IntensityDemo>(), variant, {}, kSize, kSize);
    const cglab::Image image = h.draw();
    const Layout l = layout_of(kSize, kSize);
    const intensity::Encoding e = encoding_of(h.params());
    for (bool logarithmic : {false, true}) {
      const std::vector<double> levels = levels_of(h.params(), logarithmic);
      const Row row = logarithmic ? l.logarithmic : l.linear;
      for (size_t j = 0; j < levels.size(); ++j) {
        const auto [x0, x1] = band_span(l, int(j), int(levels.size()));
        ASSERT_GT(x1, x0);
        const int want = color::to_byte(intensity::framebuffer_value(levels[j], e));
        // Every pixel of the band, not only its centre.
        for (int y = row.y0; y < row.y1; y += 3) {
          for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.pixel(x, kSize - 1 - y);
            ASSERT_TRUE(p[0] == want && p[1] == want && p[2] == want) << variant << " band " << j << " at " << x;
          }
        }
      }
    }
    EXPECT_EQ(h.metric("linear_band_max_error_lsb"), 0);
    EXPECT_EQ(h.metric("logarithmic_band_max_error_lsb"), 0);
  }
}

TEST(Intensity, MeasuredStepsAndRatios) {
  DemoHarness h(std::make_unique<IntensityDemo>(), "linear_and_logarithmic", {}, kSize, kSize);
  h.draw();
  const double step = 1.0 / 7, r = h.metric("log_ratio");
  EXPECT_NEAR(r, std::pow(50.0, 1.0 / 7), 1e-12);
  // A byte holds a level within half a step of the sRGB curve: at most 0.0045 in luminance (at the
  // bright end), so a difference of two levels is within 0.009; relative to the darkest level
  // 0.02 half a step is 2.4%, so a ratio is within 5%.
  EXPECT_NEAR(h.metric("linear_step_min"), step, 0.01);
  EXPECT_NEAR(h.metric("linear_step_max"), step, 0.01);
  EXPECT_NEAR(h.metric("logarithmic_ratio_min"), r, 0.05 * r);
  EXPECT_NEAR(h.metric("logarithmic_ratio_max"), r, 0.05 * r);
  // Perceived lightness: linear steps spread from a huge first step to small ones; logarithmic
  // steps stay within a factor of about 3 of each other.
  const double linear_spread = h.metric("linear_lightness_step_max") / h.metric("linear_lightness_step_min");
  const double log_spread = h.metric("logarithmic_lightness_step_max") / h.metric("logarithmic_lightness_step_min");
  EXPECT_GT(linear_spread, 4);
  EXPECT_LT(log_spread, linear_spread / 1.5);
  RecordProperty("lightness_spread_linear", std::to_string(linear_spread));
  RecordProperty("lightness_spread_logarithmic", std::to_string(log_spread));
}

}  // namespace
