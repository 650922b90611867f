// The --bench CSV: one header line with the fixed columns first, then the extra named columns the
// sweep's first row brings; a later row with other names is a programming error of the demo.
#include <gtest/gtest.h>

#include <sstream>
#include <utility>
#include <vector>

#include "app/bench_runner.h"
#include "core/errors.h"

namespace cglab {
namespace {

TEST(BenchCsv, ExtraColumnsFollowTheFixedOnes) {
  std::ostringstream out;
  BenchCsv csv(out, "osmesa");
  csv.row("near", "0.1", 1.5, ImageError{0.25, 3}, {{"measured", 0.002}, {"predicted", 0.003}});
  csv.row("near", "0.01", 2, ImageError{0, 0}, {{"measured", 0.02}, {"predicted", 0.03}});
  csv.finish();
  EXPECT_EQ(out.str(),
            "backend,knob,value,ms_per_frame,rms_error_lsb,max_error_lsb,measured,predicted\n"
            "osmesa,near,0.1,1.5,0.25,3,0.002,0.003\n"
            "osmesa,near,0.01,2,0,0,0.02,0.03\n");
}

// Counts such as bytes stay whole (4194304, not 4.1943e+06); measured fractions keep six digits.
TEST(BenchCsv, CountsAreWrittenInFull) {
  std::ostringstream out;
  BenchCsv csv(out, "osmesa");
  csv.row("samples", "16", 12.345678, ImageError{1.23456789, 17},
          {{"memory_bytes", 4194304}, {"samples_passed", 1e12}});
  EXPECT_EQ(out.str(),
            "backend,knob,value,ms_per_frame,rms_error_lsb,max_error_lsb,memory_bytes,samples_passed\n"
            "osmesa,samples,16,12.3457,1.23457,17,4194304,1000000000000\n");
}

TEST(BenchCsv, WithoutExtrasTheHeaderIsTheFixedOne) {
  std::ostringstream out;
  BenchCsv csv(out, "egl");
  csv.row("variant", "current", 0.5, ImageError{0, 0}, {});
  EXPECT_EQ(out.str(), "backend,knob,value,ms_per_frame,rms_error_lsb,max_error_lsb\negl,variant,current,0.5,0,0\n");
}

TEST(BenchCsv, ASweepWithoutRowsStillHasItsHeader) {
  std::ostringstream out;
  BenchCsv csv(out, "egl");
  csv.finish();
  EXPECT_EQ(out.str(), "backend,knob,value,ms_per_frame,rms_error_lsb,max_error_lsb\n");
}

TEST(BenchCsv, OtherNamesInALaterRowAreAnInternalError) {
  std::ostringstream out;
  BenchCsv csv(out, "osmesa");
  csv.row("k", "1", 1, ImageError{}, {{"a", 1}});
  EXPECT_THROW(csv.row("k", "2", 1, ImageError{}, {{"b", 1}}), InternalError);
  EXPECT_THROW(csv.row("k", "3", 1, ImageError{}, {}), InternalError);
  EXPECT_THROW(csv.row("k", "4", 1, ImageError{}, {{"a", 1}, {"b", 2}}), InternalError);
}

// One value per cell: a knob's value packing several (zfighting's "depth_bits=16 near=0.1" was
// one) is the demo's mistake; the extra columns carry the others.
TEST(BenchCsv, AKnobAndItsValueArePlain) {
  for (const auto& [knob, value] : std::vector<std::pair<std::string, std::string>>{
           {"min_separation", "depth_bits=16 near=0.1"}, {"near", "0.1,0.2"}, {"two words", "1"}, {"near", ""}}) {
    std::ostringstream out;
    BenchCsv csv(out, "osmesa");
    EXPECT_THROW(csv.row(knob, value, 1, ImageError{}, {}), InternalError) << knob << "=" << value;
    EXPECT_EQ(out.str(), "") << value;
  }
  std::ostringstream out;
  BenchCsv csv(out, "osmesa");
  csv.row("framebuffer", "depth24+stencil8", 1, ImageError{}, {});
  csv.row("near", "1e-05", 1, ImageError{}, {});
  EXPECT_EQ(csv.rows(), 2);
}

TEST(BenchCsv, ColumnNamesMustBePlain) {
  for (const char* bad : {"a,b", "", "ms_per_frame", "two words", "quote\""}) {
    std::ostringstream out;
    BenchCsv csv(out, "osmesa");
    EXPECT_THROW(csv.row("k", "1", 1, ImageError{}, {{bad, 1}}), InternalError) << bad;
    EXPECT_EQ(out.str(), "") << bad;
  }
}

}  // namespace
}  // namespace cglab
