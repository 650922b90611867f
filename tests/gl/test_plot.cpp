// toolkit/plot.h on real GL pixels: tick marks and grid lines sit in the pixel column (row) the
// axis maps their value to, on linear and log10 axes; a line goes through the pixels its data maps
// to; tick labels and titles stay inside the plot's area (never clipped); the legend shows each
// entry's colour; the GL state is left as it was; bad axes and too small areas are errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "support/gl_state_snapshot.h"
#include "support/gl_test_context.h"
#include "toolkit/plot.h"
#include "toolkit/readback.h"

namespace cglab::plot {
namespace {

constexpr int kWidth = 320, kHeight = 240;

class PlotTest : public ::testing::Test {
 protected:
  PlotTest() : context_(kWidth, kHeight, FramebufferNeeds{}) { clear(); }
  static void clear() {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  static Image frame() { return read_frame(kWidth, kHeight); }
  // The pixel at window (x, y), y up.
  static const std::uint8_t* at(const Image& image, int x, int y) { return image.pixel(x, kHeight - 1 - y); }
  static bool dark(const Image& image, int x, int y) {
    const std::uint8_t* p = at(image, x, y);
    return p[0] < 20 && p[1] < 20 && p[2] < 20;
  }
  testing::GLTestContext context_;
};

Axis linear_x() { return {.title = "time (s)", .min = 0, .max = 10, .ticks = {0, 2, 4, 6, 8, 10}}; }
Axis log_y() { return {.title = "error", .min = 1e-4, .max = 1, .log10 = true}; }

TEST_F(PlotTest, TicksSitWhereTheAxesMapThem) {
  const Plot plot({0, 0, kWidth, kHeight}, linear_x(), log_y(), 12);
  ASSERT_EQ(plot.y_ticks(), (std::vector<double>{1e-4, 1e-3, 1e-2, 1e-1, 1}));  // the decades
  plot.draw_axes(false);
  const Image image = frame();
  const Rect d = plot.data_area();
  for (double t : plot.x_ticks()) {
    const int column = std::min(int(std::floor(plot.to_pixels({t, 1e-4}).x)), d.x + d.width - 1);
    EXPECT_FALSE(dark(image, column, d.y - 2)) << "tick " << t << " below the frame at column " << column;
    if (t > 0 && t < 10) {
      EXPECT_TRUE(dark(image, column - 3, d.y - 2)) << "beside tick " << t;
      EXPECT_TRUE(dark(image, column, d.y + d.height / 2)) << "no grid asked for";
    }
  }
  // A log axis spaces the decades evenly: 1e-2 is in the middle of 1e-4 .. 1.
  EXPECT_NEAR(plot.to_pixels({0, 1e-2}).y, d.y + d.height / 2.0, 1e-9);
  for (double t : plot.y_ticks()) {
    const int row = std::min(int(std::floor(plot.to_pixels({0, t}).y)), d.y + d.height - 1);
    EXPECT_FALSE(dark(image, d.x - 2, row)) << "tick " << t << " left of the frame at row " << row;
  }
  EXPECT_TRUE(dark(image, d.x - 2, int(plot.to_pixels({0, std::sqrt(1e-3 * 1e-2)}).y))) << "between two ticks";
}

TEST_F(PlotTest, GridLinesRunAcrossTheDataArea) {
  const Plot plot({0, 0, kWidth, kHeight}, linear_x(), log_y(), 12);
  plot.draw_axes(true);
  const Image image = frame();
  const Rect d = plot.data_area();
  const int column = int(std::floor(plot.to_pixels({4, 1}).x)), row = int(std::floor(plot.to_pixels({0, 1e-3}).y));
  for (int y = d.y + 2; y < d.y + d.height - 2; ++y) ASSERT_FALSE(dark(image, column, y)) << y;
  for (int x = d.x + 2; x < d.x + d.width - 2; ++x) ASSERT_FALSE(dark(image, x, row)) << x;
  EXPECT_TRUE(dark(image, column + 3, row + 3));
}

TEST_F(PlotTest, ALineGoesThroughThePixelsItsDataMapsTo) {
  Plot plot({0, 0, kWidth, kHeight}, {.min = 1, .max = 1000, .log10 = true}, {.min = 1, .max = 1e6, .log10 = true}, 12);
  std::vector<glm::dvec2> square;
  for (double x = 1; x <= 1000; x *= 1.1) square.push_back({x, x * x});
  plot.line(square, {1, 0, 0}, 1);
  const Image image = frame();
  int checked = 0;
  for (double x = 2; x <= 900; x *= 1.7) {
    const glm::dvec2 p = plot.to_pixels({x, x * x});  // on log-log axes a straight line
    bool red_near = false;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) red_near |= at(image, int(p.x) + dx, int(p.y) + dy)[0] > 200;
    }
    EXPECT_TRUE(red_near) << "x = " << x << " at " << p.x << "," << p.y;
    EXPECT_LT(at(image, int(p.x), int(p.y) + 6)[0], 50) << "6 px above the line";
    ++checked;
  }
  EXPECT_GT(checked, 8);
}

TEST_F(PlotTest, LinesAndPointsStayInsideTheDataArea) {
  Plot plot({20, 10, 200, 150}, linear_x(), {.min = -1, .max = 1}, 12);
  plot.line({{-5, -3}, {15, 3}}, {0, 1, 0}, 3);
  plot.points({{0, 1}, {10, -1}, {20, 0}}, {0, 1, 0}, 9);
  const Image image = frame();
  const Rect d = plot.data_area();
  long green = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (at(image, x, y)[1] < 128) continue;
      ++green;
      EXPECT_TRUE(x >= d.x && x < d.x + d.width && y >= d.y && y < d.y + d.height) << x << "," << y;
    }
  }
  EXPECT_GT(green, 100);
}

