// toolkit/labels.h on real pixels: a label's text lands inside the box LabelSet remembers, a
// label that would stick out of the frame is moved inside it, and begin() forgets the last
// frame's boxes.
#include <gtest/gtest.h>

#include "support/gl_test_context.h"
#include "toolkit/labels.h"
#include "toolkit/readback.h"
#include "toolkit/view.h"

namespace cglab {
namespace {

TEST(Labels, TheTextLiesInsideTheRememberedBoxAndInsideTheFrame) {
  testing::GLTestContext gl(160, 60, {});
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  use_pixel_ortho(160, 60);
  LabelSet labels;
  labels.begin(14, 160);
  labels.draw("right edge", 150, 30);  // would end beyond x = 160: moved left
  const Image image = read_frame(160, 60);
  int lit = 0, outside = 0;
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 160; ++x) {
      const std::uint8_t* p = image.pixel(x, 59 - y);
      if (p[0] + p[1] + p[2] == 0) continue;
      ++lit;
      outside += !labels.covers(x, y);
    }
  }
  EXPECT_GT(lit, 20);
  EXPECT_EQ(outside, 0) << "every pixel the label touched is in its box";
  const int w = text::width("right edge", 14);
  EXPECT_TRUE(labels.covers(160 - 2 - w, 30));
  EXPECT_FALSE(labels.covers(5, 30));
  labels.begin(14, 160);
  EXPECT_FALSE(labels.covers(160 - 2 - w, 30));
}

}  // namespace
}  // namespace cglab
