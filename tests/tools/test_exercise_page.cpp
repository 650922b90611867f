// The exercise page's template expansion (tools/exercise_page.h) with made-up demos: numbers come
// from the render's metrics and parameters, topic sections are taken over where they exist, and a
// bad placeholder names its line.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "exercise_page.h"

namespace cglab::suite {
namespace {

ExerciseSources made_up(std::optional<std::string> topic_page = std::nullopt) {
  ExerciseSources s;
  s.demos = [] { return std::vector<std::string>{"alpha", "beta"}; };
  s.read_doc = [topic_page](const std::string& file) {
    return file == "topic.md" ? topic_page : std::optional<std::string>{};
  };
  s.render = [](const std::string& demo, const std::string& variant) {
    if (demo != "alpha" && demo != "beta") throw RuntimeError("no demo " + demo);
    if (!variant.empty() && variant != "one") throw RuntimeError("no variant " + variant);
    return nlohmann::json{{"section", demo == "alpha" ? "6.4 Accumulation" : "7.1 Farbe"},
                          {"summary", demo + " summary"},
                          {"variant_meaning", "the | first"},
                          {"params", {{"near", "0.05"}}},
                          {"metrics", {{"ratio", 3.8993}, {"zero", -0.0001}}}};
  };
  return s;
}

TEST(ExercisePage, MetricsAndParametersAreFormattedFromTheRender) {
  EXPECT_EQ(expand_exercise_page("factor {{metric alpha/one ratio 2}} at near {{param alpha/one near}}", made_up()),
            "factor 3.90 at near 0.05\n");
  EXPECT_EQ(expand_exercise_page("{{metric alpha/one zero 2}}", made_up()), "0.00\n");  // never "-0.00"
}

TEST(ExercisePage, PicturesAreGoldensWithTheVariantText) {
  EXPECT_EQ(expand_exercise_page("{{pictures alpha/one beta/one}}", made_up()),
            "| ![alpha/one](../golden/alpha/one.png) | ![beta/one](../golden/beta/one.png) |\n|---|---|\n"
            "| `alpha/one`: the \\| first | `beta/one`: the \\| first |\n");
  EXPECT_EQ(expand_exercise_page("{{live beta/one}}", made_up()), "`build/bin/beta --variant one`\n");
}

TEST(ExercisePage, DemosOfASectionComeFromTheirInfo) {
  EXPECT_EQ(expand_exercise_page("{{demos 7.1}}", made_up()), "- `beta` (lecture 7.1 Farbe): beta summary\n");
  EXPECT_EQ(expand_exercise_page("{{demos 6.3}}", made_up()), "*No built demo has lecture section 6.3 yet.*\n");
}

TEST(ExercisePage, ATopicSectionReplacesTheFallback) {
  const std::string text =
      "{{topic topic.md Exercise: Q?}}\nnote\n{{otherwise}}\nown {{metric alpha/one ratio 1}}\n{{end}}\nafter";
  EXPECT_EQ(expand_exercise_page(text, made_up("# T\n\n## Exercise: Q?\n\nTheirs.\n\n## Next\nnot this\n")),
            "*From [topic.md](topic.md#exercise-q), written with its demo:*\n\nTheirs.\nafter\n");
  EXPECT_EQ(expand_exercise_page(text, made_up("# T\n")),
            "*The topic page docs/topic.md has no section \"Exercise: Q?\" yet; the answer here is this page's "
            "own.*\n\nown 3.9\nafter\n");
  EXPECT_NE(expand_exercise_page(text, made_up()).find("does not exist yet"), std::string::npos);
}

TEST(ExercisePage, MarkdownSectionIgnoresHeadingsInCodeBlocks) {
  EXPECT_EQ(markdown_section("## A\n\nx\n```\n## B\n```\ny\n\n## C\n", "A"), "x\n```\n## B\n```\ny");
  EXPECT_EQ(markdown_section("## A\n", "B"), std::nullopt);
}

TEST(ExercisePage, BadPlaceholdersNameTheirLine) {
  const auto error_of = [](const std::string& text) {
    try {
      expand_exercise_page(text, made_up());
    } catch (const RuntimeError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("x\n{{metric alpha/one missing 2}}").find("line 2: alpha/one has no metric missing"),
            std::string::npos);
  EXPECT_NE(error_of("{{metric gamma/one ratio 2}}").find("no demo gamma"), std::string::npos);
  EXPECT_NE(error_of("{{live alpha/two}}").find("no variant two"), std::string::npos);
  EXPECT_NE(error_of("{{colour alpha/one}}").find("unknown placeholder"), std::string::npos);
  EXPECT_NE(error_of("{{ metric}}").find("no placeholder"), std::string::npos);
  EXPECT_NE(error_of("{{topic topic.md Q}}\n{{end}}").find("needs {{otherwise}}"), std::string::npos);
}

}  // namespace
}  // namespace cglab::suite
