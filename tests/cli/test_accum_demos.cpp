// The accumulation demos run as a user runs them (build/bin, through the process runner): accum=native
// where the context has no accumulation buffer (EGL) is a one-line runtime error, pass counts without
// jitter offsets and unknown paths are one-line usage errors, and a scene that needs one image renders
// one without asking for an accumulation buffer (--json: passes_rendered, framebuffer.accum_bits).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "process.h"

namespace {

using cglab::ProcessResult;

// Runs `bin/<demo> <args>` (the arguments split at spaces).
ProcessResult run(const std::string& demo, const std::string& args) {
  std::vector<std::string> argv = {std::string(CGLAB_BIN_DIR) + "/" + demo};
  std::istringstream words(args);
  for (std::string word; words >> word;) argv.push_back(word);
  return cglab::run_process(argv, {});
}

void expect_error(int code, const std::string& demo, const std::string& args, const std::string& mentions) {
  const ProcessResult r = run(demo, args);
  EXPECT_EQ(r.exit_code, code) << demo << " " << args << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << demo << " " << args << ": " << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << demo << " " << args << ": " << r.err;
}

// A variant of each demo that accumulates.
const std::vector<std::pair<std::string, std::string>> kAccumulating = {
    {"accum_ops", "accum"},
    {"accum_aa", "anti_aliasing_mittels_accumulation_buffer"},
    {"depth_of_field", "focus_middle"},
    {"motion_blur", "bewegungsunschaerfe"},
    {"soft_shadows", "weicher_schatten"}};

TEST(AccumDemos, NativeWithoutAnAccumulationBufferIsARuntimeError) {
  for (const auto& [demo, variant] : kAccumulating) {
    expect_error(1, demo, "--backend egl --size 32x32 --variant " + variant + " --set accum=native", "accum");
    const ProcessResult emulated =
        run(demo, "--backend egl --size 32x32 --variant " + variant + " --set accum=auto --json");
    ASSERT_EQ(emulated.exit_code, 0) << demo << ": " << emulated.err;
    EXPECT_EQ(nlohmann::json::parse(emulated.out)["metrics"]["accum_native"], 0.0) << demo << ": auto emulates";
  }
}

TEST(AccumDemos, BadPassCountsAndPathsAreUsageErrors) {
  for (const char* demo : {"accum_aa", "depth_of_field", "soft_shadows"}) {
    expect_error(2, demo, "--headless --size 32x32 --set passes=5", "jitter offsets");
    expect_error(2, demo, "--headless --size 32x32 --set passes=1025", "passes");
  }
  for (const auto& [demo, variant] : kAccumulating) {
    expect_error(2, demo, "--headless --size 32x32 --set accum=sometimes", "accum");
  }
  expect_error(2, "motion_blur", "--headless --size 32x32 --set shutter=nan", "shutter");
  expect_error(2, "motion_blur", "--headless --size 32x32 --set speed=1000", "speed");
  expect_error(2, "depth_of_field", "--headless --size 32x32 --set aperture=-0.1", "aperture");
}

TEST(AccumDemos, AStaticSceneRendersOneImageWithoutAnAccumulationBuffer) {
  for (const auto& [demo, sets] :
       std::vector<std::pair<std::string, std::string>>{{"depth_of_field", "--set aperture=0"},
                                                        {"motion_blur", "--set speed=0"},
                                                        {"motion_blur", "--set shutter=0"},
                                                        {"soft_shadows", "--set light_size=0"},
                                                        {"accum_aa", "--set passes=1"}}) {
    const ProcessResult r = run(demo, "--headless --size 32x32 --json " + sets);
    ASSERT_EQ(r.exit_code, 0) << demo << " " << sets << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["metrics"]["passes_rendered"], 1.0) << demo << " " << sets;
    EXPECT_EQ(j["framebuffer"]["accum_bits"], 0) << demo << " " << sets;
  }
  const ProcessResult moving = run("motion_blur", "--headless --size 32x32 --json --variant bewegungsunschaerfe");
  ASSERT_EQ(moving.exit_code, 0) << moving.err;
  EXPECT_EQ(nlohmann::json::parse(moving.out)["metrics"]["passes_rendered"], 16.0);
}

}  // namespace
