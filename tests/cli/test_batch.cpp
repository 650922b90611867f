// --batch: many renders in one process. Each line gives the picture its own process gives, a
// context is reused while the framebuffer configuration stays (and only then), a failed render
// reports its error in its JSON line and the batch goes on, and a malformed batch is a usage error
// before anything is rendered or written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/image.h"
#include "process.h"

namespace cglab {
namespace {

const std::string bin_dir = CGLAB_BIN_DIR;
const std::string scratch = CGLAB_SCRATCH_DIR;

std::string write_batch(const std::string& name, const std::string& text) {
  const std::string path = scratch + "/" + name + ".batch";
  std::ofstream(path) << text;
  return path;
}

ProcessResult run(const std::string& demo, std::vector<std::string> args) {
  args.insert(args.begin(), bin_dir + "/" + demo);
  return run_process(args);
}

std::vector<nlohmann::json> json_lines(const std::string& out) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

size_t line_count(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

std::string png(const std::string& name) {
  const std::string path = scratch + "/batch-" + name + ".png";
  std::remove(path.c_str());
  return path;
}

TEST(Batch, EachLineGivesThePictureOfItsOwnProcess) {
  struct Case {
    std::vector<std::string> args;  // for a process of its own
    std::string line;               // the same render as a batch line, writing to %OUT%
  };
  const std::vector<Case> cases = {
      {{"--variant", "color_with_stencil"}, R"({"variant": "color_with_stencil", "out": "%OUT%"})"},
      {{"--variant", "stencil_buffer", "--set", "star_radius=0.8"},
       R"({"variant": "stencil_buffer", "set": {"star_radius": 0.8}, "out": "%OUT%"})"},
      {{"--variant", "color_without_stencil", "--size", "64x48"},
       R"({"variant": "color_without_stencil", "size": "64x48", "out": "%OUT%"})"},
      {{"--variant", "color_with_stencil", "--set", "func=notequal", "--time", "0.5"},
       R"({"variant": "color_with_stencil", "set": {"func": "notequal"}, "time": 0.5, "out": "%OUT%"})"}};
  std::string text;
  std::vector<std::string> batch_pngs;
  for (size_t i = 0; i < cases.size(); ++i) {
    batch_pngs.push_back(png("line" + std::to_string(i + 1)));
    std::string line = cases[i].line;
    line.replace(line.find("%OUT%"), 5, batch_pngs.back());
    text += line + "\n\n";  // blank lines are skipped
  }
  const ProcessResult r =
      run("stencil_mask", {"--headless", "--size", "96x96", "--batch", write_batch("pictures", text)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), cases.size()) << r.out;
  // Lines 1 and 2 share a context; line 3 has another size, line 4 the first size again.
  const std::vector<int> contexts = {1, 1, 2, 3};
  for (size_t i = 0; i < cases.size(); ++i) {
    const nlohmann::json& j = lines[i];
    EXPECT_EQ(j["line"], 2 * i + 1) << j;
    EXPECT_EQ(j["context"], contexts[i]) << j;
    for (const char* key : {"demo", "section", "variant", "backend", "GL_RENDERER", "GL_VERSION", "size", "framebuffer",
                            "params", "setup_ms", "render_ms", "metrics"}) {
      EXPECT_TRUE(j.contains(key)) << key << " in " << j;
    }
    EXPECT_FALSE(j.contains("error")) << j;
    std::vector<std::string> args = cases[i].args;
    const std::string alone = png("alone" + std::to_string(i + 1));
    for (const char* a : {"--headless", "--out", alone.c_str()}) args.push_back(a);
    if (std::find(args.begin(), args.end(), "--size") == args.end()) {
      args.push_back("--size");
      args.push_back("96x96");
    }
    const ProcessResult single = run("stencil_mask", args);
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const Image a = read_png(alone), b = read_png(batch_pngs[i]);
    EXPECT_EQ(b.width, a.width);
    EXPECT_EQ(b.height, a.height);
    EXPECT_TRUE(a.rgb == b.rgb) << "batch line " << 2 * i + 1 << " differs from its own process";
  }
  EXPECT_EQ(lines[1]["params"]["star_radius"], 0.8);
  EXPECT_EQ(lines[2]["size"], nlohmann::json::array({64, 48}));
}

TEST(Batch, FreshAsksForANewContext) {
  const ProcessResult r =
      run("stencil_mask", {"--headless", "--size", "16x16", "--batch",
                           write_batch("fresh", "{}\n{\"fresh\": false}\n{\"fresh\": true}\n{}\n")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0]["context"], 1);
  EXPECT_EQ(lines[1]["context"], 1);
  EXPECT_EQ(lines[2]["context"], 2);
  EXPECT_EQ(lines[3]["context"], 2);
}

TEST(Batch, AFailedRenderReportsItsErrorAndTheBatchGoesOn) {
  const std::string last = png("after-failures");
  const std::string text =
      "{\"variant\": \"reads_correctly\"}\n{\"variant\": \"reads_undeclared\"}\n"
      "{\"variant\": \"broken_preset\"}\n{\"variant\": \"reads_wrong_kind\"}\n"
      "{\"variant\": \"reads_correctly\", \"out\": \"" +
      last + "\"}\n";
  const ProcessResult r =
      run("misreading_demo", {"--headless", "--size", "8x8", "--batch", write_batch("failures", text)});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(line_count(r.err), 3u) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 5u) << r.out;
  for (int failed : {1, 2, 3}) {
    ASSERT_TRUE(lines[failed].contains("error")) << lines[failed];
    EXPECT_EQ(lines[failed]["error"].get<std::string>().rfind("internal error: ", 0), 0u) << lines[failed];
    EXPECT_EQ(lines[failed]["line"], failed + 1);
    EXPECT_EQ(lines[failed]["demo"], "misreading_demo");
  }
  EXPECT_EQ(lines[1]["variant"], "reads_undeclared");
  EXPECT_FALSE(lines[0].contains("error"));
  EXPECT_FALSE(lines[4].contains("error"));
  EXPECT_TRUE(exists(last));
  // A runtime failure of the render's own outputs, here a golden that is missing, the same way.
  const ProcessResult missing = run(
      "stencil_mask", {"--headless", "--size", "8x8", "--batch",
                       write_batch("missing-golden", "{\"compare\": \"" + scratch + "/no-such-golden.png\"}\n{}\n")});
  EXPECT_EQ(missing.exit_code, 1);
  const auto after = json_lines(missing.out);
  ASSERT_EQ(after.size(), 2u) << missing.out;
  EXPECT_TRUE(after[0].contains("error"));
  EXPECT_FALSE(after[1].contains("error"));
}

TEST(Batch, AComparisonThatFailsIsReportedInItsLine) {
  const std::string golden = std::string(CGLAB_GOLDEN_DIR) + "/stencil_mask/color_with_stencil.png";
  const std::string text = "{\"variant\": \"color_with_stencil\", \"compare\": \"" + golden +
                           "\"}\n{\"variant\": \"color_with_stencil\", \"set\": {\"func\": \"notequal\"}, "
                           "\"compare\": \"" +
                           golden + "\"}\n";
  const ProcessResult r =
      run("stencil_mask", {"--headless", "--size", "256x256", "--batch", write_batch("compare", text)});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["compare"]["passed"], true);
  EXPECT_EQ(lines[1]["compare"]["passed"], false);
}

TEST(Batch, MalformedBatchesAreUsageErrorsBeforeAnyRender) {
  const std::string out = png("never-written");
  const std::string good = "{\"out\": \"" + out + "\"}\n";
  const std::vector<std::string> bad_lines = {"not json",
                                              "[1, 2]",
                                              "\"a string\"",
                                              R"({"varaint": "color_with_stencil"})",
                                              R"({"variant": 3})",
                                              R"({"variant": "no_such_variant"})",
                                              R"({"set": ["star_radius=0.8"]})",
                                              R"({"set": {"star_radius": true}})",
                                              R"({"set": {"no_such_param": 1}})",
                                              R"({"set": {"star_radius": 5}})",
                                              R"({"set": {"star_radius": "nan"}})",
                                              R"({"time": -1})",
                                              R"({"time": "1"})",
                                              R"({"size": "0x0"})",
                                              R"({"size": "9000x10"})",
                                              R"({"out": "/no/such/folder/x.png"})",
                                              R"({"out": ""})",
                                              R"({"diff": "d.png"})",
                                              R"({"fresh": 1})"};
  for (const std::string& bad : bad_lines) {
    const ProcessResult r =
        run("stencil_mask", {"--headless", "--size", "16x16", "--batch", write_batch("malformed", good + bad + "\n")});
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1u) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("line 2"), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(r.out, "") << bad;
    EXPECT_FALSE(exists(out)) << bad;
    std::remove(out.c_str());
  }
  const std::string fifo = scratch + "/batch.fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& file : {write_batch("empty", ""), write_batch("blank", "\n  \n"), scratch + "/no-such.batch",
                                  scratch, fifo, std::string("/dev/zero")}) {
    const ProcessResult r = run("stencil_mask", {"--headless", "--batch", file});
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1u) << file << ": " << r.err;
  }
}

TEST(Batch, OptionsOfOneRenderDoNotMixWithABatch) {
  const std::string file = write_batch("options", "{}\n");
  const std::vector<std::vector<std::string>> bad = {{"--variant", "stencil_buffer"},
                                                     {"--set", "star_radius=0.8"},
                                                     {"--time", "1"},
                                                     {"--out", png("mixed")},
                                                     {"--compare", png("mixed")},
                                                     {"--json"},
                                                     {"--bench"},
                                                     {"--list-variants"}};
  for (auto args : bad) {
    const std::string what = args[0];
    for (const char* a : {"--headless", "--batch", file.c_str()}) args.push_back(a);
    const ProcessResult r = run("stencil_mask", args);
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
    EXPECT_EQ(line_count(r.err), 1u) << what << ": " << r.err;
  }
  const ProcessResult window = run("stencil_mask", {"--backend", "window", "--batch", file});
  EXPECT_EQ(window.exit_code, 2) << window.err;
  EXPECT_NE(window.err.find("--frames"), std::string::npos) << window.err;
  const ProcessResult empty = run("stencil_mask", {"--headless", "--batch", ""});
  EXPECT_EQ(empty.exit_code, 2) << empty.err;
}

}  // namespace
}  // namespace cglab
