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

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Every example of --help runs as printed (the window's left out): the golden it names is in
// golden/, what it writes goes to the scratch folder.
TEST_P(EveryDemo, HelpExamplesRun) {
  const ProcessResult help = run_demo(GetParam(), {"--help"});
  ASSERT_EQ(help.exit_code, 0);
  ASSERT_NE(help.out.find("\nExamples:\n"), std::string::npos) << help.out;
  int ran = 0;
  for (const std::string& line : lines_of(help.out)) {
    std::vector<std::string> words = split_words(line);
    if (line.rfind("  " + GetParam() + " ", 0) != 0 || words.size() < 2) continue;
    const bool headless = std::find(words.begin(), words.end(), "--headless") != words.end();
    if (!headless && words[1].rfind("--list", 0) != 0 &&
        std::find(words.begin(), words.end(), "--list-params") == words.end())
      continue;
    words.erase(words.begin());
    for (size_t i = 0; i + 1 < words.size(); ++i) {
      if (words[i] == "--out") words[i + 1] = scratch + "/example-" + words[i + 1];
      if (words[i] == "--compare") words[i + 1] = golden_dir + words[i + 1].substr(std::string("golden").size());
    }
    const ProcessResult r = run_demo(GetParam(), words);
    EXPECT_EQ(r.exit_code, 0) << line << "\n" << r.err;
    EXPECT_FALSE(r.out.empty() && line.find("--out") == std::string::npos) << line;
    ++ran;
  }
  EXPECT_GE(ran, 4) << help.out;
}

// --list-variants --long: each name, a tab, what the variant shows (the text --json gives).
// --list-params --variant V: the values V renders with, as --json reports them, numbers as JSON
// numbers; every metric of every variant is a JSON number (never null, never a string).
TEST_P(EveryDemo, ListingsAndJsonShowTheVariantsValues) {
  const ProcessResult names = run_demo(GetParam(), {"--list-variants"});
  const ProcessResult described = run_demo(GetParam(), {"--list-variants", "--long"});
  ASSERT_EQ(described.exit_code, 0) << described.err;
  const std::vector<std::string> variants = lines_of(names.out);
  const std::vector<std::string> rows = lines_of(described.out);
  ASSERT_EQ(rows.size(), variants.size());
  std::string batch_text;
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), '\t'), 1) << rows[i];
    EXPECT_EQ(rows[i].substr(0, rows[i].find('\t')), variants[i]);
    batch_text += nlohmann::json({{"variant", variants[i]}}).dump() + "\n";
  }
  const std::string batch = scratch + "/" + GetParam() + "-every-variant.batch";
  std::ofstream(batch) << batch_text;
  const ProcessResult rendered = run_demo(GetParam(), {"--headless", "--size", "256x256", "--batch", batch});
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  const std::vector<std::string> json_lines = lines_of(rendered.out);
  ASSERT_EQ(json_lines.size(), variants.size());
  for (size_t i = 0; i < variants.size(); ++i) {
    const auto j = nlohmann::json::parse(json_lines[i]);
    const std::string where = GetParam() + "/" + variants[i];
    std::string meaning = j["variant_meaning"];
    std::replace(meaning.begin(), meaning.end(), '\n', ' ');
    EXPECT_EQ(rows[i].substr(rows[i].find('\t') + 1), meaning) << where;
    for (const auto& [name, value] : j["metrics"].items()) {
      EXPECT_TRUE(value.is_number()) << where << " metric " << name << " is " << value.dump();
    }
    const ProcessResult params = run_demo(GetParam(), {"--list-params", "--variant", variants[i]});
    ASSERT_EQ(params.exit_code, 0) << params.err;
    for (const std::string& line : lines_of(params.out)) {
      const std::string name = line.substr(0, line.find('\t'));
      const std::string rest = line.substr(name.size() + 1);
      const std::string value = rest.substr(0, rest.find('\t'));
      const std::string third = rest.substr(value.size() + 1, rest.find('\t', value.size() + 1) - value.size() - 1);
      const bool choice = third.find_first_not_of("0123456789.-+e") != std::string::npos;
      ASSERT_TRUE(j["params"].contains(name)) << where << " " << name;
      if (choice) {
        EXPECT_EQ(j["params"][name], value) << where << " " << name;
      } else {
        EXPECT_TRUE(j["params"][name].is_number()) << where << " " << name << " is " << j["params"][name].dump();
        EXPECT_EQ(j["params"][name].get<double>(), std::stod(value)) << where << " " << name;
      }
    }
  }
}

