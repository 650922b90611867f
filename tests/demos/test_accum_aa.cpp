// accum_aa on real pixels: the slide's anti-aliasing is n images of the scene shifted by the jitter
// offsets, averaged. So a pixel near an edge of the card (orange over the sky) must hold the
// average of the n colours its centre sees through the n shifted cameras: with k of n offsets
// inside the card, ((n - k)·sky + k·card)/n. The test projects the card with the demo's own camera
// and counts k for every pixel around its top corner, for 1, 8 and 66 passes, on the context's
// own accumulation buffer and on the emulation.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using AccumAADemo = DemoClass;
#include "accum_aa.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

// Whether p lies inside the convex polygon (counter-clockwise).
bool inside(const std::vector<glm::dvec2>& polygon, glm::dvec2 p) {
  for (size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0) return false;
  }
  return true;
}

void expect_coverage_average(int passes, const std::string& accum) {
  DemoHarness h(std::make_unique<AccumAADemo>(), "anti_aliasing_mittels_accumulation_buffer",
                {{"passes", std::to_string(passes)}, {"accum", accum}, {"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  std::vector<glm::dvec2> card;
  for (const glm::dvec3& c : card_corners()) card.push_back(window_of(c, kSize, kSize));
  const std::vector<cglab::accum::JitterPoint> offsets = cglab::accum::jitter_offsets(passes);
  const int sky = 20, orange = 255;  // red channel of glClearColor(0.08, ...) and of the card
  const glm::dvec2 top = card[3];
  int partial = 0, checked = 0;
  for (int y = int(top.y) - 12; y < int(top.y); ++y) {
    for (int x = int(top.x) - 10; x < int(top.x) + 10; ++x) {
      int k = 0;
      for (const auto& j : offsets) k += inside(card, {x + 0.5 - j.x, y + 0.5 - j.y});
      const double want = (double(passes - k) * sky + double(k) * orange) / passes;
      const int got = image.pixel(x, kSize - 1 - y)[0];
      ASSERT_NEAR(got, want, 1.0) << passes << " passes, accum=" << accum << ", pixel " << x << "," << y << ", " << k
                                  << " of " << passes << " offsets inside";
      partial += k > 0 && k < passes;
      ++checked;
    }
  }
  if (passes > 1) {
    EXPECT_GT(partial, 10) << "the edge pixels hold intermediate values";
  } else {
    EXPECT_EQ(partial, 0);
  }
  EXPECT_EQ(h.metric("passes_rendered"), passes);
}

TEST(AccumAA, EdgePixelsAverageTheShiftedImages) {
  for (const int passes : {1, 8, 66}) {
    expect_coverage_average(passes, "auto");
    expect_coverage_average(passes, "emulated");
  }
}

TEST(AccumAA, OnePassAsksForNoAccumulationBuffer) {
  DemoHarness one(std::make_unique<AccumAADemo>(), "ohne_anti_aliasing", {}, 64, 64);
  EXPECT_EQ(one.framebuffer().accum_bits, 0);
  one.draw();
  EXPECT_EQ(one.metric("passes_rendered"), 1);
  EXPECT_EQ(one.metric("accum_bits"), 0) << "no glAccum at all";
  DemoHarness eight(std::make_unique<AccumAADemo>(), "anti_aliasing_mittels_accumulation_buffer", {}, 64, 64);
  EXPECT_EQ(eight.framebuffer().accum_bits, 16) << "OSMesa offers one";
}

TEST(AccumAA, PassCountsWithoutJitterOffsetsAreRefused) {
  for (const char* passes : {"5", "32", "1000"}) {
    EXPECT_THROW(DemoHarness(std::make_unique<AccumAADemo>(), "ohne_anti_aliasing", {{"passes", passes}}, 64, 64),
                 cglab::UsageError)
        << passes;
  }
}

}  // namespace
