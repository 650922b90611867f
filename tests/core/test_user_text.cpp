// core/user_text.h: what messages do with what a user typed.
#include "core/user_text.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace cglab {
namespace {

TEST(UserText, ControlCharactersAreEscapedSoAMessageStaysOneLine) {
  EXPECT_EQ(escaped("plain Δ text"), "plain Δ text");
  EXPECT_EQ(escaped(std::string("a\nb\tc\rd\x1b[31m\x7f", 13)), "a\\nb\\tc\\rd\\x1b[31m\\x7f");
  EXPECT_EQ(escaped(std::string("nul\0end", 7)), "nul\\x00end");
  EXPECT_EQ(quoted_input("bad\nname"), "'bad\\nname'");
}

TEST(UserText, TyposSuggestTheNearestName) {
  const std::vector<std::string> options = {"--variant", "--version", "--size", "--set", "--list-variants"};
  EXPECT_EQ(nearest_name("--varaint", options), "--variant");  // two neighbours swapped
  EXPECT_EQ(nearest_name("--sise", options), "--size");
  EXPECT_EQ(nearest_name("--variants", options), "--variant");
  EXPECT_EQ(nearest_name("--backend", options), "");  // nothing close: no guess
  EXPECT_EQ(nearest_name("x", {"y", "z"}), "");       // one letter of one is no likely typo
  EXPECT_EQ(did_you_mean("star_radus", {"star_radius", "ref"}), " (did you mean 'star_radius'?)");
  EXPECT_EQ(did_you_mean("qqqq", {"star_radius", "ref"}), "");
}

TEST(UserText, NumbersAreWrittenExactly) {
  for (const double v : {0.1, 100.0001, 0.1234567891, 1e-46, 1e300, 1.0 / 3, 100.0, -0.5}) {
    const std::string text = shortest_number(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
  EXPECT_EQ(shortest_number(100), "100");
  EXPECT_EQ(shortest_number(0.1234567891), "0.1234567891");
}

}  // namespace
}  // namespace cglab
