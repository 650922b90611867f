// The shared CLI, run as a user runs it: every bad input ends with exactly one line on stderr and
// exit code 2 (usage) or 1 (runtime), never a crash or a half-written file; the listings have the
// documented format. Every demo gets the generic cases; stencil_mask the parameter cases.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "core/image.h"
#include "process.h"

namespace cglab {
namespace {

std::string bin_dir = CGLAB_BIN_DIR;
std::string golden_dir = CGLAB_GOLDEN_DIR;
std::string scratch = CGLAB_SCRATCH_DIR;

std::vector<std::string> demo_names() {
  std::ifstream in(CGLAB_DEMO_LIST);
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) names.push_back(line);
  }
  return names;
}

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

ProcessResult run_demo(const std::string& demo, std::vector<std::string> args,
                       const std::vector<std::string>& env = {}) {
  args.insert(args.begin(), bin_dir + "/" + demo);
  return run_process(args, env);
}

void expect_one_line_failure(const ProcessResult& r, int code, const std::string& what) {
  EXPECT_EQ(r.exit_code, code) << what << "\nstderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": not one line on stderr: " << r.err;
  EXPECT_FALSE(r.err.empty()) << what;
}

class EveryDemo : public testing::TestWithParam<std::string> {};

TEST_P(EveryDemo, UsageErrorsAreOneLineAndExit2) {
  const std::string out = scratch + "/" + GetParam() + "-usage.png";
  std::remove(out.c_str());
  const std::vector<std::vector<std::string>> bad = {{"--size", "0x0"},
                                                     {"--size", "-5x5"},
                                                     {"--size", "100000x100000"},
                                                     {"--size", "9000x10"},
                                                     {"--size", "abc"},
                                                     {"--time", "nan"},
                                                     {"--time", "inf"},
                                                     {"--time", "-1"},
                                                     {"--frames", "-1"},
                                                     {"--variant", "no_such_variant"},
                                                     {"--set", "no_such_param=1"},
                                                     {"--set", "novalue"},
                                                     {"--backend", "vulkan"},
                                                     {"--headless", "--backend", "egl"},
                                                     {"--diff", out},
                                                     {"--no-such-flag"},
                                                     {"--out", "/no/such/folder/x.png"},
                                                     {"--out", scratch},
                                                     {"--out", "/dev/null"},
                                                     {"--out", ""},
                                                     {"--compare", ""},
                                                     {"--bench", "--json"},
                                                     {"--frames", "3"},
                                                     {"--list-params", "--variant", "no_such_variant"},
                                                     {"--list-variants", "--set", "no_such_param=1"}};
  for (auto args : bad) {
    std::string what;
    for (const auto& a : args) what += a + " ";
    if (args[0] != "--out") {
      args.push_back("--out");
      args.push_back(out);
    }
    args.push_back("--headless");
    if (std::find(args.begin(), args.end(), "--backend") != args.end()) args.pop_back();
    expect_one_line_failure(run_demo(GetParam(), args), 2, what);
    EXPECT_FALSE(exists(out)) << what << " wrote " << out;
  }
}

TEST_P(EveryDemo, ListingsHaveTheDocumentedFormat) {
  const ProcessResult variants = run_demo(GetParam(), {"--list-variants"});
  ASSERT_EQ(variants.exit_code, 0);
  EXPECT_FALSE(variants.out.empty());
  const ProcessResult params = run_demo(GetParam(), {"--list-params"});
  ASSERT_EQ(params.exit_code, 0);
  std::istringstream lines(params.out);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), 4) << line;
  }
  const ProcessResult help = run_demo(GetParam(), {"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Window controls"), std::string::npos);
}