TEST_P(EveryDemo, VersionNamesTheProjectVersion) {
  const ProcessResult r = run_demo(GetParam(), {"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind(GetParam() + " (cglab) " CGLAB_VERSION, 0), 0u) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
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

namespace cglab {
namespace {

// A close miss of an option, a variant, a parameter or a choice names the nearest one.
TEST(Typos, SuggestTheNearestName) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--varaint", "stencil_buffer"}, "unknown option '--varaint' (did you mean '--variant'?)"},
      {{"--sise=64x64"}, "unknown option '--sise' (did you mean '--size'?)"},
      {{"--variant", "stencil_bufer"}, "unknown variant 'stencil_bufer' (did you mean 'stencil_buffer'?)"},
      {{"--set", "star_radus=0.5"}, "unknown parameter 'star_radus' (did you mean 'star_radius'?)"},
      {{"--set", "func=notequl"}, "(did you mean 'notequal'?)"}};
  for (auto [args, message] : cases) {
    args.push_back("--headless");
    const ProcessResult r = run_demo("stencil_mask", args);
    expect_one_line_failure(r, 2, args[0]);
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  const ProcessResult far = run_demo("stencil_mask", {"--headless", "--variant", "qqqqq"});
  expect_one_line_failure(far, 2, "no near name");
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

// Text the user typed, echoed in a message, keeps the message on one line (control characters
// escaped); on the command line and in a batch line.
TEST(Messages, EchoedControlCharactersStayOnOneLine) {
  const std::string batch = scratch + "/control-characters.batch";
  std::ofstream(batch) << R"({"variant": "bad\nname"})"
                       << "\n";
  const std::string key_batch = scratch + "/control-key.batch";
  std::ofstream(key_batch) << R"({"vari\nant": "x"})"
                           << "\n";
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{"--variant", "bad\nname"},
                                                                                    {"--variant", "bad\r\x1b[2Kname"},
                                                                                    {"--set", "star\nradius=1"},
                                                                                    {"--set", "star_radius=1\n2"},
                                                                                    {"--set", "func=a\nb"},
                                                                                    {"--set", "no\nequals"},
                                                                                    {"--size", "64\nx64"},
                                                                                    {"--out", "/no/such\nfolder/x.png"},
                                                                                    {"--bad\noption"},
                                                                                    {"stray\nargument"},
                                                                                    {"--batch", batch},
                                                                                    {"--batch", key_batch}}) {
    std::vector<std::string> with = args;
    with.push_back("--headless");
    const ProcessResult r = run_demo("stencil_mask", with);
    expect_one_line_failure(r, 2, args[0] + " " + (args.size() > 1 ? args[1] : ""));
    EXPECT_NE(r.err.find("\\"), std::string::npos) << "the control character is not shown escaped: " << r.err;
  }
}

TEST(Messages, AnEmptyVariantNameIsRefused) {
  expect_one_line_failure(run_demo("stencil_mask", {"--headless", "--variant", ""}), 2, "--variant ''");
  expect_one_line_failure(run_demo("stencil_mask", {"--list-params", "--variant", ""}), 2,
                          "--list-params --variant ''");
  const std::string batch = scratch + "/empty-variant.batch";
  std::ofstream(batch) << R"({"variant": ""})"
                       << "\n";
  expect_one_line_failure(run_demo("stencil_mask", {"--headless", "--batch", batch}), 2, "batch variant ''");
}

// --set keeps a value exactly: far 1e-4 beyond near is far > near, and a separation with ten
// digits renders with all ten (--json reports the number the demo drew with).
TEST(Messages, SetValuesAreKeptExactly) {
  const ProcessResult close = run_demo(
      "depth_buffer", {"--headless", "--size", "32x32", "--set", "near=100", "--set", "far=100.0001", "--json"});
  ASSERT_EQ(close.exit_code, 0) << close.err;
  EXPECT_EQ(nlohmann::json::parse(close.out)["params"]["far"].get<double>(), 100.0001);
  const ProcessResult ten =
      run_demo("zfighting", {"--headless", "--size", "32x32", "--set", "separation=0.1234567891", "--json"});
  ASSERT_EQ(ten.exit_code, 0) << ten.err;
  EXPECT_EQ(nlohmann::json::parse(ten.out)["params"]["separation"].get<double>(), 0.1234567891);
  const ProcessResult listed = run_demo("zfighting", {"--list-params", "--set", "separation=0.1234567891"});
  EXPECT_NE(listed.out.find("separation\t0.1234567891\t"), std::string::npos) << listed.out;
}

// A golden of another size than the frame says which --size (or batch "size") renders it.
TEST(Messages, CompareAtAnotherSizeNamesTheGoldensSize) {
  const std::string golden = golden_dir + "/stencil_mask/color_with_stencil.png";
  const ProcessResult r = run_demo(
      "stencil_mask", {"--headless", "--size", "128x128", "--variant", "color_with_stencil", "--compare", golden});
  expect_one_line_failure(r, 1, "a 256x256 golden at 128x128");
  EXPECT_NE(r.err.find("render it with --size 256x256"), std::string::npos) << r.err;
  const std::string batch = scratch + "/compare-size.batch";
  std::ofstream(batch)
      << nlohmann::json({{"variant", "color_with_stencil"}, {"size", "64x64"}, {"compare", golden}}).dump() << "\n";
  const ProcessResult b = run_demo("stencil_mask", {"--headless", "--batch", batch});
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_NE(b.err.find("render it with \"size\": \"256x256\""), std::string::npos) << b.err;
}

}  // namespace
}  // namespace cglab
