// The gallery's page and report (tools/gallery.h) from made-up renders: counts, failures first,
// lecture sections in order, paths relative to the folder, the exercise page as HTML.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gallery.h"

namespace cglab::suite {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

GalleryRow row(const std::string& demo, const std::string& section, const std::string& variant, bool passes) {
  GalleryRow r{demo,
               section,
               demo + " summary",
               variant,
               variant + " text",
               "golden/" + demo + "/" + variant + ".png",
               Tolerance{.threshold_lsb = 2, .max_failing_pixels = 10, .reason = "measured"},
               {}};
  for (const char* backend : {"osmesa", "egl"}) {
    GalleryRender render;
    render.png = std::string(backend) + "/" + demo + "/" + variant + ".png";
    render.diff = std::string(backend) + "/" + demo + "/" + variant + ".diff.png";
    render.compared = CompareResult{};
    render.compared->passed = passes || std::string(backend) == "osmesa";
    r.renders[backend] = render;
  }
  return r;
}

GalleryRun made_up() {
  GalleryRun run{"2026-12-15T09:00:00Z", "abc1234", 256, {"osmesa", "egl"}, {{"osmesa", "llvmpipe"}}, {}};
  run.rows = {row("shading", "7.4 Schattierung", "flat", true), row("zfighting", "6 Buffer-Konzepte", "plot", true),
              row("stencil_mask", "6.3 Stencil Buffer", "stencil_buffer", false)};
  return run;
}

TEST(Gallery, SectionNumbers) {
  EXPECT_EQ(section_number("6.3 Stencil Buffer: Hidden Line"), "6.3");
  EXPECT_EQ(section_number("6 Depth- bzw. Z-Buffer"), "6");
  EXPECT_EQ(section_number("Anhang"), "other");
}

TEST(Gallery, CountsRowsAndRenders) {
  const GalleryCounts c = count(made_up());
  EXPECT_EQ(c.variants, 3);
  EXPECT_EQ(c.passed, 2);
  EXPECT_EQ(c.failed, 1);
  EXPECT_EQ(c.renders, 6);
  EXPECT_EQ(c.renders_failed, 1);
}

TEST(Gallery, PageHasFailuresFirstThenSectionsInLectureOrder) {
  const fs::path out = fs::path(CGLAB_SCRATCH_DIR) / "gallery_unit";
  fs::remove_all(out);
  fs::create_directories(out);
  write_gallery(made_up(), out.string());
  const std::string html = read_text(out / "index.html");
  EXPECT_NE(html.find("<span class=passed>2 passed</span>, <span class=failed>1 failed</span>"), std::string::npos);
  const auto failures = html.find("<h2>Failures</h2>"), s6 = html.find("Lecture section 6<"),
             s63 = html.find("Lecture section 6.3<"), s74 = html.find("Lecture section 7.4<");
  ASSERT_NE(failures, std::string::npos);
  EXPECT_LT(failures, s6);
  EXPECT_LT(s6, s63);
  EXPECT_LT(s63, s74);
  EXPECT_LT(html.find("stencil_mask / stencil_buffer"), s6);  // the failing row, in the failures table only
  EXPECT_EQ(html.find("id=\"stencil_mask\""), std::string::npos);
  EXPECT_NE(html.find("class=golden src=\"golden/zfighting/plot.png\""), std::string::npos);  // hover swap

  const auto report = nlohmann::json::parse(read_text(out / "report.json"));
  EXPECT_EQ(report["counts"]["failed"], 1);
  EXPECT_EQ(report["commit"], "abc1234");
  EXPECT_EQ(report["rows"][2]["renders"]["egl"]["status"], "DIFFERS");
  EXPECT_EQ(report["rows"][0]["tolerance"]["reason"], "measured");
  EXPECT_EQ(report["rows"][0]["golden"], "golden/shading/flat.png");
}

TEST(Gallery, MarkdownBecomesHtmlWithTables) {
  const std::string html = markdown_to_html("# T\n\n| a | b |\n|---|---|\n| ![x](golden/x.png) | `c` |\n", "t");
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"golden/x.png\" alt=\"x\""), std::string::npos);
  EXPECT_NE(html.find("<code>c</code>"), std::string::npos);
}

}  // namespace
}  // namespace cglab::suite
