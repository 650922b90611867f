// color/intensity.h alone: linear steps are equally spaced, logarithmic steps have one ratio and
// end at 1, the luminance encoding is the sRGB curve.
#include <gtest/gtest.h>

#include <cmath>

#include "color/color_models.h"
#include "color/intensity.h"

namespace cglab::intensity {
namespace {

TEST(Levels, LinearIsEquallySpaced) {
  for (int n : {2, 3, 8, 256}) {
    const auto l = linear_levels(n);
    ASSERT_EQ(l.size(), size_t(n));
    EXPECT_EQ(l.front(), 0);
    EXPECT_EQ(l.back(), 1);
    for (int j = 1; j < n; ++j) EXPECT_NEAR(l[j] - l[j - 1], 1.0 / (n - 1), 1e-15);
  }
}

TEST(Levels, LogarithmicHasOneRatio) {
  for (int n : {2, 5, 16, 256}) {
    for (double i0 : {0.5, 0.02, 1e-3}) {
      const auto l = logarithmic_levels(n, i0);
      ASSERT_EQ(l.size(), size_t(n));
      EXPECT_EQ(l.front(), i0);
      EXPECT_EQ(l.back(), 1);
      const double r = std::pow(1 / i0, 1.0 / (n - 1));
      for (int j = 1; j < n; ++j) EXPECT_NEAR(l[j] / l[j - 1], r, 1e-12 * r) << n << " " << i0 << " " << j;
    }
  }
}

TEST(Encoding, LuminanceGoesThroughTheSrgbCurve) {
  EXPECT_EQ(framebuffer_value(0.5, Encoding::framebuffer), 0.5);
  EXPECT_NEAR(framebuffer_value(0.5, Encoding::luminance), 0.7353569830524495, 1e-12);
  for (double v = 0; v <= 1; v += 0.01) {
    EXPECT_NEAR(color::srgb_to_linear(framebuffer_value(v, Encoding::luminance)), v, 1e-12);
  }
}

}  // namespace
}  // namespace cglab::intensity
