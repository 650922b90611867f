// The position-tolerant comparison on synthetic images: what another conformant rasterizer may
// change passes (an edge or line one pixel away, a ramp shifted by a pixel, a corner where three
// colours mix, a line two pixels away where the reach is 2), what changes the picture fails (a
// shape 1 % smaller, a flat area 2 LSB off, a vanished line, a ramp 10 LSB off), and the difference
// picture shows which pixel is which.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "compare/compare.h"
#include "compare/pixel_match.h"
#include "core/errors.h"

namespace cglab {
namespace {

constexpr int kSize = 256;

Image paint_rgb(const std::function<std::array<int, 3>(int, int)>& rgb) {
  Image image;
  image.width = image.height = kSize;
  image.rgb.resize(size_t(kSize) * kSize * 3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const std::array<int, 3> c = rgb(x, y);
      std::uint8_t* p = image.pixel(x, y);
      for (int i = 0; i < 3; ++i) p[i] = std::uint8_t(c[i]);
    }
  }
  return image;
}

Image paint(const std::function<int(int, int)>& grey) {
  return paint_rgb([&](int x, int y) {
    const int g = grey(x, y);
    return std::array<int, 3>{g, g, g};
  });
}

Image disc(double radius) {
  return paint([=](int x, int y) { return std::hypot(x + 0.5 - 128, y + 0.5 - 128) < radius ? 230 : 20; });
}

// The default's shape: 1 LSB, no unexplained pixel, steps up to 4 LSB are ramps, budgets of 64.
Tolerance budgets() {
  Tolerance t;  // member by member: the rest keep their defaults without a missing-initializer warning
  t.threshold_lsb = 1;
  t.ramp_step_lsb = 4;
  t.max_ramp_pixels = 64;
  t.max_edge_pixels = 64;
  return t;
}

TEST(PixelMatch, AnEdgeOnePixelAwayIsAnEdgePixel) {
  const Image golden = paint([](int x, int) { return x < 100 ? 20 : 230; });
  const Image moved = paint([](int x, int) { return x < 101 ? 20 : 230; });
  const PixelCounts c = count_matches(moved, golden, 1, 4);
  EXPECT_EQ(c.over_threshold, kSize);  // the column x = 100
  EXPECT_EQ(c.edge, kSize);
  EXPECT_EQ(c.unexplained, 0);
  EXPECT_EQ(match_pixel(moved, golden, 100, 7, 1, 4), PixelMatch::edge);
}

TEST(PixelMatch, AnEdgeTwoPixelsAwayIsUnexplained) {
  const Image golden = paint([](int x, int) { return x < 100 ? 20 : 230; });
  const Image moved = paint([](int x, int) { return x < 102 ? 20 : 230; });
  EXPECT_EQ(match_pixel(moved, golden, 101, 7, 1, 4), PixelMatch::unexplained);
}

TEST(PixelMatch, AFewEdgePixelsPassAShapeOnePercentSmallerFails) {
  const Image golden = disc(80);
  Image few = golden;  // four pixels on the rim flipped, as a tie rule or sub-pixel precision does
  for (int x : {128, 129}) {
    for (int y : {47, 208}) {
      std::uint8_t* p = few.pixel(x, y);
      p[0] = p[1] = p[2] = p[0] == 230 ? 20 : 230;
    }
  }
  const CompareResult ok = compare_images(few, golden, budgets());
  EXPECT_TRUE(ok.passed);
  EXPECT_EQ(ok.edge_pixels, 4);
  const CompareResult smaller = compare_images(disc(79.2), golden, budgets());
  EXPECT_FALSE(smaller.passed);
  EXPECT_EQ(smaller.failing_pixels, 0);  // every pixel is explained, but far too many of them
  EXPECT_GT(smaller.edge_pixels, 64);
}

TEST(PixelMatch, ARampOneLsbOffPassesTwoLsbOffOnAFlatAreaFails) {
  const Image ramp = paint([](int x, int) { return 20 + x / 2; });  // 1 LSB every other pixel
  const Image ramp_up_one = paint([](int x, int) { return 21 + x / 2; });
  EXPECT_EQ(count_matches(ramp_up_one, ramp, 1, 4).over_threshold, 0);
  // 2 LSB per pixel between flat margins, and the same ramp one pixel to the left.
  const Image steep = paint([](int x, int) { return 2 * std::clamp(x, 20, 120); });
  const Image steep_shifted = paint([](int x, int) { return 2 * std::clamp(x + 1, 20, 120); });
  const PixelCounts shifted = count_matches(steep_shifted, steep, 1, 4);
  EXPECT_EQ(shifted.unexplained, 0);
  EXPECT_GT(shifted.ramp, 0);
  const Image flat = paint([](int, int) { return 128; });
  Image flat_off = flat;
  flat_off.pixel(40, 40)[1] = 130;
  EXPECT_EQ(match_pixel(flat_off, flat, 40, 40, 1, 4), PixelMatch::unexplained);
  EXPECT_FALSE(compare_images(flat_off, flat, budgets()).passed);
}

TEST(PixelMatch, ARampTenLsbOffIsUnexplained) {
  // Two splits of a quad with four vertex colours differ by up to 10 LSB on a gentle ramp.
  const Image ramp = paint([](int x, int) { return 20 + x / 2; });
  const Image off = paint([](int x, int y) { return 20 + x / 2 + (y > 100 && y < 120 ? 10 : 0); });
  const PixelCounts c = count_matches(off, ramp, 1, 4);
  EXPECT_EQ(c.unexplained, 19 * kSize);
}

TEST(PixelMatch, AVanishedLineIsUnexplained) {
  const Image golden = paint([](int x, int) { return x == 60 ? 255 : 0; });
  const Image without = paint([](int, int) { return 0; });
  // Frame against golden alone would pass: black lies beside the line. Golden against frame fails.
  EXPECT_EQ(match_pixel(without, golden, 60, 10, 1, 4), PixelMatch::unexplained);
  const Image moved = paint([](int x, int) { return x == 61 ? 255 : 0; });
  EXPECT_EQ(count_matches(moved, golden, 1, 4).unexplained, 0);
}

TEST(PixelMatch, EqualImagesPassWithNothingToMeasure) {
  const Image golden = disc(60);
  const CompareResult same = compare_images(golden, golden, budgets());
  EXPECT_TRUE(same.passed);
  EXPECT_EQ(same.differing_pixels, 0);
  EXPECT_EQ(same.max_error_lsb, 0);
  Image one_lsb = golden;
  one_lsb.pixel(5, 5)[2] += 1;  // not equal: measured, and within the threshold
  const CompareResult near = compare_images(one_lsb, golden, budgets());
  EXPECT_TRUE(near.passed);
  EXPECT_EQ(near.differing_pixels, 1);
  EXPECT_EQ(near.max_error_lsb, 1);
}

TEST(PixelMatch, TheDifferencePictureColoursEachPixelByItsClass) {
  const Image golden = paint([](int x, int) { return x < 100 ? 20 : 230; });
  Image frame = paint([](int x, int) { return x < 101 ? 20 : 230; });  // the edge one pixel to the right
  frame.pixel(30, 30)[0] = 21;                                         // 1 LSB: within the threshold
  frame.pixel(40, 40)[0] = 60;                                         // unexplained on a flat area
  const Image diff = amplified_difference(frame, golden, budgets());
  const auto rgb = [&](int x, int y) {
    return std::array<int, 3>{diff.pixel(x, y)[0], diff.pixel(x, y)[1], diff.pixel(x, y)[2]};
  };
  EXPECT_EQ(rgb(100, 7), (std::array<int, 3>{255, 200, 0}));  // edge: yellow
  EXPECT_EQ(rgb(40, 40), (std::array<int, 3>{255, 0, 0}));    // unexplained: red
  EXPECT_EQ(rgb(30, 30), (std::array<int, 3>{32, 0, 0}));     // 1 LSB amplified 32 times
  EXPECT_EQ(rgb(10, 10), (std::array<int, 3>{0, 0, 0}));      // equal
  const Image steep = paint([](int x, int) { return 2 * std::clamp(x, 20, 120); });
  const Image steep_shifted = paint([](int x, int) { return 2 * std::clamp(x + 1, 20, 120); });
  const Image ramp_diff = amplified_difference(steep_shifted, steep, budgets());
  EXPECT_EQ(match_pixel(steep_shifted, steep, 60, 5, 1, 4), PixelMatch::ramp);
  EXPECT_EQ(ramp_diff.pixel(60, 5)[2], 255);  // ramp: blue
}

TEST(PixelMatch, AMixOfThreeNeighboursWhereEdgesMeetIsAnEdgePixel) {
  // Four colours meet at (100, 100); the frame's corner pixel mixes three of them, as a sub-pixel
  // move averaged over jittered images does. No blend of two golden pixels is that colour.
  const Image golden = paint_rgb([](int x, int y) {
    return std::array<int, 3>{x < 100 ? 200 : 20, y < 100 ? 200 : 20, 60};
  });
  Image mixed = golden;
  std::uint8_t* p = mixed.pixel(100, 100);
  p[0] = 80;
  p[1] = 140;
  EXPECT_EQ(match_pixel(mixed, golden, 100, 100, 1, 4), PixelMatch::edge);
  // The same pixel off in a channel the neighbourhood does not vary (blue 60 everywhere) is not.
  p[2] = 63;
  EXPECT_EQ(match_pixel(mixed, golden, 100, 100, 1, 4), PixelMatch::unexplained);
}

TEST(PixelMatch, ALineTwoPixelsAwayIsAnEdgePixelOnlyWithReachTwo) {
  const Image golden = paint([](int x, int) { return x == 60 ? 255 : 0; });
  const Image moved = paint([](int x, int) { return x == 62 ? 255 : 0; });
  EXPECT_EQ(match_pixel(moved, golden, 62, 10, 1, 4), PixelMatch::unexplained);
  EXPECT_EQ(match_pixel(moved, golden, 62, 10, 1, 4, 2), PixelMatch::edge);
  EXPECT_EQ(count_matches(moved, golden, 1, 4, 2).unexplained, 0);
  // Three pixels away is too far even so, and a vanished line stays unexplained.
  const Image farther = paint([](int x, int) { return x == 63 ? 255 : 0; });
  EXPECT_EQ(match_pixel(farther, golden, 63, 10, 1, 4, 2), PixelMatch::unexplained);
  const Image without = paint([](int, int) { return 0; });
  EXPECT_EQ(match_pixel(without, golden, 60, 10, 1, 4, 2), PixelMatch::unexplained);
}

TEST(PixelMatch, WithReachTwoAShapeOnePercentSmallerStillFails) {
  Tolerance reach_two = budgets();
  reach_two.edge_reach_px = 2;
  const CompareResult smaller = compare_images(disc(79.2), disc(80), reach_two);
  EXPECT_FALSE(smaller.passed);
  EXPECT_GT(smaller.edge_pixels, 64);
}

TEST(PixelMatch, TheTableSetsTheReachPerDemoAndRefusesMoreThanThree) {
  const std::string table =
      (std::filesystem::temp_directory_path() / ("cglab_reach_" + std::to_string(getpid()) + ".json")).string();
  {
    std::ofstream(table) << R"({"default": {"threshold_lsb": 1, "reason": "r"},
      "overrides": {"lines": {"edge_reach_px": 2}, "too_far": {"edge_reach_px": 4}}})";
  }
  EXPECT_EQ(tolerance_for(table, "polygons", "v").edge_reach_px, 1);
  EXPECT_EQ(tolerance_for(table, "lines", "v").edge_reach_px, 2);
  EXPECT_THROW(tolerance_for(table, "too_far", "v"), RuntimeError);
  std::filesystem::remove(table);
}

}  // namespace
}  // namespace cglab
