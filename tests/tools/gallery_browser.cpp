// The gallery in a real headless browser (Debian's chromium): a gallery of two demos, one golden
// swapped for another variant's so that one row must fail, is rendered, moved to another folder
// (it must be self-contained), and loaded. The page's own script counts, after loading, the images
// that did not load and the rows that passed and failed; the test compares them with report.json
// and the summary line, and shows that a missing picture is caught.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "process.h"

namespace fs = std::filesystem;

namespace {

const fs::path kScratch = fs::path(CGLAB_SCRATCH_DIR) / "gallery_browser";
const std::vector<std::string> kDemos = {"stencil_mask", "hidden_line"};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Loaded {
  int images = -1, broken = -1, rows_passed = -1, rows_failed = -1;
  std::string dom;
};

// The page as chromium has it after its load event (the body's data-* attributes set by the page).
Loaded load(const fs::path& page) {
  const fs::path profile = kScratch / "profile";
  fs::remove_all(profile);
  const cglab::ProcessResult r =
      cglab::run_process({CGLAB_CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                          "--no-first-run", "--disable-background-networking", "--disable-component-update",
                          "--disable-sync", "--user-data-dir=" + profile.string(), "--virtual-time-budget=10000",
                          "--dump-dom", "file://" + fs::absolute(page).string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Loaded l;
  l.dom = r.out;
  std::smatch m;
  const auto attribute = [&](const std::string& name) {
    return std::regex_search(r.out, m, std::regex(name + "=\"([0-9]+)\"")) ? std::stoi(m[1]) : -1;
  };
  EXPECT_TRUE(std::regex_search(r.out, m, std::regex("data-loaded=\"yes\""))) << "the page's load event never ran";
  l.images = attribute("data-images");
  l.broken = attribute("data-broken-images");
  l.rows_passed = attribute("data-rows-passed");
  l.rows_failed = attribute("data-rows-failed");
  return l;
}

class GalleryInBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(kScratch);
    // Goldens of the two demos, hidden_line/naive replaced by hidden_line/stencil: that row fails.
    const fs::path golden = kScratch / "golden";
    fs::create_directories(golden);
    for (const auto& demo : kDemos)
      fs::copy(fs::path(CGLAB_GOLDEN_DIR) / demo, golden / demo, fs::copy_options::recursive);
    fs::copy_file(fs::path(CGLAB_GOLDEN_DIR) / "tolerances.json", golden / "tolerances.json");
    fs::copy_file(golden / "hidden_line/stencil.png", golden / "hidden_line/naive.png",
                  fs::copy_options::overwrite_existing);
    const cglab::ProcessResult r =
        cglab::run_process({CGLAB_SUITE, "--bin", CGLAB_BIN_DIR, "--demos", CGLAB_DEMO_LIST, "--golden",
                            golden.string(), "--out", (kScratch / "rendered").string(), "gallery", "--backends",
                            "osmesa,egl", "--only", "stencil_mask,hidden_line", "--exercises", CGLAB_EXERCISE_PAGE});
    progress_ = r.out;
    exit_code_ = r.exit_code;
    // Moved away from the goldens and the build: what it shows must be inside it.
    fs::rename(kScratch / "rendered", kScratch / "moved");
    fs::remove_all(golden);
    report_ = nlohmann::json::parse(read_text(kScratch / "moved/report.json"));
  }

  static inline std::string progress_;
  static inline int exit_code_ = -1;
  static inline nlohmann::json report_;
};

TEST_F(GalleryInBrowser, TheSwappedGoldenFailsAndTheSuiteSaysSo) {
  EXPECT_EQ(exit_code_, 1);
  EXPECT_NE(progress_.find("FAILED hidden_line/naive on osmesa: DIFFERS"), std::string::npos) << progress_;
  EXPECT_NE(progress_.find("gallery: 6 passed, 1 failed"), std::string::npos) << progress_;
  EXPECT_EQ(report_["counts"]["failed"], 1);
  EXPECT_NE(progress_.find("] hidden_line/naive"), std::string::npos) << progress_;
  const int total = report_["counts"]["renders"];
  EXPECT_NE(progress_.find("[" + std::to_string(total) + "/" + std::to_string(total) + "]"), std::string::npos);
}

TEST_F(GalleryInBrowser, PageLoadsWithEveryImageAndTheCountsOfReportJson) {
  const Loaded page = load(kScratch / "moved/index.html");
  EXPECT_GT(page.images, 0);
  EXPECT_EQ(page.broken, 0);
  EXPECT_EQ(page.rows_passed, report_["counts"]["passed"].get<int>());
  EXPECT_EQ(page.rows_failed, report_["counts"]["failed"].get<int>());
  EXPECT_EQ(page.rows_passed + page.rows_failed, int(report_["rows"].size()));
  const std::string summary = "<span class=\"passed\">" + report_["counts"]["passed"].dump() +
                              " passed</span>, <span class=\"failed\">" + report_["counts"]["failed"].dump() +
                              " failed</span>";
  EXPECT_NE(page.dom.find(summary), std::string::npos) << "summary line";
  // Failures first: the failing row comes before every passing one.
  EXPECT_LT(page.dom.find("class=\"bad\""), page.dom.find("class=\"ok\""));
}

TEST_F(GalleryInBrowser, ReportPathsAreRelativeAndExist) {
  for (const auto& row : report_["rows"]) {
    ASSERT_TRUE(row.contains("golden"));
    EXPECT_TRUE(fs::is_regular_file(kScratch / "moved" / row["golden"].get<std::string>())) << row["golden"];
    EXPECT_TRUE(row.contains("tolerance") && row["tolerance"].contains("reason"));
    for (const auto& [backend, render] : row["renders"].items()) {
      EXPECT_TRUE(fs::is_regular_file(kScratch / "moved" / render["image"].get<std::string>())) << render["image"];
      EXPECT_TRUE(fs::is_regular_file(kScratch / "moved" / render["diff"].get<std::string>())) << render["diff"];
    }
  }
  for (const auto& backend : {"osmesa", "egl"}) EXPECT_TRUE(report_["GL_RENDERER"].contains(backend));
}

TEST_F(GalleryInBrowser, ExercisePageLoadsWithEveryPicture) {
  const Loaded page = load(kScratch / "moved/exercises.html");
  EXPECT_GT(page.images, 10);
  EXPECT_EQ(page.broken, 0);
}

TEST_F(GalleryInBrowser, AMissingPictureIsCaught) {
  fs::copy(kScratch / "moved", kScratch / "broken", fs::copy_options::recursive);
  fs::remove(kScratch / "broken/golden/stencil_mask/stencil_buffer.png");
  const Loaded page = load(kScratch / "broken/index.html");
  EXPECT_GE(page.broken, 1);
}

}  // namespace
