// color/color_models.h alone: the slide's worked HSV example, the lecture's CMY = 1 - RGB, round
// trips over all 2^24 8-bit colours, the edge cases, published L*a*b* values of the sRGB
// primaries, the calculator's text and its rejected inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "color/color_models.h"
#include "core/errors.h"

namespace cglab::color {
namespace {

constexpr double kEps = 1e-12;

std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

void expect_rgb_near(const Rgb& a, const Rgb& b, double eps, const std::string& what = "") {
  EXPECT_NEAR(a.r, b.r, eps) << what;
  EXPECT_NEAR(a.g, b.g, eps) << what;
  EXPECT_NEAR(a.b, b.b, eps) << what;
}

bool same_bytes(const Rgb8& a, const Rgb8& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(HsvToRgb, TheSlidesWorkedExample) {
  // H = 60°, S = 1, V = 0.5: C = 0.5, X = 0.5, m = 0, (R', G', B') = (0.5, 0.5, 0).
  const Rgb rgb = hsv_to_rgb({60, 1, 0.5});
  EXPECT_EQ(rgb.r, 0.5);
  EXPECT_EQ(rgb.g, 0.5);
  EXPECT_EQ(rgb.b, 0.0);
  // 0.5 · 255 = 127.5; the slide writes 128: halves round up.
  EXPECT_TRUE(same_bytes(to_bytes(rgb), {128, 128, 0}));
  EXPECT_EQ(int(0.5 * 255), 127) << "truncation would give 127, not the slide's 128";
}

TEST(ToByte, RoundsToNearestWithHalvesUp) {
  EXPECT_EQ(to_byte(0), 0);
  EXPECT_EQ(to_byte(1), 255);
  EXPECT_EQ(to_byte(126.5 / 255), 127);
  EXPECT_EQ(to_byte(127.4999 / 255), 127);
  EXPECT_EQ(to_byte(-0.2), 0);
  EXPECT_EQ(to_byte(1.2), 255);
  for (int b = 0; b < 256; ++b) EXPECT_EQ(to_byte(b / 255.0), b);
}

TEST(HsvToRgb, HuesOfTheSlide) {
  expect_rgb_near(hsv_to_rgb({0, 1, 1}), {1, 0, 0}, 0, "0° = red");
  expect_rgb_near(hsv_to_rgb({120, 1, 1}), {0, 1, 0}, 0, "120° = green");
  expect_rgb_near(hsv_to_rgb({240, 1, 1}), {0, 0, 1}, 0, "240° = blue");
  expect_rgb_near(hsv_to_rgb({60, 1, 1}), {1, 1, 0}, 0, "yellow");
  expect_rgb_near(hsv_to_rgb({180, 1, 1}), {0, 1, 1}, 0, "cyan");
  expect_rgb_near(hsv_to_rgb({300, 1, 1}), {1, 0, 1}, 0, "magenta");
}

TEST(HsvToRgb, EdgeCases) {
  for (double s : {0.0, 0.3, 1.0}) {
    for (double v : {0.0, 0.5, 1.0}) {
      expect_rgb_near(hsv_to_rgb({360, s, v}), hsv_to_rgb({0, s, v}), 0, "H = 360 is H = 0");
    }
  }
  for (double h : {0.0, 42.0, 359.0, 360.0}) {
    expect_rgb_near(hsv_to_rgb({h, 0, 0.7}), {0.7, 0.7, 0.7}, kEps, "S = 0 is grey");
    for (double s : {0.0, 0.6, 1.0}) expect_rgb_near(hsv_to_rgb({h, s, 0}), {0, 0, 0}, 0, "V = 0 is black");
  }
  // The sector boundaries meet: just below and at 60°, 120°, ... the colour is continuous.
  for (double h : {60.0, 120.0, 180.0, 240.0, 300.0}) {
    expect_rgb_near(hsv_to_rgb({h - 1e-9, 1, 1}), hsv_to_rgb({h, 1, 1}), 1e-10, std::to_string(h));
  }
  expect_rgb_near(hsv_to_rgb({360 - 1e-9, 1, 1}), hsv_to_rgb({360, 1, 1}), 1e-10, "towards 360");
}

TEST(RgbToHsv, GreyHasNoHue) {
  for (int b = 0; b < 256; ++b) {
    const Hsv hsv = rgb_to_hsv(from_bytes({b, b, b}));
    EXPECT_EQ(hsv.h, 0);  // undefined hue: reported as 0
    EXPECT_EQ(hsv.s, 0);
    EXPECT_EQ(hsv.v, b / 255.0);
  }
}

TEST(Cmy, TheLecturesDuality) {
  for (int r = 0; r < 256; r += 15) {
    for (int g = 0; g < 256; g += 15) {
      for (int b = 0; b < 256; b += 15) {
        const Rgb rgb = from_bytes({r, g, b});
        const Cmy cmy = rgb_to_cmy(rgb);
        EXPECT_EQ(cmy.c, 1 - rgb.r);
        EXPECT_EQ(cmy.m, 1 - rgb.g);
        EXPECT_EQ(cmy.y, 1 - rgb.b);
        expect_rgb_near(cmy_to_rgb(cmy), rgb, 1e-16);
        // CMYK takes the common part out as K: C·(1 - K) + K is the lecture's C again.
        const Cmyk k = rgb_to_cmyk(rgb);
        EXPECT_NEAR(k.c * (1 - k.k) + k.k, cmy.c, kEps);
        EXPECT_NEAR(k.m * (1 - k.k) + k.k, cmy.m, kEps);
        EXPECT_NEAR(k.y * (1 - k.k) + k.k, cmy.y, kEps);
        EXPECT_EQ(std::min({k.c, k.m, k.y}), 0.0) << "taking out K leaves one of C, M, Y at 0";
      }
    }
  }
}

TEST(Cmyk, KEqualsOneIsBlack) {
  for (double c : {0.0, 0.4, 1.0}) expect_rgb_near(cmyk_to_rgb({c, 1 - c, 0.5, 1}), {0, 0, 0}, 0);
  const Cmyk black = rgb_to_cmyk({0, 0, 0});
  EXPECT_EQ(black.k, 1);
  EXPECT_EQ(black.c + black.m + black.y, 0) << "black has no C, M, Y: reported as 0";
}

// Every 8-bit colour through a model and back: the same bytes (the issue allows one step; none is
// needed). The largest difference before rounding is recorded.
template <typename Forward, typename Back>
void expect_all_colours_round_trip(Forward forward, Back back) {
  double largest = 0;
  long off_by_a_step = 0;
  for (int r = 0; r < 256; ++r) {
    for (int g = 0; g < 256; ++g) {
      for (int b = 0; b < 256; ++b) {
        const Rgb in = from_bytes({r, g, b});
        const Rgb out = back(forward(in));
        largest = std::max({largest, std::fabs(out.r - in.r), std::fabs(out.g - in.g), std::fabs(out.b - in.b)});
        off_by_a_step += !same_bytes(to_bytes(out), {r, g, b});
      }
    }
  }
  EXPECT_EQ(off_by_a_step, 0);
  EXPECT_LT(largest * 255, 1e-9) << "largest difference " << largest * 255 << " steps";
  ::testing::Test::RecordProperty("largest_difference_steps", short_number(largest * 255));
}

TEST(RoundTrip, AllColoursThroughHsv) { expect_all_colours_round_trip(rgb_to_hsv, hsv_to_rgb); }
TEST(RoundTrip, AllColoursThroughCmyk) { expect_all_colours_round_trip(rgb_to_cmyk, cmyk_to_rgb); }
TEST(RoundTrip, AllColoursThroughLab) { expect_all_colours_round_trip(rgb_to_lab, lab_to_rgb); }

// What a student pipes back in: the printed numbers, parsed again, give the same bytes.
TEST(RoundTrip, PrintedValuesGiveTheSameBytes) {
  long checked = 0;
  for (long code = 0; code < (1L << 24); code += 997) {
    const Rgb8 bytes{int(code >> 16), int(code >> 8 & 255), int(code & 255)};
    const AllModels all = all_models(from_bytes(bytes));
    for (const std::string& line :
         {format_rgb(all.bytes), format_cmyk(all.cmyk), format_hsv(all.hsv), format_lab(all.lab)}) {
      ASSERT_TRUE(same_bytes(parse_conversion(line).bytes, bytes)) << line;
    }
    ++checked;
  }
  EXPECT_GT(checked, 16000);
}

TEST(Lab, PublishedValuesOfThePrimaries) {
  // sRGB primaries in CIE L*a*b* (D65), as tabulated e.g. by Lindbloom's and EasyRGB's calculators.
  // They divide by the white 0.95047, 1, 1.08883; the matrix's own white (Z = 1.0890) moves b* by
  // up to 0.023, the price of exactly neutral greys.
  struct Known {
    Rgb rgb;
    Lab lab;
  };
  double worst = 0;
  for (const Known& k :
       {Known{{1, 0, 0}, {53.24, 80.09, 67.20}}, Known{{0, 1, 0}, {87.73, -86.18, 83.18}},
        Known{{0, 0, 1}, {32.30, 79.19, -107.86}}, Known{{1, 1, 1}, {100, 0, 0}}, Known{{0, 0, 0}, {0, 0, 0}}}) {
    const Lab lab = rgb_to_lab(k.rgb);
    worst = std::max({worst, std::fabs(lab.l - k.lab.l), std::fabs(lab.a - k.lab.a), std::fabs(lab.b - k.lab.b)});
    EXPECT_NEAR(lab.l, k.lab.l, 0.01);
    EXPECT_NEAR(lab.a, k.lab.a, 0.03);
    EXPECT_NEAR(lab.b, k.lab.b, 0.03);
  }
  RecordProperty("largest_difference_to_published", short_number(worst));
  for (int v = 0; v < 256; ++v) {
    const Lab grey = rgb_to_lab(from_bytes({v, v, v}));
    EXPECT_NEAR(grey.a, 0, 1e-12);
    EXPECT_NEAR(grey.b, 0, 1e-12);
  }
}

TEST(Lab, OutsideTheGamut) {
  EXPECT_TRUE(in_gamut(lab_to_rgb({50, 0, 0})));
  EXPECT_FALSE(in_gamut(lab_to_rgb({50, 120, 0})));
  EXPECT_FALSE(in_gamut({std::nan(""), 0, 0}));
}

TEST(Convert, PrintsFourLines) {
  const std::string text = format_all(parse_conversion("hsv=60,1,0.5"));
  std::istringstream lines(text);
  std::string rgb, cmyk, hsv, lab, more;
  std::getline(lines, rgb);
  std::getline(lines, cmyk);
  std::getline(lines, hsv);
  std::getline(lines, lab);
  EXPECT_EQ(rgb, "rgb=128,128,0");
  EXPECT_EQ(cmyk, "cmyk=0,0,1,0.5");
  EXPECT_EQ(hsv, "hsv=60,1,0.5");
  EXPECT_EQ(lab.rfind("lab=", 0), 0u);
  EXPECT_FALSE(std::getline(lines, more));
  EXPECT_EQ(text.back(), '\n');
}

TEST(Convert, EveryModelReachesTheSameColour) {
  for (const char* input : {"rgb=255,255,0", "cmyk=0,0,1,0", "hsv=60,1,1", "lab=97.14,-21.55,94.48"}) {
    EXPECT_EQ(format_rgb(parse_conversion(input).bytes), "rgb=255,255,0") << input;
  }
  EXPECT_EQ(format_all(parse_conversion("rgb=0,0,0")), "rgb=0,0,0\ncmyk=0,0,0,1\nhsv=0,0,0\nlab=0,0,0\n");
  EXPECT_EQ(format_all(parse_conversion("rgb=255,255,255")), "rgb=255,255,255\ncmyk=0,0,0,0\nhsv=0,0,1\nlab=100,0,0\n");
  EXPECT_EQ(format_hsv(parse_conversion("hsv=360,1,1").hsv), "hsv=0,1,1");
  EXPECT_EQ(format_hsv(parse_conversion("hsv=359.999,1,1").hsv), "hsv=0,1,1") << "never 360 on output";
}

TEST(Convert, BadInputIsAUsageError) {
  for (const char* bad : {"",
                          "hsv",
                          "hsv=",
                          "xyz=1,2,3",
                          "HSV=60,1,0.5",
                          "rgb=1,2",
                          "rgb=1,2,3,4",
                          "cmyk=0,0,0",
                          "hsv=60,1,0.5,",
                          "rgb=256,0,0",
                          "rgb=-1,0,0",
                          "hsv=361,1,1",
                          "hsv=60,1.5,1",
                          "cmyk=0,0,0,1.01",
                          "hsv=nan,1,1",
                          "rgb=inf,0,0",
                          "rgb=1e400,0,0",
                          "rgb= 1,2,3",
                          "rgb=1,,3",
                          "rgb=a,b,c",
                          "lab=50,120,0",
                          "lab=101,0,0",
                          "lab=50,nan,0",
                          "=1,2,3"}) {
    EXPECT_THROW(parse_conversion(bad), UsageError) << bad;
  }
  try {
    parse_conversion("hsv=60,1.5,1");
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("S"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cglab::color
