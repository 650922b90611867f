// post_aa on real GL pixels: every pixel below the contrast threshold (aa/post_filter.h's CPU test
// on the input image) is bit-identical to the input; the pixels touched are those over it; the
// edges view marks exactly them; the filter over the whole screen gives the same picture; the
// result lies closer to the exact box filter than the input; no post-processing asks for no stencil.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using PostAaDemo = DemoClass;
#include "post_aa.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 160;
constexpr double kMargin = 1e-4;  // float luma in the shader against double here

DemoHarness harness(const cglab::Settings& settings) {
  cglab::Settings s = settings;
  s.emplace_back("labels", "off");
  return DemoHarness(std::make_unique<PostAaDemo>(), "result", s, kSize, kSize);
}

TEST(PostAa, PixelsBelowTheThresholdAreBitIdenticalToTheInput) {
  DemoHarness input_run = harness({{"view", "none"}});
  const cglab::Image input = input_run.draw();
  DemoHarness result_run = harness({});
  const cglab::Image result = result_run.draw();
  int below = 0, over = 0, changed_over = 0;
  for (int row = 0; row < kSize; ++row) {
    for (int x = 0; x < kSize; ++x) {
      const double margin = cglab::aa::edge_margin(input, x, row);
      const bool same = std::equal(input.pixel(x, row), input.pixel(x, row) + 3, result.pixel(x, row));
      if (margin < -kMargin) {
        ++below;
        EXPECT_TRUE(same) << "pixel " << x << "," << row << " below the threshold changed";
      } else if (margin > kMargin) {
        ++over;
        changed_over += same ? 0 : 1;
      }
    }
  }
  EXPECT_GT(below, kSize * kSize / 2);
  EXPECT_GT(over, kSize * 4);
  EXPECT_GT(changed_over, over / 4) << "the filter changes the edge pixels";
  const double touched = result_run.metric("touched_pixels");
  EXPECT_GE(touched, over);
  EXPECT_LE(touched, kSize * kSize - below);
}

TEST(PostAa, EdgesViewMarksTheTouchedPixels) {
  DemoHarness edges = harness({{"view", "edges"}});
  const cglab::Image marked = edges.draw();
  int red = 0;
  for (int row = 0; row < kSize; ++row) {
    for (int x = 0; x < kSize; ++x) {
      const std::uint8_t* p = marked.pixel(x, row);
      red += p[0] == 255 && p[1] == 0 && p[2] == 0;
    }
  }
  DemoHarness result = harness({});
  result.draw();
  EXPECT_EQ(red, edges.metric("touched_pixels"));
  EXPECT_EQ(red, result.metric("touched_pixels"));
}

TEST(PostAa, FullScreenFilterGivesTheSamePicture) {
  DemoHarness skip = harness({});
  DemoHarness full = harness({{"skip", "off"}});
  EXPECT_EQ(skip.draw().rgb, full.draw().rgb);
  EXPECT_EQ(full.metric("touched_pixels"), kSize * kSize);
  EXPECT_LT(skip.metric("touched_pixels"), kSize * kSize / 5);
}

TEST(PostAa, ResultIsCloserToTheExactBoxFilter) {
  DemoHarness input = harness({{"view", "none"}});
  input.draw();
  DemoHarness result = harness({});
  result.draw();
  EXPECT_LT(result.metric("edge_rmse_lsb"), 0.8 * input.metric("edge_rmse_lsb"));
  EXPECT_LT(result.metric("rmse_lsb"), input.metric("rmse_lsb"));
}

TEST(PostAa, NoPostProcessingAsksForNoStencil) {
  DemoHarness h = harness({{"view", "none"}});
  EXPECT_EQ(h.demo().needs(h.params()), cglab::FramebufferNeeds{});
  EXPECT_EQ(harness({}).demo().needs(harness({}).params()).stencil_bits, 8);
}

}  // namespace
