// accum_ops on real pixels: every patch of the three rows holds what the lecture's table says —
// the colour buffer's Ccol, the accumulation buffer before, and the result of glAccum(op, f) — on
// the context's own buffer and on the emulation, for every variant and for values outside the
// variants (f < 0, f > 1, a clamped clear value; results inside [-1, 1], where GL defines them). The table's values of
// the variants are chosen a quarter LSB or more away from a rounding tie, so both paths must hit them exactly.
#include <gtest/gtest.h>

#include "reference/accum_model.h"
#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using AccumOpsDemo = DemoClass;
#include "accum_ops.cpp"

namespace {

using cglab::accum_model::Formula;
using cglab::testing::DemoHarness;
constexpr int kSize = 256;

// The channel at a patch's probe pixel (the image's top row first).
int at(const cglab::Image& image, const Box& b) { return image.pixel(b.probe_x(), kSize - 1 - b.probe_y())[0]; }

// Each row of the picture against the table, with the model of the path in use: exact (to the
// nearest 8-bit value) for the emulation, and for Mesa's buffer the same (its truncation stays
// below a quarter LSB here).
void expect_table(const std::string& variant, const cglab::Settings& settings) {
  DemoHarness h(std::make_unique<AccumOpsDemo>(), variant, settings, kSize, kSize);
  const cglab::Image image = h.draw();
  const cglab::ParamValues& p = h.params();
  const Layout l(kSize, kSize);
  const GLenum op = GLenum(p.choice_value("op"));
  for (int i = 0; i < kPatches; ++i) {
    Formula m{.acc = 0, .colour = kColours[i]};
    m.clear(p.num("clear"));
    if (p.on("preload")) m.apply(GL_LOAD, 1.0);
    const int before = cglab::accum_model::channel_of(m.acc);
    m.apply(op, p.num("f"));
    const int after = cglab::accum_model::channel_of(op == GL_RETURN ? m.colour : m.acc);
    const std::string where = variant + " patch " + std::to_string(i) + " accum=" + p.text("accum");
    EXPECT_EQ(at(image, l.cell(kColourRow, i)), cglab::accum_model::channel_of(kColours[i])) << where;
    EXPECT_EQ(at(image, l.cell(kBeforeRow, i)), op == GL_RETURN ? cglab::accum_model::channel_of(kColours[i]) : before)
        << where;
    EXPECT_EQ(at(image, l.cell(kAfterRow, i)), after) << where;
  }
  EXPECT_LE(h.metric("max_table_error_lsb"), 0.5);
  EXPECT_EQ(h.metric("accum_native"), p.text("accum") == "emulated" ? 0 : 1);
}

TEST(AccumOps, EveryVariantEqualsTheTableOnBothPaths) {
  for (const char* variant : {"accum", "load", "add", "mult", "return"}) {
    expect_table(variant, {});
    expect_table(variant, {{"accum", "emulated"}});
  }
}

TEST(AccumOps, NegativeAndLargeFactorsAndAClampedClearValue) {
  for (const char* accum : {"auto", "emulated"}) {
    expect_table("accum", {{"f", "-0.3"}, {"clear", "0.85"}, {"accum", accum}});
    expect_table("accum", {{"f", "1.2"}, {"clear", "-0.35"}, {"accum", accum}});
    expect_table("accum", {{"f", "0.3"}, {"clear", "-1.7"}, {"accum", accum}});  // glClearAccum clamps to -1
    expect_table("load", {{"f", "-0.45"}, {"accum", accum}});
    expect_table("return", {{"f", "-1.1"}, {"accum", accum}});  // everything clamps to 0
  }
}

// Split into n steps the operation gives the same table values; Mesa's buffer truncates each step
// and loses up to n/32767 (here 64 steps: at most half an LSB), the emulation nothing.
TEST(AccumOps, StepsKeepTheResultUpToNativeTruncation) {
  for (const char* accum : {"auto", "emulated"}) {
    DemoHarness h(std::make_unique<AccumOpsDemo>(), "accum", {{"passes", "64"}, {"accum", accum}}, kSize, kSize);
    h.draw();
    EXPECT_LE(h.metric("max_table_error_lsb"), std::string(accum) == "auto" ? 0.75 : 0.25) << accum;
    EXPECT_EQ(h.metric("operations"), 64);
  }
}

TEST(AccumOps, ARootOfANegativeFactorIsRefused) {
  EXPECT_THROW(DemoHarness(std::make_unique<AccumOpsDemo>(), "mult", {{"f", "-0.5"}, {"passes", "4"}}, kSize, kSize),
               cglab::UsageError);
}

TEST(AccumOps, AlwaysAsksForAnAccumulationBufferWhereOffered) {
  AccumOpsDemo demo;
  cglab::ParamValues p(demo.info().params);
  EXPECT_TRUE(demo.needs(p).accum_if_offered);
  p.set("accum", "emulated");
  EXPECT_EQ(demo.needs(p), cglab::FramebufferNeeds{});
}

}  // namespace
