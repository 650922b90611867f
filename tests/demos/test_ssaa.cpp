// ssaa on real GL pixels: the averaged frame equals the box filter of the same scene rendered at
// factor times the resolution (each block's mean, within the 1 LSB of rounding, but for the few
// pixels where one sub-pixel sample lies on an edge and the two renders break the tie apart, by one
// sub-pixel's share: the vertices are k times larger there, rounded otherwise); more sub-pixels
// come closer to the exact box-filtered image; the measured memory and fragments grow as factor²
// (the lecture's 4/16/64x); factor 1 asks for no buffer of its own.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using SsaaDemo = DemoClass;
#include "ssaa.cpp"

namespace {

using cglab::testing::DemoHarness;

DemoHarness harness(const std::string& factor, int size) {
  return DemoHarness(std::make_unique<SsaaDemo>(), "ssaa_2x2", {{"factor", factor}, {"labels", "off"}}, size, size);
}

TEST(Ssaa, FrameIsTheBlockMeanOfTheHighResolutionRender) {
  constexpr int kSize = 96;
  for (const int k : {2, 4}) {
    DemoHarness ssaa = harness(std::to_string(k), kSize);
    const cglab::Image averaged = ssaa.draw();
    DemoHarness high = harness("1", kSize * k);  // the same scene, k times larger: the sub-pixels
    const cglab::Image subpixels = high.draw();
    double worst = 0;
    int off = 0;
    for (int row = 0; row < kSize; ++row) {
      for (int x = 0; x < kSize; ++x) {
        double pixel_worst = 0;
        for (int c = 0; c < 3; ++c) {
          double sum = 0;
          for (int j = 0; j < k; ++j) {
            for (int i = 0; i < k; ++i) sum += subpixels.pixel(x * k + i, row * k + j)[c];
          }
          pixel_worst = std::max(pixel_worst, std::abs(averaged.pixel(x, row)[c] - sum / (k * k)));
        }
        worst = std::max(worst, pixel_worst);
        off += pixel_worst > 1 ? 1 : 0;
      }
    }
    EXPECT_LE(off, kSize * kSize / 500) << k << "x" << k << ": pixels more than 1 LSB from the block mean";
    EXPECT_LE(worst, 255.0 / (k * k) + 1) << k << "x" << k << ": at most one sub-pixel apart";
  }
}

TEST(Ssaa, MoreSubpixelsComeCloserToTheExactBoxFilter) {
  double previous = 1e9, previous_edge = 1e9;
  for (const char* k : {"1", "2", "4", "8"}) {
    DemoHarness h = harness(k, 128);
    h.draw();
    const double rmse = h.metric("rmse_lsb"), edge = h.metric("edge_rmse_lsb");
    EXPECT_LT(rmse, previous) << k;
    EXPECT_LT(edge, previous_edge) << k;
    previous = rmse;
    previous_edge = edge;
  }
  EXPECT_LT(previous, 1.5) << "8x8";
}

TEST(Ssaa, MemoryAndFragmentsGrowAsTheSquareOfTheFactor) {
  for (const int k : {2, 4, 8}) {
    DemoHarness h = harness(std::to_string(k), 128);
    h.draw();
    EXPECT_EQ(h.metric("memory_bytes"), 4.0 * k * k * 128 * 128) << k << ": RGBA8 sub-pixels";
    EXPECT_NEAR(h.metric("samples_per_polygon_pixel"), k * k, 0.02 * k * k) << k;
  }
}

TEST(Ssaa, FactorOneAsksForNoBuffer) {
  DemoHarness h = harness("1", 64);
  EXPECT_EQ(h.demo().needs(h.params()), cglab::FramebufferNeeds{});
  h.draw();
  EXPECT_EQ(h.metric("memory_bytes"), 0);
  EXPECT_NEAR(h.metric("samples_per_polygon_pixel"), 1, 0.05);
}

}  // namespace