TEST_P(EveryDemo, JsonDescribesTheRun) {
  const ProcessResult r = run_demo(GetParam(), {"--headless", "--size", "64x48", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"demo", "variant", "backend", "GL_RENDERER", "size", "render_ms", "metrics", "framebuffer"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["demo"], GetParam());
  EXPECT_EQ(j["size"], nlohmann::json::array({64, 48}));
}

TEST_P(EveryDemo, WindowWithoutDisplayIsARuntimeError) {
  const std::string out = scratch + "/" + GetParam() + "-window.png";
  const ProcessResult r =
      run_demo(GetParam(), {"--backend", "window", "--frames", "1", "--out", out}, {"-DISPLAY", "-WAYLAND_DISPLAY"});
  expect_one_line_failure(r, 1, "window without a display");
  EXPECT_FALSE(exists(out));
}

INSTANTIATE_TEST_SUITE_P(Cli, EveryDemo, testing::ValuesIn(demo_names()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(StencilMaskParams, OutOfRangeAndUnknownChoicesAreUsageErrors) {
  for (const char* set : {"ref=2", "mask=-1", "func=bogus", "sfail=GL_KEEP", "star_radius=nan", "star_radius=5",
                          "stencil_test=yes", "ref=0.5"}) {
    expect_one_line_failure(run_demo("stencil_mask", {"--headless", "--set", set}), 2, set);
  }
}

// Golden files that are missing, corrupt, truncated or of the wrong size.
TEST(StencilMaskCompare, BadGoldensAreRuntimeErrors) {
  const std::string good = golden_dir + "/stencil_mask/color_with_stencil.png";
  std::ifstream in(good, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string png = bytes.str();
  ASSERT_GT(png.size(), 100u);
  const std::string truncated = scratch + "/truncated.png", corrupt = scratch + "/corrupt.png",
                    small = scratch + "/small.png";
  std::ofstream(truncated, std::ios::binary) << png.substr(0, png.size() / 2);
  std::ofstream(corrupt, std::ios::binary) << "not a png at all, just text";
  Image tiny;
  tiny.width = tiny.height = 128;
  tiny.rgb.assign(128 * 128 * 3, 0);
  write_png_atomic(tiny, small);
  for (const std::string& golden : {scratch + "/missing.png", truncated, corrupt, small, scratch}) {
    const ProcessResult r = run_demo(
        "stencil_mask", {"--headless", "--size", "256x256", "--variant", "color_with_stencil", "--compare", golden});
    expect_one_line_failure(r, 1, golden);
  }
}

// --out replaces the file a link points to, keeping its permissions, and leaves the link.
TEST(StencilMaskOut, FollowsALinkAndKeepsPermissions) {
  const std::string target = scratch + "/link-target.png", link = scratch + "/link.png";
  std::remove(target.c_str());
  std::remove(link.c_str());
  std::ofstream(target) << "old";
  ASSERT_EQ(chmod(target.c_str(), 0600), 0);
  ASSERT_EQ(symlink(target.c_str(), link.c_str()), 0);
  const ProcessResult r = run_demo("stencil_mask", {"--headless", "--size", "32x32", "--out", link});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link itself was replaced";
  ASSERT_EQ(stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_GT(st.st_size, 8) << "the target was not rewritten";
}

TEST(StencilMaskCompare, MatchAndMismatch) {
  const std::string golden = golden_dir + "/stencil_mask/color_with_stencil.png";
  const std::string diff = scratch + "/mismatch-diff.png";
  std::remove(diff.c_str());
  const ProcessResult same = run_demo(
      "stencil_mask", {"--headless", "--size", "256x256", "--variant", "color_with_stencil", "--compare", golden});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  const ProcessResult other =
      run_demo("stencil_mask", {"--headless", "--size", "256x256", "--variant", "color_with_stencil", "--set",
                                "func=notequal", "--compare", golden, "--diff", diff});
  expect_one_line_failure(other, 1, "func=notequal against the equal golden");
  EXPECT_TRUE(exists(diff));
}

// A mistake inside the demo's own code is an internal error (exit 1), not the user's: a parameter
// draw() never declared, one read as the wrong kind, a preset naming a parameter that does not
// exist. The same unknown name given with --set stays a usage error (exit 2).
TEST(InternalErrors, TheDemosMistakesAreNotBlamedOnTheUser) {
  for (const std::string variant : {"reads_undeclared", "reads_wrong_kind", "broken_preset"}) {
    const ProcessResult r = run_demo("misreading_demo", {"--headless", "--size", "8x8", "--variant", variant});
    expect_one_line_failure(r, 1, variant);
    EXPECT_EQ(r.err.rfind("misreading_demo: internal error: ", 0), 0u) << r.err;
  }
  const ProcessResult undeclared =
      run_demo("misreading_demo", {"--headless", "--size", "8x8", "--variant", "reads_undeclared"});
  EXPECT_NE(undeclared.err.find("num(\"levle\")"), std::string::npos) << undeclared.err;
  const ProcessResult correct =
      run_demo("misreading_demo", {"--headless", "--size", "8x8", "--variant", "reads_correctly"});
  EXPECT_EQ(correct.exit_code, 0) << correct.err;
  const ProcessResult user = run_demo("misreading_demo", {"--headless", "--size", "8x8", "--set", "levle=1"});
  expect_one_line_failure(user, 2, "--set levle=1");
  EXPECT_NE(user.err.find("usage: unknown parameter 'levle'"), std::string::npos) << user.err;
}

}  // namespace
}  // namespace cglab
