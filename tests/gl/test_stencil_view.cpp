// toolkit/stencil_view.h on real GL pixels: every pixel shows the ramp colour of its stencil value
// (grey steps up from 0, red steps below 0 modulo 256), whatever state the caller left, and the
// stencil buffer and every other state come back as they were.
#include <gtest/gtest.h>

#include <cmath>

#include "support/gl_state_snapshot.h"
#include "support/gl_test_context.h"
#include "toolkit/readback.h"
#include "toolkit/stencil_view.h"

namespace cglab::stencil {
namespace {

constexpr int kWidth = 64, kHeight = 8;

class StencilView : public ::testing::Test {
 protected:
  StencilView() : context_(kWidth, kHeight, FramebufferNeeds{.depth_bits = 24, .stencil_bits = 8}) {
    // Column x holds the value kValues[x / 8].
    std::vector<std::uint8_t> values(size_t(kWidth) * kHeight);
    for (size_t i = 0; i < values.size(); ++i) values[i] = kValues[(i % kWidth) / 8];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glWindowPos2i(0, 0);
    glDrawPixels(kWidth, kHeight, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, values.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  }
  static constexpr std::uint8_t kValues[8] = {0, 1, 2, 4, 9, 255, 254, 128};
  testing::GLTestContext context_;
};

TEST_F(StencilView, RampColoursCountAwayFromZeroInBothDirections) {
  EXPECT_EQ(ramp_colour(0, 4).r, 0);
  EXPECT_FLOAT_EQ(ramp_colour(1, 4).g, 0.25f + 0.75f / 4);
  EXPECT_FLOAT_EQ(ramp_colour(4, 4).g, 1);
  EXPECT_FLOAT_EQ(ramp_colour(9, 4).b, 1) << "saturates at `levels`";
  EXPECT_FLOAT_EQ(ramp_colour(255, 4).r, 0.25f + 0.75f / 4);
  EXPECT_EQ(ramp_colour(255, 4).g, 0) << "-1 is red";
  EXPECT_FLOAT_EQ(ramp_colour(128, 4).r, 1) << "128 is -128: full red";
}

TEST_F(StencilView, EveryPixelShowsItsValuesColourWhateverTheStateLeft) {
  testing::set_unusual_state();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);  // a masked channel would be the caller's choice
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_BLEND);
  glEnable(GL_STENCIL_TEST);
  const BufferValues<std::uint8_t> before = read_stencil(kWidth, kHeight);
  const testing::GLStateSnapshot state;
  draw_stencil_values(4);
  EXPECT_EQ(state.difference(testing::GLStateSnapshot()), "");
  EXPECT_EQ(read_stencil(kWidth, kHeight).values, before.values) << "the stencil buffer is unchanged";
  const Image image = read_frame(kWidth, kHeight);
  for (int row = 0; row < kHeight; ++row) {
    for (int x = 0; x < kWidth; ++x) {
      const Rgb c = ramp_colour(kValues[x / 8], 4);
      const std::uint8_t* p = image.pixel(x, row);
      ASSERT_EQ(p[0], std::lround(c.r * 255)) << x << "," << row;
      ASSERT_EQ(p[1], std::lround(c.g * 255)) << x << "," << row;
      ASSERT_EQ(p[2], std::lround(c.b * 255)) << x << "," << row;
    }
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace cglab::stencil