TEST_F(PlotTest, NoTickLabelOrTitleIsClipped) {
  // Wide labels at both ends of both axes, the area flush with the window: whatever is drawn must
  // keep off the window's outermost pixels, and every label must be there.
  const Rect area{0, 0, kWidth, kHeight};
  const Axis x{.title = "a long title for the x axis", .min = 1e-8, .max = 1, .log10 = true};
  const Axis y{.title = "separation / distance", .min = -123456, .max = 123456, .ticks = {-123456, 0, 123456}};
  const Plot plot(area, x, y, 14);
  plot.draw_axes(true);
  const Image image = frame();
  for (int i = 0; i < kWidth; ++i) {
    ASSERT_TRUE(dark(image, i, 0)) << "bottom edge, column " << i;
    ASSERT_TRUE(dark(image, i, kHeight - 1)) << "top edge, column " << i;
  }
  for (int i = 0; i < kHeight; ++i) {
    ASSERT_TRUE(dark(image, 0, i)) << "left edge, row " << i;
    ASSERT_TRUE(dark(image, kWidth - 1, i)) << "right edge, row " << i;
  }
  EXPECT_EQ(plot.tick_label(y, -123456), "−123456");
  EXPECT_EQ(plot.tick_label(x, 1e-8), "10⁻⁸");
  EXPECT_EQ(plot.tick_label(x, 1), "1");
  // Text left of the data area (the y labels) and below it (the x labels and title).
  const Rect d = plot.data_area();
  long left_text = 0, below_text = 0;
  for (int yy = 1; yy < kHeight - 1; ++yy) {
    for (int xx = 1; xx < d.x - 6; ++xx) left_text += !dark(image, xx, yy);
  }
  for (int yy = 1; yy < d.y - 6; ++yy) {
    for (int xx = 1; xx < kWidth - 1; ++xx) below_text += !dark(image, xx, yy);
  }
  EXPECT_GT(left_text, 100);
  EXPECT_GT(below_text, 300);
}

