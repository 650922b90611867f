// depth_buffer on real GL pixels, driven through its own code: the raw view shows each plane's
// window depth z_w as reference/depth_precision.h computes it (and the variant text's numbers are
// those values), the linear view shows equal grey steps for equally spaced planes, the floor's raw
// depth is affine in the screen row, and at 16 bits the farthest plane rounds to the cleared 1.0
// and vanishes; the floor's work is bounded and bad or degenerate near planes are refused or
// stay finite.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "reference/depth_precision.h"
#include "support/demo_harness.h"
#include "toolkit/readback.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using DepthBufferDemo = DemoClass;
#include "depth_buffer.cpp"

namespace {

using cglab::testing::DemoHarness;
namespace dp = cglab::depth;
constexpr int kSize = 256;

// The grey of plane i's strip in the middle row.
int grey_of_plane(const cglab::Image& image, int i, int count) {
  return image.pixel(int((i + 0.5) * kSize / count), kSize / 2)[0];
}

const cglab::Variant& variant(const std::string& name) {
  static const cglab::DemoInfo info = DepthBufferDemo().info();
  for (const cglab::Variant& v : info.variants) {
    if (v.name == name) return v;
  }
  throw std::runtime_error("no variant " + name);
}

TEST(DepthBuffer, RawViewShowsEachPlanesWindowDepth) {
  DemoHarness h(std::make_unique<DepthBufferDemo>(), "planes_raw", {}, kSize, kSize);
  const cglab::Image image = h.draw();
  std::ostringstream text;  // the variant text lists the same values to two decimals
  for (int i = 0; i < 8; ++i) {
    const double d = 1 + (i + 0.5) * 9 / 8, z_w = dp::window_depth(-d, 1, 10);
    EXPECT_NEAR(grey_of_plane(image, i, 8), 255 * z_w, 1.0) << "plane at " << d;
    text << (i ? ", " : "") << std::fixed << std::setprecision(2) << z_w;
  }
  EXPECT_NE(variant("planes_raw").meaning.find(text.str()), std::string::npos) << text.str();
  EXPECT_LE(h.metric("plane_depth_formula_max_error_steps"), 1.0);
}

TEST(DepthBuffer, LinearViewShowsEqualGreySteps) {
  DemoHarness h(std::make_unique<DepthBufferDemo>(), "planes_linear", {}, kSize, kSize);
  const cglab::Image image = h.draw();
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(grey_of_plane(image, i, 8), 255 * (i + 0.5) / 8, 1.0) << "plane " << i;
  EXPECT_NEAR(h.metric("eye_distance_centre"), 1 + 4.5 * 9 / 8, 1e-4) << "the fifth plane is at the centre";
}

TEST(DepthBuffer, SmallNearPushesEveryPlaneTowardsWhite) {
  DemoHarness h(std::make_unique<DepthBufferDemo>(), "planes_raw_small_near", {}, kSize, kSize);
  const cglab::Image image = h.draw();
  const double first = dp::window_depth(-(0.1 + 0.5 * 9.9 / 8), 0.1, 10);
  EXPECT_NEAR(grey_of_plane(image, 0, 8), 255 * first, 1.0);
  std::ostringstream text;
  text << "z_w " << std::fixed << std::setprecision(2) << first;
  EXPECT_NE(variant("planes_raw_small_near").meaning.find(text.str()), std::string::npos) << text.str();
  for (int i = 1; i < 8; ++i) EXPECT_GT(grey_of_plane(image, i, 8), 255 * 0.95) << "plane " << i;
}

TEST(DepthBuffer, FloorDepthIsAffineInTheScreenRow) {
  DemoHarness h(std::make_unique<DepthBufferDemo>(), "floor_raw", {}, kSize, kSize);
  h.draw();
  // Rows of the lower half, where the floor is: z_w = a + b·row exactly (1/z_e is affine in row).
  const cglab::BufferValues<float> depth = cglab::read_depth(kSize, kSize);
  const int y0 = 4, y1 = kSize / 2 - 30;
  const double a = depth.at(kSize / 2, y0), b = (depth.at(kSize / 2, y1) - a) / (y1 - y0);
  ASSERT_GT(b, 0) << "the floor recedes up the screen";
  for (int y = y0; y <= y1; ++y) EXPECT_NEAR(depth.at(kSize / 2, y), a + b * (y - y0), 2e-6) << "row " << y;
}

TEST(DepthBuffer, At16BitsTheFarthestPlaneRoundsToOneAndVanishes) {
  DemoHarness h(std::make_unique<DepthBufferDemo>(), "planes_linear_16bit", {{"view", "color"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  ASSERT_EQ(h.framebuffer().depth_bits, 16);
  const double last = 0.1 + 7.5 * (1000 - 0.1) / 8;
  EXPECT_GE(dp::window_depth(-last, 0.1, 1000) * 65535, 65534.5) << "rounds to the cleared 65535";
  const std::uint8_t* p = image.pixel(kSize - 8, kSize / 2);
  EXPECT_EQ(p[0] + p[1] + p[2], 0) << "the last plane's strip shows the black background";
  const std::uint8_t* q = image.pixel(kSize - 40, kSize / 2);
  EXPECT_GT(q[0] + q[1] + q[2], 100) << "the plane before it is drawn";
}

// Issue 12, item 5: a thin slab far away at a wide aspect once asked for 5·10^11 columns (an int
// overflow, no floor); the tiles now widen instead, and the default floor keeps its square tiles.
TEST(DepthBuffer, FloorTilesAreBoundedAtAnyAspect) {
  const FloorTiles extreme = floor_tiles(
      {.near = 999.999, .far = 1000, .right = 999.999 * std::tan(75 * std::numbers::pi / 180) * 8192, .top = 1});
  EXPECT_LE(extreme.columns, FloorTiles::kMaxColumns + 1);
  EXPECT_GE(extreme.columns * extreme.width, 1000 * std::tan(75 * std::numbers::pi / 180) * 8192)
      << "to the frustum's edge";
  const FloorTiles usual = floor_tiles({.near = 1, .far = 10, .right = std::tan(std::numbers::pi / 6), .top = 1});
  EXPECT_EQ(usual.width, usual.depth) << "square tiles";
  EXPECT_EQ(usual.columns, 11);

  DemoHarness h(std::make_unique<DepthBufferDemo>(), "floor_raw",
                {{"fov_y", "150"}, {"near", "999.999"}, {"far", "1000"}}, 8192, 1);
  h.draw();
  EXPECT_EQ(h.metric("eye_distance_centre"), 1000) << "the one row is the horizon: background at far";
}

// Issue 12, item 11: values GL would refuse or turn into a meaningless matrix once they are floats.
TEST(DepthBuffer, NearOrFarThatGlCannotHoldAreUsageErrors) {
  for (const cglab::Settings& bad : {cglab::Settings{{"near", "1e-46"}}, cglab::Settings{{"near", "1e-39"}},
                                     cglab::Settings{{"near", "1e-35"}, {"fov_y", "10"}},
                                     cglab::Settings{{"near", "0"}}, cglab::Settings{{"near", "5"}, {"far", "5"}}}) {
    EXPECT_THROW(DemoHarness(std::make_unique<DepthBufferDemo>(), "planes_raw", bad, kSize, kSize), cglab::UsageError)
        << bad.front().first << "=" << bad.front().second;
  }
}

// Issue 12, item 12: near 1e-30 puts every plane at z_w = 1 - 1e-30/d, which rounds to the cleared
// 1.0; the centre's eye distance is then far, not the infinity of fn / (f - z_w (f - n)).
TEST(DepthBuffer, TinyNearGivesAFiniteEyeDistance) {
  DemoHarness h(std::make_unique<DepthBufferDemo>(), "planes_raw", {{"near", "1e-30"}}, kSize, kSize);
  h.draw();
  EXPECT_EQ(h.metric("raw_depth_centre"), 1);
  EXPECT_DOUBLE_EQ(h.metric("eye_distance_centre"), 10);
}

}  // namespace
