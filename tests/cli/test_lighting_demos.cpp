// The chapter 7 demos run as a user runs them (build/bin, through the process runner): values GL
// would reject are usage errors before they reach GL, a broken shader folder is a one-line
// runtime error, and the per-pixel shader on a fine mesh matches the reference in the demos' own
// --json metrics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "process.h"

namespace {

using cglab::ProcessResult;

// Runs `bin/<demo> <args>` (the arguments split at spaces) with `env` ("NAME=value") added.
ProcessResult run(const std::string& demo, const std::string& args, const std::vector<std::string>& env = {}) {
  std::vector<std::string> argv = {std::string(CGLAB_BIN_DIR) + "/" + demo};
  std::istringstream words(args);
  for (std::string word; words >> word;) argv.push_back(word);
  return cglab::run_process(argv, env);
}

void expect_usage_error(const std::string& demo, const std::string& sets, const std::string& mentions) {
  const ProcessResult r = run(demo, "--headless --size 32x32 " + sets);
  EXPECT_EQ(r.exit_code, 2) << demo << " " << sets << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << demo << " " << sets << ": " << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << demo << " " << sets << ": " << r.err;
}

TEST(LightingDemos, ValuesGLWouldRejectAreUsageErrors) {
  expect_usage_error("phong_components", "--set shininess=200", "shininess");
  expect_usage_error("phong_components", "--set shininess=-1", "shininess");
  expect_usage_error("phong_components", "--set kd_r=nan", "kd_r");
  expect_usage_error("light_sources", "--set spot_cutoff=100", "spot_cutoff must be 0..90 degrees or exactly 180");
  expect_usage_error("light_sources", "--set spot_cutoff=-5", "spot_cutoff");
  expect_usage_error("light_sources", "--set spot_exponent=-2", "spot_exponent");
  expect_usage_error("light_sources", "--set spot_exponent=129", "spot_exponent");
  expect_usage_error("light_sources", "--set type=directional --set light_x=0 --set light_y=0 --set light_z=0",
                     "needs a direction");
  expect_usage_error("phong_vs_blinn", "--set shininess=64 --set blinn_factor=4", "<= 128");
  expect_usage_error("attenuation", "--set attenuation=gl --set kc=0 --set kl=0 --set kq=0", "divides by 0");
  expect_usage_error("attenuation", "--set epsilon=0", "epsilon");
  expect_usage_error("specular_exponent", "--set reflection=phong --set shading=gouraud", "needs shading=per_pixel");
  expect_usage_error("materials", "--set slices=3", "slices");
}

TEST(LightingDemos, EdgeValuesGLAcceptsRender) {
  for (const char* sets :
       {"--set spot_cutoff=0", "--set spot_cutoff=90", "--set spot_cutoff=180", "--set spot_exponent=0",
        "--set spot_exponent=128 --set shininess=0", "--set shininess=128 --set shading=gouraud"}) {
    const ProcessResult r = run("light_sources", std::string("--headless --size 32x32 ") + sets);
    EXPECT_EQ(r.exit_code, 0) << sets << ": " << r.err;
  }
  const ProcessResult r = run("attenuation", "--headless --size 32x32 --set light_z=-5.99 --set epsilon=0.01");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// A shader folder whose phong.frag does not compile.
class BrokenShaderFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/cglab-broken-demo-shaders-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    std::ifstream vertex(std::string(CGLAB_SOURCE_DIR) + "/shaders/phong.vert");
    std::ofstream(dir_ + "/phong.vert") << vertex.rdbuf();
    std::ofstream(dir_ + "/phong.frag") << "#version 120\nvoid main() { gl_FragColor = undefined_colour; }\n";
  }
  void TearDown() override {
    std::remove((dir_ + "/phong.vert").c_str());
    std::remove((dir_ + "/phong.frag").c_str());
    rmdir(dir_.c_str());
  }
  std::vector<std::string> env() const { return {"CGLAB_SHADER_DIR=" + dir_}; }
  std::string dir_;
};

TEST_F(BrokenShaderFolder, PerPixelDemoExitsOneWithTheInfoLogLine) {
  const ProcessResult r = run("phong_components", "--headless --size 32x32 --set shading=per_pixel", env());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(dir_ + "/phong.frag does not compile: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("undefined_colour"), std::string::npos) << r.err;  // Mesa's log names it
}

TEST_F(BrokenShaderFolder, FixedFunctionDemoDoesNotNeedTheShader) {
  const ProcessResult r = run("phong_components", "--headless --size 32x32 --set shading=gouraud", env());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(LightingDemos, MissingShaderFolderIsARuntimeError) {
  const ProcessResult r = run("phong_vs_blinn", "--headless --size 32x32", {"CGLAB_SHADER_DIR=/no/such/folder"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot read /no/such/folder/phong.vert: No such file or directory"), std::string::npos)
      << r.err;
}

// The demos' spheres, drawn per pixel on a fine mesh, against the reference at every pixel of
// their inner 90% (away from the silhouette and the steps at terminators and cone edges).
TEST(LightingDemos, PerPixelSpheresMatchTheReferenceWithin2LSB) {
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"phong_components", "--variant components --set shading=per_pixel"},
      {"phong_components", "--variant phong_term"},
      {"phong_components", "--variant several_lights --set shading=per_pixel"},
      {"specular_exponent", "--variant phong_term"},
      {"specular_exponent", "--variant per_pixel"},
      {"phong_vs_blinn", "--variant oblique_light"},
      {"attenuation", "--variant lecture --set shading=per_pixel"},
      {"light_sources", "--variant spot_focused"},
      {"light_sources", "--variant headlight"},
      {"materials", "--variant color_material --set shading=per_pixel"},
      {"materials", "--variant two_side --set shading=per_pixel"},
      {"materials", "--variant one_side --set shading=per_pixel"}};
  for (const auto& [demo, args] : runs) {
    const ProcessResult r = run(demo, "--headless --size 256x256 --json --set slices=256 " + args);
    ASSERT_EQ(r.exit_code, 0) << demo << " " << args << ": " << r.err;
    const auto metrics = nlohmann::json::parse(r.out)["metrics"];
    EXPECT_GT(metrics["reference_pixels"].get<double>(), 1000) << demo << " " << args;
    // Whole LSB against the reference rounded to 8 bits (probe.h).
    EXPECT_LE(metrics["reference_max_error_lsb"].get<double>(), 2) << demo << " " << args;
  }
}

// Gouraud shading misses highlights between vertices: the error shrinks with tessellation.
TEST(LightingDemos, GouraudErrorShrinksWithTessellation) {
  double previous = 1e9;
  for (const char* slices : {"8", "32", "128"}) {
    const ProcessResult r =
        run("specular_exponent", std::string("--headless --size 256x256 --json --set slices=") + slices);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const double rms = nlohmann::json::parse(r.out)["metrics"]["reference_rms_error_lsb"].get<double>();
    EXPECT_LT(rms, previous) << slices;
    previous = rms;
  }
}

}  // namespace