TEST_F(PlotTest, LegendShowsEveryEntryInItsColour) {
  Plot plot({0, 0, kWidth, kHeight}, linear_x(), {.min = 0, .max = 1}, 12);
  plot.line({{0, 0}, {10, 1}}, {1, 0.5f, 0}, 2, "predicted");
  plot.points({{5, 0.2f}}, {0, 0.8f, 1}, 8, "measured");
  clear();  // only the legend
  plot.draw_legend(Corner::top_left);
  const Image image = frame();
  const Rect d = plot.data_area();
  int orange_row = -1, cyan_row = -1;
  for (int y = d.y; y < d.y + d.height; ++y) {
    for (int x = d.x; x < d.x + d.width / 2; ++x) {
      const std::uint8_t* p = at(image, x, y);
      if (p[0] > 200 && p[1] > 100 && p[1] < 150 && p[2] < 30) orange_row = std::max(orange_row, y);
      if (p[0] < 30 && p[1] > 180 && p[2] > 230) cyan_row = std::max(cyan_row, y);
    }
  }
  ASSERT_GE(orange_row, 0) << "the line sample";
  ASSERT_GE(cyan_row, 0) << "the dot";
  EXPECT_GT(orange_row, cyan_row) << "entries in the order they were added, top down";
  EXPECT_GT(orange_row, d.y + d.height * 3 / 4) << "in the top left corner";
}

TEST_F(PlotTest, LabelsStayInsideTheArea) {
  const Plot plot({0, 0, kWidth, kHeight}, linear_x(), {.min = 0, .max = 1}, 12);
  plot.label({10, 1}, "a label at the top right corner", {1, 1, 1});
  const Image image = frame();
  long lit = 0;
  for (int y = 0; y < kHeight; ++y) {
    ASSERT_TRUE(dark(image, kWidth - 1, y));
    ASSERT_TRUE(dark(image, y * kWidth / kHeight, kHeight - 1));
    for (int x = 0; x < kWidth; ++x) lit += !dark(image, x, y);
  }
  EXPECT_GT(lit, 100);
}

TEST_F(PlotTest, LeavesTheStateAsItFoundIt) {
  testing::set_unusual_state();
  const testing::GLStateSnapshot before;
  Plot plot({10, 10, 300, 200}, linear_x(), log_y(), 12);
  plot.draw_axes();
  plot.line({{1, 1e-3}, {9, 1e-1}}, {1, 0, 0}, 2, "line");
  plot.points({{5, 1e-2}}, {0, 1, 0}, 6, "points");
  plot.label({5, 1e-2}, "here", {1, 1, 1});
  plot.draw_legend();
  EXPECT_EQ(before.difference(testing::GLStateSnapshot()), "");
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PlotTest, DrawsOverWhateverStateTheDemoLeft) {
  const Plot plain({0, 0, kWidth, kHeight}, linear_x(), log_y(), 12);
  plain.draw_axes();
  const Image reference = frame();
  clear();
  glEnable(GL_DEPTH_TEST);  // no depth buffer here, but the state is set
  glEnable(GL_BLEND);
  glBlendFunc(GL_ZERO, GL_ONE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  plain.draw_axes();
  EXPECT_EQ(frame().rgb, reference.rgb);
}

TEST_F(PlotTest, BadAxesAndTooSmallAreasAreErrors) {
  EXPECT_THROW(Plot({0, 0, 300, 200}, {.min = 1, .max = 1}, log_y(), 12), RuntimeError);
  EXPECT_THROW(Plot({0, 0, 300, 200}, {.min = 0, .max = 1, .log10 = true}, log_y(), 12), RuntimeError);
  EXPECT_THROW(Plot({0, 0, 300, 200}, {.min = 0, .max = NAN}, log_y(), 12), RuntimeError);
  EXPECT_THROW(Plot({0, 0, 40, 30}, linear_x(), log_y(), 12), RuntimeError);
}

TEST(PlotTicks, AutomaticLinearTicksAreRoundSteps) {
  const Axis x{.min = -0.3, .max = 1.2}, y{.min = 0, .max = 70};
  const Plot plot({0, 0, 400, 300}, x, y, 12);  // no GL yet: the layout needs only the font
  std::vector<std::string> x_labels, y_labels;
  for (double t : plot.x_ticks()) x_labels.push_back(plot.tick_label(x, t));
  for (double t : plot.y_ticks()) y_labels.push_back(plot.tick_label(y, t));
  EXPECT_EQ(x_labels, (std::vector<std::string>{"−0.2", "0", "0.2", "0.4", "0.6", "0.8", "1", "1.2"}));
  EXPECT_EQ(y_labels, (std::vector<std::string>{"0", "10", "20", "30", "40", "50", "60", "70"}));
}

}  // namespace
}  // namespace cglab::plot
