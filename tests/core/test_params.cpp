// Parameters: strict parsing, ranges, choices and the --list-params format.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/params.h"

namespace cglab {
namespace {

std::vector<ParamSpec> specs() {
  return {ParamSpec::number("radius", 0.5, 0.1, 1.0, "size"), ParamSpec::integral("ref", 1, 0, 255, "reference"),
          ParamSpec::choice("func", "less", {{"less", 513}, {"equal", 514}}, "comparison"),
          ParamSpec::toggle("test", true, "enable")};
}

TEST(Params, DefaultsAndTypedAccess) {
  const auto s = specs();
  ParamValues p(s);
  EXPECT_DOUBLE_EQ(p.num("radius"), 0.5);
  EXPECT_EQ(p.integer("ref"), 1);
  EXPECT_EQ(p.choice_value("func"), 513);
  EXPECT_TRUE(p.on("test"));
}

TEST(Params, RejectsBadValues) {
  const auto s = specs();
  ParamValues p(s);
  for (const char* bad : {"nan", "inf", "-inf", "", "0.5x", "1e999", "2", "0.05"}) {
    EXPECT_THROW(p.set("radius", bad), UsageError) << bad;
  }
  EXPECT_THROW(p.set("ref", "1.5"), UsageError);
  EXPECT_THROW(p.set("ref", "256"), UsageError);
  EXPECT_THROW(p.set("func", "LESS"), UsageError);
  EXPECT_THROW(p.set("nope", "1"), UsageError);
  EXPECT_THROW(parse_assignment("radius"), UsageError);
  EXPECT_THROW(parse_assignment("=1"), UsageError);
  EXPECT_EQ(parse_assignment("a=b=c"), std::make_pair(std::string("a"), std::string("b=c")));
  EXPECT_DOUBLE_EQ(p.num("radius"), 0.5) << "a rejected value leaves the old one";
}

TEST(Params, AcceptsBoundsAndNormalises) {
  const auto s = specs();
  ParamValues p(s);
  p.set("radius", "1");
  p.set("ref", "255");
  p.set("func", "equal");
  EXPECT_DOUBLE_EQ(p.num("radius"), 1.0);
  EXPECT_EQ(p.integer("ref"), 255);
  EXPECT_EQ(p.choice_value("func"), 514);
  p.reset();
  EXPECT_EQ(p.text("func"), "less");
}

// A value is kept exactly as the number it reads as (shortest round-trip text), not rounded to 6
// digits: 0.1234567891 stays itself and two values 1e-4 apart at 100 stay apart.
TEST(Params, ValuesAreKeptExactly) {
  const std::vector<ParamSpec> s = {ParamSpec::number("far", 10, 0, 1e5, "far plane"),
                                    ParamSpec::number("separation", 1.0 / 3, 0, 2, "eye distance")};
  ParamValues p(s);
  EXPECT_EQ(p.num("separation"), 1.0 / 3) << "a default is exact too";
  p.set("separation", "0.1234567891");
  EXPECT_EQ(p.text("separation"), "0.1234567891");
  EXPECT_EQ(p.num("separation"), 0.1234567891);
  p.set("far", "100.0001");
  EXPECT_EQ(p.num("far"), 100.0001);
  EXPECT_GT(p.num("far"), 100.0);
  p.set("far", "1e3");
  EXPECT_EQ(p.text("far"), "1000");
}

// A mistyped name or choice suggests the nearest; text echoed in a message has no line break.
TEST(Params, MessagesSuggestAndEscape) {
  const auto s = specs();
  ParamValues p(s);
  const auto message = [&](const std::string& name, const std::string& value) {
    try {
      p.set(name, value);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("radus", "1").rfind("unknown parameter 'radus' (did you mean 'radius'?)", 0), 0u);
  EXPECT_NE(message("func", "equl").find("(did you mean 'equal'?)"), std::string::npos);
  EXPECT_EQ(message("func", "xyz").find("did you mean"), std::string::npos);
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"a\nb", "1"}, {"radius", "1\n2"}, {"func", "x\ny"}}) {
    const std::string m = message(name, value);
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_NE(m.find("\\n"), std::string::npos) << m;
  }
}

// What the demo's own code reads: a name it never declared or an accessor of the wrong kind is
// its programming error (InternalError), while the same name given by the user is a usage error.
TEST(Params, TheDemosMistakesAreInternalErrors) {
  const auto s = specs();
  ParamValues p(s);
  EXPECT_THROW(p.set("radus", "0.5"), UsageError);
  for (const char* misspelled : {"radus", "", "Radius"}) {
    EXPECT_THROW(p.num(misspelled), InternalError) << misspelled;
    EXPECT_THROW(p.integer(misspelled), InternalError) << misspelled;
    EXPECT_THROW(p.on(misspelled), InternalError) << misspelled;
    EXPECT_THROW(p.text(misspelled), InternalError) << misspelled;
    EXPECT_THROW(p.choice_value(misspelled), InternalError) << misspelled;
    EXPECT_THROW(p.choice_index(misspelled), InternalError) << misspelled;
  }
  EXPECT_THROW(p.num("func"), InternalError) << "a choice read as a number";
  EXPECT_THROW(p.integer("radius"), InternalError) << "a fractional number read as an integer";
  EXPECT_THROW(p.on("func"), InternalError) << "a choice that is not off|on read as a toggle";
  EXPECT_THROW(p.on("radius"), InternalError);
  EXPECT_THROW(p.choice_value("ref"), InternalError) << "a number read as a choice";
  EXPECT_THROW(p.choice_index("radius"), InternalError);
  try {
    p.num("radus");
  } catch (const InternalError& e) {
    EXPECT_STREQ(e.what(), "num(\"radus\"): the demo declares no such parameter (declared: radius, ref, func, test)");
  }
  try {
    p.on("func");
  } catch (const InternalError& e) {
    EXPECT_STREQ(e.what(), "on(\"func\"): the parameter is a choice");
  }
  // Every kind still reads as what it is, and as text.
  EXPECT_DOUBLE_EQ(p.num("ref"), 1);
  EXPECT_EQ(p.choice_index("test"), 1);
  EXPECT_EQ(p.text("radius"), "0.5");
}

TEST(Params, ListingFormat) {
  const auto s = specs();
  EXPECT_EQ(s[0].listing(s[0].default_value), "radius\t0.5\t0.1\t1\tsize");
  EXPECT_EQ(s[1].listing("7"), "ref\t7\t0\t255\treference");
  EXPECT_EQ(s[2].listing("less"), "func\tless\tless|equal\t\tcomparison");
}

}  // namespace
}  // namespace cglab
