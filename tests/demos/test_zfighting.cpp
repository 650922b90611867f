// zfighting on real GL pixels: the smallest separation that renders without fighting, found by
// bisection, lies within 0.25x..4x of the first-order depth step Δz ≈ z²·(f-n)/(f·n·2^bits);
// the fighting fraction is > 0 for coplanar planes and 0 well above Δz; bad values are usage errors.
#include <gtest/gtest.h>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using ZFightingDemo = DemoClass;
#include "zfighting.cpp"

namespace {

using cglab::testing::DemoHarness;

DemoHarness harness(const cglab::Settings& settings) {
  return DemoHarness(std::make_unique<ZFightingDemo>(), "coplanar", settings, 256, 256);
}

// The fighting fraction of one real frame at this separation.
double fighting_at(DemoHarness& h, double separation) {
  h.set("separation", number(separation));
  return fighting_fraction(h.draw(), plane_pair(h.params()));
}

struct Case {
  const char* near;
  const char* far;
  int bits;
};

TEST(ZFighting, MinimalSeparationMatchesDepthResolution) {
  for (const Case c : {Case{"1", "100", 16}, Case{"0.01", "100", 16}, Case{"0.1", "1000", 16}, Case{"1", "100", 24},
                       Case{"0.01", "100", 24}}) {
    DemoHarness h = harness({{"near", c.near}, {"far", c.far}, {"depth_bits", std::to_string(c.bits)}});
    ASSERT_EQ(h.framebuffer().depth_bits, c.bits);
    const PlanePair scene = plane_pair(h.params());
    const double predicted = predicted_separation(scene, c.bits);
    const double measured =
        minimal_separation(predicted, room_for_separation(scene), [&](double sep) { return fighting_at(h, sep) > 0; });
    const std::string where = std::string("near ") + c.near + " far " + c.far + " bits " + std::to_string(c.bits);
    ASSERT_FALSE(std::isnan(measured)) << where;
    EXPECT_GT(measured / predicted, 0.25) << where << ": measured " << measured << ", predicted " << predicted;
    EXPECT_LT(measured / predicted, 4.0) << where << ": measured " << measured << ", predicted " << predicted;
  }
}

TEST(ZFighting, FightingFractionAtZeroAndLargeSeparation) {
  for (const char* bits : {"16", "24"}) {
    DemoHarness h = harness({{"depth_bits", bits}});
    const double predicted = predicted_separation(plane_pair(h.params()), std::stoi(bits));
    EXPECT_GT(fighting_at(h, 0), 0.5) << bits << " bits: coplanar planes tie, the first one drawn stays";
    EXPECT_EQ(fighting_at(h, 16 * predicted), 0) << bits << " bits";
  }
}

TEST(ZFighting, FewerBitsFightMore) {
  DemoHarness h16 = harness({{"near", "0.05"}});
  const double fraction16 = fighting_at(h16, 0.02);
  DemoHarness h24 = harness({{"near", "0.05"}, {"depth_bits", "24"}});
  EXPECT_GT(fraction16, 0.05);
  EXPECT_EQ(fighting_at(h24, 0.02), 0);
}

TEST(ZFighting, BadValuesAreUsageErrors) {
  for (const cglab::Settings& bad :
       {cglab::Settings{{"near", "0"}}, cglab::Settings{{"near", "-1"}}, cglab::Settings{{"near", "5"}, {"far", "5"}},
        cglab::Settings{{"far", "2"}}, cglab::Settings{{"depth_bits", "20"}}, cglab::Settings{{"separation", "-0.1"}},
        cglab::Settings{{"separation", "6"}}, cglab::Settings{{"distance", "200"}}}) {
    EXPECT_THROW(harness(bad), cglab::UsageError) << bad.front().first << "=" << bad.front().second;
  }
}

}  // namespace
