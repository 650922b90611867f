// stencil_ops on real GL pixels, every variant driven through its own code: the stencil buffer it
// leaves holds, at every pixel away from a shape's edge, what the CPU model of
// reference/stencil_model.h predicts for the start value (uniform or band) and the shapes (bars or
// discs) covering that pixel one after the other, with the variant's glStencilFunc, masks and
// glStencilOp, dpfail below the occluder; the stencil view shows each value's ramp colour; the
// metrics count what the buffer holds.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "reference/stencil_model.h"
#include "support/demo_harness.h"
#include "toolkit/readback.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using StencilOpsDemo = DemoClass;
#include "stencil_ops.cpp"

namespace {

using cglab::testing::DemoHarness;
namespace st = cglab::stencil;
constexpr int kSize = 256;
constexpr double kPixel = 2.0 / kSize, kMargin = 1.5 * kPixel;  // edges closer than this are skipped

// The stencil value the model expects at (x, y) in NDC, or -1 within kMargin of an edge.
int expected_value(const cglab::ParamValues& p, double x, double y) {
  const auto near_edge = [](double distance) { return std::abs(distance) < kMargin; };
  int stored = p.integer("start_value");
  if (p.text("start") == "bands") {
    const double band = (x + 1) / (2.0 / kBands);
    if (near_edge((band - std::round(band)) * 2.0 / kBands)) return -1;
    stored = (stored + int(std::floor(band))) % 256;
  }
  st::State s;
  s.func = GLenum(p.choice_value("func"));
  s.ref = p.integer("ref");
  s.value_mask = std::uint8_t(p.integer("value_mask"));
  s.write_mask = std::uint8_t(p.integer("write_mask"));
  s.sfail = GLenum(p.choice_value("sfail"));
  s.dpfail = GLenum(p.choice_value("dpfail"));
  s.dppass = GLenum(p.choice_value("dppass"));
  if (p.on("occluder") && near_edge(y)) return -1;
  const bool depth_passed = !(p.on("occluder") && y < 0);
  const int count = p.integer("shapes");
  for (int i = 0; i < count; ++i) {
    double distance;  // signed: > 0 outside the shape
    if (p.text("shape") == "bars") {
      distance = std::abs(y) - 0.7 * (count - i) / count;
    } else {
      const double ring = count > 1 ? 0.3 : 0.0, a = std::numbers::pi / 2 + i * 2 * std::numbers::pi / count;
      distance = std::hypot(x - ring * std::cos(a), y - ring * std::sin(a)) - 0.55;
    }
    if (near_edge(distance)) return -1;
    if (distance < 0) stored = st::after_fragment(s, std::uint8_t(stored), depth_passed);
  }
  return stored;
}

class EveryVariant : public testing::TestWithParam<std::string> {};

TEST_P(EveryVariant, StencilBufferMatchesTheModel) {
  DemoHarness h(std::make_unique<StencilOpsDemo>(), GetParam(), {}, kSize, kSize);
  const cglab::Image image = h.draw();
  const cglab::BufferValues<std::uint8_t> stencil = cglab::read_stencil(kSize, kSize);
  long checked = 0;
  std::set<int> present;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      present.insert(stencil.at(x, y));
      const int want = expected_value(h.params(), (x + 0.5) * kPixel - 1, (y + 0.5) * kPixel - 1);
      if (want < 0) continue;
      ++checked;
      ASSERT_EQ(int(stencil.at(x, y)), want) << GetParam() << " at pixel " << x << "," << y;
      if (h.params().text("view") == "stencil") {  // the view shows the value's ramp colour
        const st::Rgb c = st::ramp_colour(want, h.params().integer("levels"));
        ASSERT_EQ(image.pixel(x, kSize - 1 - y)[0], std::lround(c.r * 255)) << x << "," << y;
        ASSERT_EQ(image.pixel(x, kSize - 1 - y)[2], std::lround(c.b * 255)) << x << "," << y;
      }
    }
  }
  EXPECT_GT(checked, kSize * kSize * 8 / 10) << "most pixels are away from an edge";
  EXPECT_EQ(h.metric("distinct_stencil_values"), double(present.size()));
}

std::vector<std::string> variant_names() {
  std::vector<std::string> names;
  for (const cglab::Variant& v : StencilOpsDemo().info().variants) names.push_back(v.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(StencilOps, EveryVariant, testing::ValuesIn(variant_names()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(StencilOps, DepthComplexityCountsTheDiscsCoveringAPixel) {
  DemoHarness h(std::make_unique<StencilOpsDemo>(), "depth_complexity", {}, kSize, kSize);
  h.draw();
  EXPECT_EQ(cglab::stencil_at(kSize / 2, kSize / 2), 4) << "the centre lies in all four discs";
  EXPECT_EQ(cglab::stencil_at(2, 2), 0) << "a corner in none";
  const double total = h.metric("pixels_with_stencil_0") + h.metric("pixels_with_stencil_1") +
                       h.metric("pixels_with_stencil_2") + h.metric("pixels_with_stencil_3") +
                       h.metric("pixels_with_stencil_4");
  EXPECT_EQ(total, kSize * kSize);
}

}  // namespace
