// Live edits within limits that depend on other parameters: a number stops at the limit, a choice
// keeps its value, the parameters always end valid.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/param_limits.h"

namespace cglab {
namespace {

std::vector<ParamSpec> specs() {
  return {ParamSpec::number("near", 1, 0, 1000, "near plane"), ParamSpec::number("far", 10, 0, 1e6, "far plane"),
          ParamSpec::integral("shininess", 16, 0, 128, "S"), ParamSpec::number("factor", 4, 1, 8, "factor"),
          ParamSpec::choice("bits", "16", {{"16", 16}, {"24", 24}}, "depth bits")};
}

// What the demos' validate() checks: far > near, S · factor ≤ 128, and no 24 bits in this "window".
void check(const ParamValues& p) {
  if (p.num("far") <= p.num("near")) throw UsageError("far must be greater than near");
  if (p.num("shininess") * p.num("factor") > 128) throw UsageError("shininess * factor must be <= 128");
  if (p.text("bits") != "16") throw UsageError("this needs other buffers");
}

TEST(ParamLimits, AcceptedValueIsSetAndSaysNothing) {
  const auto s = specs();
  ParamValues p(s);
  EXPECT_EQ(set_towards(p, "far", "20", [&] { check(p); }), "");
  EXPECT_DOUBLE_EQ(p.num("far"), 20);
}

TEST(ParamLimits, NumberStopsJustBeforeALimitOnAnotherParameter) {
  const auto s = specs();
  ParamValues p(s);
  const std::string why = set_towards(p, "far", "0.5", [&] { check(p); });
  EXPECT_EQ(p.text("far"), "1.00001");  // the accepted value nearest to the limit, with six significant digits
  EXPECT_EQ(why, "stopped at " + p.text("far") + ": far must be greater than near");
  EXPECT_NO_THROW(check(p));
  // From the other side: near dragged up to far = 10.
  set_towards(p, "far", "10", [&] { check(p); });
  set_towards(p, "near", "500", [&] { check(p); });
  EXPECT_EQ(p.text("near"), "9.99999");
  // Where six digits cannot stop before the limit, every digit does.
  set_towards(p, "near", "1", [&] { check(p); });
  set_towards(p, "far", "1.000001", [&] { check(p); });
  set_towards(p, "near", "2", [&] { check(p); });
  EXPECT_GT(p.num("near"), 1.0000009);
  EXPECT_NO_THROW(check(p));
}

TEST(ParamLimits, IntegerStopsAtTheLastWholeNumberAccepted) {
  const auto s = specs();
  ParamValues p(s);
  const std::string why = set_towards(p, "shininess", "100", [&] { check(p); });
  EXPECT_EQ(p.integer("shininess"), 32);  // 32 · 4 = 128
  EXPECT_EQ(why, "stopped at 32: shininess * factor must be <= 128");
}

TEST(ParamLimits, RangeIsALimitToo) {
  const auto s = specs();
  ParamValues p(s);
  const std::string why = set_towards(p, "factor", "9", [&] { check(p); });
  EXPECT_EQ(p.text("factor"), "8");
  EXPECT_EQ(why, "stopped at 8: parameter factor: '9' is outside [1, 8]");
}

TEST(ParamLimits, RefusedChoiceAndNonsenseKeepTheValue) {
  const auto s = specs();
  ParamValues p(s);
  EXPECT_EQ(set_towards(p, "bits", "24", [&] { check(p); }), "this needs other buffers");
  EXPECT_EQ(p.text("bits"), "16");
  EXPECT_FALSE(set_towards(p, "far", "nan", [&] { check(p); }).empty());
  EXPECT_DOUBLE_EQ(p.num("far"), 10);
  // Already at the limit: nothing nearer to give, the value stays and the reason shows.
  set_towards(p, "shininess", "32", [&] { check(p); });
  EXPECT_EQ(set_towards(p, "shininess", "40", [&] { check(p); }), "shininess * factor must be <= 128");
  EXPECT_EQ(p.integer("shininess"), 32);
}

}  // namespace
}  // namespace cglab
