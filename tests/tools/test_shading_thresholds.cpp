// tools/shading_thresholds.sh: the equal-quality table of docs/shading.md from a shading bench CSV,
// on a CSV whose crossings are known: per method two rows, 100 and 400 triangles.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "process.h"

namespace {

const std::string kScript = std::string(CGLAB_SOURCE_DIR) + "/tools/shading_thresholds.sh";

class ShadingThresholds : public ::testing::Test {
 protected:
  void SetUp() override {
    csv_ = std::filesystem::temp_directory_path() / ("shading_thresholds_" + std::to_string(getpid()) + ".csv");
    std::ofstream(csv_)
        << "backend,knob,value,ms_per_frame,rms_error_lsb,max_error_lsb,tessellation,triangles,rmse_lsb\n"
           "osmesa,flat,8,1,0,0,8,100,8\n"
           "osmesa,flat,16,4,0,0,16,400,2\n"
           "osmesa,gouraud,8,1,0,0,8,100,4\n"
           "osmesa,gouraud,16,2,0,0,16,400,1\n"
           "osmesa,phong,8,10,0,0,8,100,1\n"
           "osmesa,phong,16,40,0,0,16,400,0.25\n";
  }
  void TearDown() override { std::filesystem::remove(csv_); }

  cglab::ProcessResult run(std::vector<std::string> args) {
    args.insert(args.begin(), {"sh", kScript});
    return cglab::run_process(args);
  }

  std::filesystem::path csv_;
};

TEST_F(ShadingThresholds, InterpolatesBetweenTheRowsAroundTheThreshold) {
  const cglab::ProcessResult r = run({csv_.string(), "4", "0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // T = 4: flat halfway (in log rmse) from 8 to 2 LSB, so halfway in log triangles and log ms from
  // 100 to 400 and from 1 to 4 ms; Gouraud's first row meets it exactly. T = 0.5: only Phong gets
  // there, halfway from 1 to 0.25 LSB.
  EXPECT_NE(r.out.find("| 4 LSB | osmesa | 200 / 2.0 | 100 / 1.0 | 100 / 10.0 | 2 | 1 | 2 | 0.2 |\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| 0.5 LSB | osmesa | - | - | 200 / 20.0 | - | - | - | - |\n"), std::string::npos) << r.out;
}

TEST_F(ShadingThresholds, BadInputsAreOneLineAndExitCodes) {
  for (const auto& args : std::vector<std::vector<std::string>>{{}, {"/nonexistent.csv"}, {csv_.string(), "x"}}) {
    const cglab::ProcessResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::ofstream(csv_) << "backend,knob,value\nosmesa,flat,8\n";
  const cglab::ProcessResult r = run({csv_.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "shading_thresholds: the CSV has no column triangles\n");
}

}  // namespace
