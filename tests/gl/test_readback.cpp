// toolkit/readback.h on real GL buffers: colour comes top row first, stencil and depth in GL's
// order (at(x, y) is window pixel (x, y)), single-pixel reads agree with the whole-buffer reads,
// drawing a frame back reproduces it, and no pixel-store or other state is left changed.
#include <gtest/gtest.h>

#include <cmath>

#include "support/gl_state_snapshot.h"
#include "support/gl_test_context.h"
#include "toolkit/readback.h"

namespace cglab {
namespace {

constexpr int kWidth = 37, kHeight = 23;  // odd widths: rows are not 4-byte aligned

class Readback : public ::testing::Test {
 protected:
  Readback() : context_(kWidth, kHeight, FramebufferNeeds{.depth_bits = 24, .stencil_bits = 8}) {
    // Colour, stencil and depth differ in the bottom-left 5 x 3 corner and the rest.
    glClearColor(0, 0, 1, 1);
    glClearStencil(9);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 5, 3);
    glClearColor(1, 0, 0, 1);
    glClearStencil(200);
    glClearDepth(0.25);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  static bool in_corner(int x, int y) { return x < 5 && y < 3; }
  testing::GLTestContext context_;
};

TEST_F(Readback, ColourComesTopRowFirst) {
  const Image image = read_frame(kWidth, kHeight);
  ASSERT_EQ(image.rgb.size(), size_t(kWidth) * kHeight * 3);
  for (int row = 0; row < kHeight; ++row) {
    for (int x = 0; x < kWidth; ++x) {
      const bool red = in_corner(x, kHeight - 1 - row);
      ASSERT_EQ(image.pixel(x, row)[0], red ? 255 : 0) << x << "," << row;
      ASSERT_EQ(image.pixel(x, row)[2], red ? 0 : 255) << x << "," << row;
    }
  }
}

TEST_F(Readback, StencilAndDepthComeInWindowCoordinates) {
  const BufferValues<std::uint8_t> stencil = read_stencil(kWidth, kHeight);
  const BufferValues<float> depth = read_depth(kWidth, kHeight);
  ASSERT_EQ(stencil.values.size(), size_t(kWidth) * kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      ASSERT_EQ(stencil.at(x, y), in_corner(x, y) ? 200 : 9) << x << "," << y;
      ASSERT_NEAR(depth.at(x, y), in_corner(x, y) ? 0.25 : 0.75, 1.0 / (1 << 24)) << x << "," << y;
    }
  }
  EXPECT_EQ(stencil_at(4, 2), 200);
  EXPECT_EQ(stencil_at(5, 2), 9);
  EXPECT_NEAR(depth_at(0, 0), 0.25, 1.0 / (1 << 24));
  EXPECT_NEAR(depth_at(kWidth - 1, kHeight - 1), 0.75, 1.0 / (1 << 24));
}

TEST_F(Readback, DepthAtGivesTheStoredStepToWithin2ToTheMinus31) {
  // A 24-bit buffer stores 0.75 as round(0.75 (2^24 - 1)) / (2^24 - 1).
  const double stored = std::round(0.75 * 16777215.0) / 16777215.0;
  EXPECT_NEAR(depth_at(10, 10), stored, std::ldexp(1.0, -31));
}

TEST_F(Readback, DrawingAFrameBackReproducesIt) {
  Image image = read_frame(kWidth, kHeight);
  image.pixel(0, 0)[1] = 77;  // the top-left pixel marked
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  draw_frame(image);
  EXPECT_EQ(read_frame(kWidth, kHeight).rgb, image.rgb);
}

TEST_F(Readback, GreyLevelsDrawBackAsGrey) {
  BufferValues<float> grey{kWidth, kHeight, std::vector<float>(size_t(kWidth) * kHeight, 0.5f)};
  grey.at(kWidth - 1, kHeight - 1) = 1.0f;
  draw_grey(grey);
  const Image image = read_frame(kWidth, kHeight);
  EXPECT_EQ(image.pixel(kWidth - 1, 0)[0], 255) << "the top-right pixel";
  EXPECT_EQ(image.pixel(0, kHeight - 1)[1], 128) << "0.5 elsewhere";
}

TEST_F(Readback, LeavesTheStateAsItFoundIt) {
  testing::set_unusual_state();
  glDisable(GL_DEPTH_TEST);  // so that draw_frame's pixels are not what is checked here
  const testing::GLStateSnapshot before;
  const Image image = read_frame(kWidth, kHeight);
  read_stencil(kWidth, kHeight);
  read_depth(kWidth, kHeight);
  stencil_at(1, 1);
  depth_at(1, 1);
  draw_frame(image);
  EXPECT_EQ(before.difference(testing::GLStateSnapshot()), "");
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Readback, DrawBackIgnoresTheFragmentTests) {
  const Image image = read_frame(kWidth, kHeight);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_NEVER);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xFF);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ZERO, GL_ONE);
  draw_frame(image);
  EXPECT_EQ(read_frame(kWidth, kHeight).rgb, image.rgb);
}

}  // namespace
}  // namespace cglab
