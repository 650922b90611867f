// double_buffer on real GL pixels: the simulated scan-out shows frame N above the tear line and
// frame N+1 (1/60 s later) below it, with the bar where x(t) = fract(0.15 + speed * t) puts it;
// single buffering shows no bar below the tear line; VSYNC shows one whole frame. The parameters
// become FramebufferNeeds::single_buffered and Demo::swap_interval.
#include <gtest/gtest.h>

#include <cmath>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using DoubleBufferDemo = DemoClass;
#include "double_buffer.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

double expected_px(double time, double speed) {
  return (0.15 + speed * time - std::floor(0.15 + speed * time)) * kSize;
}

TEST(DoubleBuffer, WithoutVsyncTheFrameChangesAtTheTearLine) {
  const double time = 0.1, speed = 2.5, tear = 0.3;
  DemoHarness h(std::make_unique<DoubleBufferDemo>(), "no_vsync", {{"speed", "2.5"}, {"tear_line", "0.3"}}, kSize,
                kSize);
  const cglab::Image image = h.draw(time);
  const int tear_row = int(std::lround(tear * kSize));
  for (int row = 0; row < kSize * 0.88; ++row) {  // above the ruler
    const double want = row < tear_row ? expected_px(time, speed) : expected_px(time + 1 / kRefreshHz, speed);
    EXPECT_NEAR(bar_centre_on_row(image, row), want, 0.6) << "row " << row << ", tear row " << tear_row;
  }
  EXPECT_GT(std::abs(expected_px(time + 1 / kRefreshHz, speed) - expected_px(time, speed)), 10) << "a visible tear";
}

TEST(DoubleBuffer, SingleBufferingShowsTheHalfDrawnFrame) {
  DemoHarness h(std::make_unique<DoubleBufferDemo>(), "single_buffered", {}, kSize, kSize);
  const cglab::Image image = h.draw(0.2);
  const int tear_row = int(std::lround(0.45 * kSize));
  EXPECT_NEAR(bar_centre_on_row(image, tear_row - 2), expected_px(0.2, 3), 0.6) << "frame N above";
  for (int row = tear_row; row < kSize * 0.88; ++row) {
    ASSERT_EQ(bar_centre_on_row(image, row), -1) << "row " << row << ": the bar of frame N+1 is not drawn yet";
    EXPECT_GT(image.pixel(kSize / 2, row)[2], 40) << "row " << row << ": but its background is";
  }
}

TEST(DoubleBuffer, VsyncShowsOneWholeFrame) {
  DemoHarness h(std::make_unique<DoubleBufferDemo>(), "vsync", {}, kSize, kSize);
  const cglab::Image image = h.draw(0.4);
  for (int row = 0; row < kSize * 0.88; ++row)
    EXPECT_NEAR(bar_centre_on_row(image, row), expected_px(0.4, 3), 0.6) << row;
  EXPECT_EQ(h.metric("bar_centre_top_px"), h.metric("bar_centre_bottom_px"));
}

// What the window backend is given: FramebufferNeeds::single_buffered and the swap interval (the
// window itself is checked in tests/cli: a single-buffered window really has no back buffer).
TEST(DoubleBuffer, BufferingAndSwapIntervalBecomeTheNeedsAndTheSwapInterval) {
  DoubleBufferDemo demo;
  const cglab::DemoInfo info = demo.info();
  cglab::ParamValues p(info.params);
  EXPECT_FALSE(demo.needs(p).single_buffered);
  EXPECT_EQ(demo.swap_interval(p), 1);
  p.set("buffering", "single");
  p.set("swap_interval", "0");
  EXPECT_TRUE(demo.needs(p).single_buffered);
  EXPECT_EQ(demo.swap_interval(p), 0);
  EXPECT_THROW(p.set("swap_interval", "2"), cglab::UsageError);
  EXPECT_THROW(p.set("tear_line", "1.5"), cglab::UsageError);
  EXPECT_THROW(p.set("speed", "-1"), cglab::UsageError);
}

// Issue 12, item 14: --time 1e308 made speed·time infinite and the bar's position NaN (no bar).
TEST(DoubleBuffer, HugeTimesStillShowTheBar) {
  for (double time : {1e308, 1.7e308, 1e300}) {
    const double x = bar_centre(time, 3);
    EXPECT_TRUE(x >= 0 && x < 1) << "time " << time << ": " << x;
  }
  DemoHarness h(std::make_unique<DoubleBufferDemo>(), "vsync", {}, kSize, kSize);
  const cglab::Image image = h.draw(1e308);
  EXPECT_NEAR(bar_centre_on_row(image, kSize / 10), bar_centre(1e308, 3) * kSize, 0.6);
  EXPECT_EQ(h.metric("bar_centre_top_px"), h.metric("bar_centre_bottom_px"));
}

}  // namespace
