// toolkit/text.h on real GL pixels: a label lands inside the box its metrics promise, exactly where
// it is placed (a shift by whole pixels shifts the pixels and nothing else), in its colour, with its
// box behind it; the GL state around it is left as it was; bad UTF-8 is an error, not garbage.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "support/gl_test_context.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"

namespace cglab::text {
namespace {

constexpr int kWidth = 160, kHeight = 48;

struct Bounds {
  int left = kWidth, right = -1, bottom = kHeight, top = -1;  // window pixels, y up; inclusive
  long lit = 0;
};

// The pixels that are not black, in window coordinates (y up).
Bounds lit_pixels(const Image& image) {
  Bounds b;
  for (int row = 0; row < image.height; ++row) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, row);
      if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
      const int y = image.height - 1 - row;
      b.left = std::min(b.left, x);
      b.right = std::max(b.right, x);
      b.bottom = std::min(b.bottom, y);
      b.top = std::max(b.top, y);
      ++b.lit;
    }
  }
  return b;
}

class Text : public ::testing::Test {
 protected:
  Text() : context_(kWidth, kHeight, FramebufferNeeds{.depth_bits = 24}) {}
  Image render(const std::string& s, int x, int y, const Style& style) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw(s, x, y, style);
    return read_frame(kWidth, kHeight);
  }
  testing::GLTestContext context_;
};

TEST_F(Text, StaysInsideItsAdvanceAndLineHeight) {
  const Style style{.pixels = 20};
  const Bounds b = lit_pixels(render("Δz = z²", 10, 15, style));
  ASSERT_GT(b.lit, 20);
  EXPECT_GE(b.left, 10 - 1);  // a glyph may overhang its origin by a pixel
  EXPECT_LE(b.right, 10 + width("Δz = z²", 20));
  EXPECT_GE(b.bottom, 15 - descent(20));
  EXPECT_LE(b.top, 15 + ascent(20));
}

TEST_F(Text, WholePixelShiftMovesEveryPixel) {
  const Style style{.pixels = 16};
  const Image a = render("α β γ", 20, 10, style);
  const Image b = render("α β γ", 23, 12, style);
  for (int row = 0; row < kHeight; ++row) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = b.pixel(x, row);
      const int ax = x - 3, arow = row + 2;  // b is 3 right and 2 up (rows count downwards)
      const bool inside = ax >= 0 && arow < kHeight;
      const std::uint8_t* q = inside ? a.pixel(ax, arow) : nullptr;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(p[c], inside ? q[c] : 0) << x << "," << row;
    }
  }
}

TEST_F(Text, AlignmentPlacesTheRightEndAtX) {
  const Bounds left = lit_pixels(render("Phong", 100, 10, Style{.pixels = 16}));
  const Bounds right =
      lit_pixels(render("Phong", 100 + width("Phong", 16), 10, Style{.pixels = 16, .align = Align::right}));
  EXPECT_EQ(left.left, right.left);
  EXPECT_EQ(left.right, right.right);
}

TEST_F(Text, UsesItsColourAndDrawsItsBox) {
  const Image plain = render("I", 10, 10, Style{.pixels = 24, .r = 1, .g = 0, .b = 0});
  std::uint8_t brightest_red = 0;
  for (size_t i = 0; i < plain.rgb.size(); i += 3) {
    EXPECT_EQ(plain.rgb[i + 1], 0);
    EXPECT_EQ(plain.rgb[i + 2], 0);
    brightest_red = std::max(brightest_red, plain.rgb[i]);
  }
  EXPECT_EQ(brightest_red, 255);  // the stem of an I is fully covered
  const Image boxed = render("I", 10, 10, Style{.pixels = 24, .box_alpha = 1, .box_b = 1});
  const Bounds box = lit_pixels(boxed);
  EXPECT_EQ(box.lit, long(box.right - box.left + 1) * (box.top - box.bottom + 1));  // a filled rectangle
}

TEST_F(Text, LeavesTheStateAsItFoundIt) {
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glColor3f(0.25f, 0.5f, 0.75f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  draw("state", 5, 5, Style{});
  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  GLfloat colour[4];
  glGetFloatv(GL_CURRENT_COLOR, colour);
  EXPECT_FLOAT_EQ(colour[1], 0.5f);
  GLint alignment = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  EXPECT_EQ(alignment, 8);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Text, RejectsTextThatIsNotUtf8) {
  EXPECT_THROW(width("\xC3", 12), RuntimeError);    // a lead byte without its continuation
  EXPECT_THROW(width("a\x80z", 12), RuntimeError);  // a stray continuation byte
  EXPECT_EQ(width("", 12), 0);
}

}  // namespace
}  // namespace cglab::text
