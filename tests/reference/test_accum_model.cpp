// reference/accum_model.h on its own: the lecture's table as written, and the properties of the
// model of Mesa's 16-bit buffer that tests/gl/test_accum.cpp checks against real read-backs.
#include <gtest/gtest.h>

#include "reference/accum_model.h"

namespace cglab::accum_model {
namespace {

TEST(AccumFormula, EachOperationIsTheLecturesFormula) {
  Formula m{.acc = 0.2, .colour = 0.6};
  m.apply(GL_ACCUM, 0.5);  // f·Ccol + Cacc
  EXPECT_DOUBLE_EQ(m.acc, 0.5);
  m.apply(GL_LOAD, 0.25);  // f·Ccol
  EXPECT_DOUBLE_EQ(m.acc, 0.15);
  m.apply(GL_ADD, 0.35);  // f + Cacc
  EXPECT_DOUBLE_EQ(m.acc, 0.5);
  m.apply(GL_MULT, -1.5);  // f·Cacc
  EXPECT_DOUBLE_EQ(m.acc, -0.75);
  m.apply(GL_RETURN, -1);  // Ccol = f·Cacc, clamped
  EXPECT_DOUBLE_EQ(m.colour, 0.75);
  m.apply(GL_RETURN, 2);
  EXPECT_DOUBLE_EQ(m.colour, 0.0);
  m.clear(-4);
  EXPECT_DOUBLE_EQ(m.acc, -1.0);
}

TEST(AccumFormula, ColourChannelsRoundToNearest) {
  EXPECT_EQ(channel_of(colour_of(77)), 77);
  EXPECT_EQ(channel_of(1.7), 255);
  EXPECT_EQ(channel_of(-0.2), 0);
  EXPECT_EQ(channel_of(100.4 / 255), 100);
  EXPECT_EQ(channel_of(100.6 / 255), 101);
}

TEST(AccumMesa16, TruncatesEachTermTowardZero) {
  Mesa16 m{.acc = 0, .colour = colour_of(255)};
  m.apply(GL_ACCUM, 1.0f / 1024);  // 32767/1024 = 31.999 -> 31
  EXPECT_EQ(m.acc, 31);
  m.apply(GL_ADD, -1.0f / 65536);  // -0.49999 -> 0
  EXPECT_EQ(m.acc, 31);
  m.apply(GL_MULT, 0.99f);  // 30.69 -> 30
  EXPECT_EQ(m.acc, 30);
}

TEST(AccumMesa16, WrapsAroundPastPlusMinusOne) {
  Mesa16 m{.acc = 0, .colour = 0.8};
  m.apply(GL_LOAD, 1);
  m.apply(GL_ACCUM, 1);  // 26213 + 26213 = 52426 = -13110 in 16 bits
  EXPECT_NEAR(m.value(), -0.4, 1e-3);
  m.apply(GL_RETURN, -1);
  EXPECT_NEAR(m.colour, 0.4, 1e-3);
  Mesa16 load{.acc = 0, .colour = 1};
  load.apply(GL_LOAD, 1.5f);  // 49150 = -16386
  EXPECT_NEAR(load.value(), -0.5, 1e-3);
}

TEST(AccumMesa16, ClearValuesAreClampedThenTruncated) {
  Mesa16 m;
  m.clear(2);
  EXPECT_EQ(m.acc, 32767);
  m.clear(-0.5);
  EXPECT_EQ(m.acc, -16383);
}

}  // namespace
}  // namespace cglab::accum_model
