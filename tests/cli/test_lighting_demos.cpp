// The chapter 7 demos run as a user runs them (build/bin beside this test binary): values GL
// would reject are usage errors before they reach GL, a broken shader folder is a one-line
// runtime error, and the per-pixel shader on a fine mesh matches the reference in the demos' own
// --json metrics.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

// The demos are built into the same folder as unit_tests.
std::string bin_dir() {
  std::array<char, 4096> path{};
  const ssize_t n = readlink("/proc/self/exe", path.data(), path.size() - 1);
  const std::string exe(path.data(), n > 0 ? size_t(n) : 0);
  return exe.substr(0, exe.rfind('/'));
}

struct DemoRun {
  int exit_code = -1;
  std::string out;  // stdout, or stderr when asked for
};

// Runs `bin/<demo> <args>` through the shell; `env` prefixes the command ("NAME=value").
DemoRun run(const std::string& demo, const std::string& args, bool capture_stderr, const std::string& env = "") {
  const std::string exe = bin_dir() + "/" + demo;
  if (access(exe.c_str(), X_OK) != 0) {
    ADD_FAILURE() << exe << " is missing: build the demos first (make " << demo << ")";
    return {};
  }
  const std::string redirect = capture_stderr ? " 2>&1 >/dev/null" : " 2>/dev/null";
  FILE* pipe = popen((env + " '" + exe + "' " + args + redirect).c_str(), "r");
  DemoRun r;
  std::array<char, 4096> buffer{};
  for (size_t got; (got = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) r.out.append(buffer.data(), got);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

void expect_usage_error(const std::string& demo, const std::string& sets, const std::string& mentions) {
  const DemoRun r = run(demo, "--headless --size 32x32 " + sets, true);
  EXPECT_EQ(r.exit_code, 2) << demo << " " << sets << ": " << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << demo << " " << sets << ": " << r.out;
  EXPECT_NE(r.out.find(mentions), std::string::npos) << demo << " " << sets << ": " << r.out;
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
    EXPECT_EQ(run("light_sources", std::string("--headless --size 32x32 ") + sets, false).exit_code, 0) << sets;
  }
  EXPECT_EQ(run("attenuation", "--headless --size 32x32 --set light_z=-5.99 --set epsilon=0.01", false).exit_code, 0);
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
  std::string env() const { return "CGLAB_SHADER_DIR='" + dir_ + "'"; }
  std::string dir_;
};

TEST_F(BrokenShaderFolder, PerPixelDemoExitsOneWithTheInfoLogLine) {
  const DemoRun r = run("phong_components", "--headless --size 32x32 --set shading=per_pixel", true, env());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find(dir_ + "/phong.frag does not compile: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("undefined_colour"), std::string::npos) << r.out;  // Mesa's log names it
}

TEST_F(BrokenShaderFolder, FixedFunctionDemoDoesNotNeedTheShader) {
  EXPECT_EQ(run("phong_components", "--headless --size 32x32 --set shading=gouraud", false, env()).exit_code, 0);
}

TEST(LightingDemos, MissingShaderFolderIsARuntimeError) {
  const DemoRun r = run("phong_vs_blinn", "--headless --size 32x32", true, "CGLAB_SHADER_DIR=/no/such/folder");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("cannot read shader /no/such/folder/phong.vert"), std::string::npos) << r.out;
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
      {"materials", "--variant color_material --set shading=per_pixel"}};
  for (const auto& [demo, args] : runs) {
    const DemoRun r = run(demo, "--headless --size 256x256 --json --set slices=256 " + args, false);
    ASSERT_EQ(r.exit_code, 0) << demo << " " << args;
    const auto metrics = nlohmann::json::parse(r.out)["metrics"];
    EXPECT_GT(metrics["reference_pixels"].get<double>(), 1000) << demo << " " << args;
    EXPECT_LE(metrics["reference_max_error_lsb"].get<double>(), 2.5) << demo << " " << args;  // 2 LSB + rounding
  }
}

// Gouraud shading misses highlights between vertices: the error shrinks with tessellation.
TEST(LightingDemos, GouraudErrorShrinksWithTessellation) {
  double previous = 1e9;
  for (const char* slices : {"8", "32", "128"}) {
    const DemoRun r =
        run("specular_exponent", std::string("--headless --size 256x256 --json --set slices=") + slices, false);
    ASSERT_EQ(r.exit_code, 0);
    const double rms = nlohmann::json::parse(r.out)["metrics"]["reference_rms_error_lsb"].get<double>();
    EXPECT_LT(rms, previous) << slices;
    previous = rms;
  }
}

}  // namespace
