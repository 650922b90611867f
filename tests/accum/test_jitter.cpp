// accum/jitter.h without GL: the Red Book's tables have the sizes, ranges and centre their file
// describes, and jitter_offsets keeps its contract for every pass count it accepts or refuses.
#include <gtest/gtest.h>

#include <cmath>

#include "accum/jitter.h"
#include "core/errors.h"

namespace cglab::accum {
namespace {

TEST(Jitter, RedBookTablesLieInsideThePixelAndAreCentred) {
  for (const int size : {2, 3, 4, 8, 15, 24, 66}) {
    const auto table = redbook_table(size);
    ASSERT_EQ(int(table.size()), size);
    double sx = 0, sy = 0;
    for (const JitterPoint& p : table) {
      EXPECT_LT(std::fabs(p.x), 0.5f) << size;
      EXPECT_LT(std::fabs(p.y), 0.5f) << size;
      sx += p.x;
      sy += p.y;
    }
    EXPECT_NEAR(sx / size, 0, 1e-6) << size;
    EXPECT_NEAR(sy / size, 0, 1e-6) << size;
  }
  EXPECT_TRUE(redbook_table(16).empty());
}

TEST(Jitter, SquareCountsAreTheCentresOfAGrid) {
  const auto grid = jitter_offsets(16);
  ASSERT_EQ(grid.size(), 16u);
  EXPECT_FLOAT_EQ(grid[0].x, -0.375f);
  EXPECT_FLOAT_EQ(grid[0].y, -0.375f);
  EXPECT_FLOAT_EQ(grid[15].x, 0.375f);
  EXPECT_FLOAT_EQ(grid[5].x, -0.125f);
  EXPECT_FLOAT_EQ(grid[5].y, -0.125f);
  const auto one = jitter_offsets(1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].x, 0.0f);
  EXPECT_EQ(one[0].y, 0.0f);
  EXPECT_EQ(jitter_offsets(1024).size(), 1024u);
  EXPECT_EQ(jitter_offsets(8)[0].x, kJitter8[0].x) << "a table size takes the table, not a grid";
}

TEST(Jitter, OtherCountsAreRefusedWithTheAcceptedOnes) {
  for (const int n : {0, -4, 5, 32, 1000}) {
    EXPECT_FALSE(has_jitter_offsets(n)) << n;
    EXPECT_THROW(jitter_offsets(n), UsageError) << n;
  }
  for (const int n : {1, 2, 3, 4, 8, 9, 15, 16, 24, 64, 66, 256, 1024}) EXPECT_TRUE(has_jitter_offsets(n)) << n;
  try {
    jitter_offsets(32);
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(jitter_offset_counts()), std::string::npos);
  }
}

}  // namespace
}  // namespace cglab::accum
