// reference/depth_precision.h on its own: the window depth maps near to 0 and far to 1 and is
// inverted by eye_distance; the exact step towards the eye is what the inverse gives one step
// nearer; the first-order estimate exceeds it by the factor 1 + c·d; farthest_resolved is where a
// gap proportional to the distance meets the resolvable depth.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/depth_precision.h"

namespace cglab::depth {
namespace {

TEST(DepthPrecision, WindowDepthMapsNearToZeroFarToOneAndIsInvertedByEyeDistance) {
  for (const auto& [n, f] : {std::pair{1.0, 10.0}, std::pair{0.1, 1000.0}, std::pair{2.0, 3.0}}) {
    EXPECT_NEAR(window_depth(-n, n, f), 0.0, 1e-12);
    EXPECT_NEAR(window_depth(-f, n, f), 1.0, 1e-12);
    EXPECT_NEAR(window_depth(-2 * f * n / (f + n), n, f), 0.5, 1e-12);  // half the range by ~2n
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const double d = n + t * (f - n);
      EXPECT_NEAR(eye_distance(window_depth(-d, n, f), n, f), d, 1e-9 * f);
      EXPECT_NEAR(window_depth(-d, n, f), f / (f - n) * (1 - n / d), 1e-12);
    }
  }
}

TEST(DepthPrecision, StepTowardsTheEyeIsOneStoredStepNearer) {
  for (int bits : {16, 24}) {
    for (const auto& [n, f] : {std::pair{1.0, 100.0}, std::pair{0.001, 100.0}, std::pair{0.1, 1000.0}}) {
      for (double d : {1.5, 10.0, 13.9, 90.0}) {
        const double nearer = eye_distance(window_depth(-d, n, f) - 1 / steps(bits), n, f);
        EXPECT_NEAR(step_towards_eye(d, n, f, bits), d - nearer, 1e-9 * d)
            << bits << " bits, n " << n << ", f " << f << ", d " << d;
      }
    }
  }
  EXPECT_EQ(steps(16), 65535);
}

TEST(DepthPrecision, FirstOrderEstimateOvershootsByOnePlusTheRelativeStep) {
  // z = 10, n = 1, f = 100, 16 bits: 100 * 99 / (100 * 65536).
  EXPECT_DOUBLE_EQ(first_order_step(10, 1, 100, 16), 99.0 / 65536.0);
  EXPECT_DOUBLE_EQ(first_order_step(20, 1, 100, 16), 4 * first_order_step(10, 1, 100, 16)) << "grows with d²";
  EXPECT_DOUBLE_EQ(first_order_step(10, 1, 100, 24), first_order_step(10, 1, 100, 16) / 256);
  for (const auto& [n, d] : {std::pair{1.0, 13.9}, std::pair{0.001, 13.9}, std::pair{0.01, 5.0}}) {
    const double c = (100 - n) / (100 * n * steps(16));
    const double ratio = first_order_step(d, n, 100, 16) / step_towards_eye(d, n, 100, 16);
    EXPECT_NEAR(ratio, (1 + c * d) * steps(16) / 65536, 1e-12) << "n " << n;
  }
  // Where one step is a fifth of the distance (near 0.001, d 13.9, 16 bits) the estimate is 21 % too large.
  EXPECT_NEAR(first_order_step(13.9, 0.001, 100, 16) / step_towards_eye(13.9, 0.001, 100, 16), 1.212, 0.001);
}

TEST(DepthPrecision, FarthestResolvedIsWhereAProportionalGapMeetsTheNearerBy) {
  for (double dz_w : {1 / steps(16), resolvable_window_depth(24)}) {
    for (double g : {1e-4, 1e-3, 0.05}) {
      const double d = farthest_resolved(g, 1, 100, dz_w);
      EXPECT_NEAR(nearer_by(d, 1, 100, dz_w), g * d, 1e-9 * d) << "g " << g;
      EXPECT_LT(nearer_by(0.9 * d, 1, 100, dz_w), 0.9 * g * d) << "nearer: the gap is larger than the step";
    }
  }
  EXPECT_LT(kFloatDepthUlp * steps(16), 0.004) << "at 16 bits the float rounding hardly counts";
  EXPECT_NEAR(resolvable_window_depth(24) * steps(24), 2, 1e-6) << "at 24 bits it doubles the step";
}

}  // namespace
}  // namespace cglab::depth
