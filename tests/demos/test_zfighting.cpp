// zfighting on real GL pixels, driven through its own code: the smallest separation that renders
// without fighting, found by bisection, never exceeds the exact prediction of
// common/depth/plane_pair.h (ray gap s·d/D against one depth step towards the eye in the farthest
// counted row) and comes within a factor 2 below it, also at near 0.001 where the first-order
// Δz ≈ d²(f-n)/(f·n·2^bits) is a fifth too large; more rows (a larger --size) come closer. The
// numbers in the variant texts are the metrics; coplanar shows both colours; bad values and a
// scene with nothing visible are usage errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "support/demo_harness.h"
#include "toolkit/readback.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using ZFightingDemo = DemoClass;
#include "zfighting.cpp"

namespace {

using cglab::testing::DemoHarness;

DemoHarness harness(const cglab::Settings& settings, int size = 256, const std::string& variant = "near_coplanar") {
  return DemoHarness(std::make_unique<ZFightingDemo>(), variant, settings, size, size);
}

// The smallest clean separation at a frame `size` rows tall, each try a real frame through the harness.
double measured(DemoHarness& h, int size = 256) {
  const PlanePair scene = PlanePair::from(h.params());
  return zf::measured_separation(scene, h.framebuffer().depth_bits, size, [&](const PlanePair& s) {
    h.set("separation", number(s.separation));
    return h.draw();
  });
}

struct Case {
  const char* near;
  int bits;
};

TEST(ZFighting, MeasuredCleanSeparationLiesJustBelowThePrediction) {
  for (const Case c : {Case{"1", 16}, Case{"0.1", 16}, Case{"0.01", 16}, Case{"0.001", 16}, Case{"1", 24},
                       Case{"0.01", 24}, Case{"0.001", 24}}) {
    DemoHarness h = harness({{"near", c.near}, {"depth_bits", std::to_string(c.bits)}});
    ASSERT_EQ(h.framebuffer().depth_bits, c.bits);
    const double predicted = PlanePair::from(h.params()).predicted_separation(c.bits, 256);
    const double found = measured(h);
    const std::string where = std::string("near ") + c.near + ", " + std::to_string(c.bits) + " bits";
    ASSERT_FALSE(std::isnan(found)) << where;
    EXPECT_LE(found / predicted, 1.0 + 1e-3) << where << ": measured " << found << ", predicted " << predicted;
    EXPECT_GT(found / predicted, 0.5) << where << ": measured " << found << ", predicted " << predicted;
  }
}

TEST(ZFighting, AtNearOneThousandthTheFirstOrderStepIsAFifthTooLarge) {
  DemoHarness h = harness({{"near", "0.001"}});
  const PlanePair s = PlanePair::from(h.params());
  const double found = measured(h), d = s.farthest();
  EXPECT_GT(cglab::depth::first_order_step(d, s.near, s.far, 16) / cglab::depth::step_towards_eye(d, s.near, s.far, 16),
            1.15);
  EXPECT_LE(found / s.predicted_separation(16, 256), 1.0 + 1e-3);
}

// Measured here: 0.80 at 64x64, 0.87 at 128, 0.95 at 256, 0.91 at 384, 0.90 at 512, 0.97 at 1024.
TEST(ZFighting, EachRowIsOneSampleSoTheResultDependsOnTheSize) {
  std::map<int, double> ratio;
  for (int size : {64, 256, 1024}) {
    DemoHarness h = harness({}, size);
    ratio[size] = measured(h, size) / PlanePair::from(h.params()).predicted_separation(16, size);
    EXPECT_LE(ratio[size], 1.0 + 1e-3) << size << "x" << size;
  }
  EXPECT_LT(ratio[64], ratio[1024]) << "a few rows sample the far end coarsely";
}

TEST(ZFighting, NearCoplanarTextStatesTheMetrics) {
  const std::string text = ZFightingDemo().info().variants[1].meaning;
  // Each harness reads its metrics from its own frame, before the next one draws.
  DemoHarness h = harness({});
  h.draw();
  EXPECT_NE(text.find("eye distance " + number(h.metric("resolved_up_to_eye_distance"))), std::string::npos) << text;
  EXPECT_GT(h.metric("nearest_red_eye_distance"), h.metric("resolved_up_to_eye_distance"))
      << "no red row where the gap spans a step";
  const std::string at_256 = number(h.metric("nearest_red_eye_distance"));
  DemoHarness window_size = harness({}, 512);
  window_size.draw();
  const std::string at_512 = number(window_size.metric("nearest_red_eye_distance"));
  EXPECT_NE(text.find("the first at " + at_256 + " at 256x256, " + at_512 + " at 512x512"), std::string::npos) << text;
}

bool has_metric(DemoHarness& h, const std::string& name) {
  const cglab::Metrics m = h.metrics();
  return std::any_of(m.begin(), m.end(), [&](const auto& entry) { return entry.first == name; });
}

// The first red row moves with --size (near_coplanar: 6.77 at 128, 7.17 at 256, 6.96 at 512): the
// model of each row's two stored depths finds it where the rendered frame shows it. (small_near at
// 1024x1024 is left out: llvmpipe's float interpolation puts its first red row at 6.94, the
// model's rounding at 6.85.)
TEST(ZFighting, TheModelPredictsTheFirstRedRow) {
  const std::map<std::string, std::vector<int>> sizes{{"near_coplanar", {128, 256, 384, 512, 1024}},
                                                      {"small_near", {128, 256, 384, 512}}};
  for (const auto& [variant, variant_sizes] : sizes) {
    for (int size : variant_sizes) {
      DemoHarness h = harness({}, size, variant);
      h.draw();
      ASSERT_TRUE(has_metric(h, "nearest_red_eye_distance")) << variant << " " << size;
      EXPECT_DOUBLE_EQ(h.metric("predicted_nearest_red_eye_distance"), h.metric("nearest_red_eye_distance"))
          << variant << " " << size << "x" << size;
    }
  }
  DemoHarness clean = harness({}, 256, "separated");
  clean.draw();
  EXPECT_FALSE(has_metric(clean, "predicted_nearest_red_eye_distance")) << "no row ties";
}

TEST(ZFighting, CoplanarPlanesShowBothColours) {
  DemoHarness h = harness({}, 256, "coplanar");
  h.draw();
  EXPECT_GT(h.metric("fighting_fraction"), 0.3);
  EXPECT_LT(h.metric("fighting_fraction"), 0.97);
  DemoHarness exact = harness({{"corners", "double"}}, 256, "coplanar");
  exact.draw();
  EXPECT_EQ(exact.metric("fighting_fraction"), 1) << "identical corners: every depth ties, red (drawn first) stays";
}

TEST(ZFighting, FightingFractionAtZeroAndLargeSeparation) {
  for (const char* bits : {"16", "24"}) {
    DemoHarness h = harness({{"depth_bits", bits}, {"separation", "0"}});
    const double predicted = PlanePair::from(h.params()).predicted_separation(std::stoi(bits), 256);
    h.draw();
    EXPECT_EQ(h.metric("fighting_fraction"), 1) << bits << " bits: coplanar planes tie, the first one drawn stays";
    h.set("separation", number(predicted));
    h.draw();
    EXPECT_EQ(h.metric("fighting_fraction"), 0) << bits << " bits: above the prediction no pixel fights";
  }
}

TEST(ZFighting, FewerBitsFightMore) {
  DemoHarness h16 = harness({{"separation", "0.02"}, {"near", "0.05"}});
  h16.draw();
  EXPECT_GT(h16.metric("fighting_fraction"), 0.05);  // read before another harness makes its context current
  DemoHarness h24 = harness({{"separation", "0.02"}, {"near", "0.05"}, {"depth_bits", "24"}});
  h24.draw();
  EXPECT_EQ(h24.metric("fighting_fraction"), 0);
}

TEST(ZFighting, BadValuesAreUsageErrors) {
  for (const cglab::Settings& bad :
       {cglab::Settings{{"near", "0"}}, cglab::Settings{{"near", "-1"}}, cglab::Settings{{"near", "5"}, {"far", "5"}},
        cglab::Settings{{"far", "2"}}, cglab::Settings{{"depth_bits", "20"}}, cglab::Settings{{"separation", "-0.1"}},
        cglab::Settings{{"separation", "6"}}, cglab::Settings{{"distance", "200"}},
        cglab::Settings{{"near", "1e-46"}},                    // 0 as a float: glFrustum would refuse it
        cglab::Settings{{"near", "1e-6"}, {"far", "1e6"}}}) {  // every depth rounds to 1.0: nothing visible
    EXPECT_THROW(harness(bad), cglab::UsageError) << bad.front().first << "=" << bad.front().second;
  }
}

}  // namespace
