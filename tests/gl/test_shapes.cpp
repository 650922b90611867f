// toolkit/shapes.h on real GL pixels: a disc covers the pixels within its radius and no others, the
// star reaches its radius at the tips and only the inner radius between them, a rectangle covers
// exactly its pixels at its depth, and fill_viewport covers the whole viewport whatever the
// matrices, giving them back.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/gl_state_snapshot.h"
#include "support/gl_test_context.h"
#include "toolkit/readback.h"
#include "toolkit/shapes.h"
#include "toolkit/view.h"

namespace cglab::shapes {
namespace {

constexpr int kSize = 64;

class Shapes : public ::testing::Test {
 protected:
  Shapes() : context_(kSize, kSize, FramebufferNeeds{.depth_bits = 24}) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    use_pixel_ortho(kSize, kSize);
    glColor3f(1, 1, 1);
  }
  // Whether window pixel (x, y) (y up) is lit.
  static bool lit(const Image& image, int x, int y) { return image.pixel(x, image.height - 1 - y)[0] > 127; }
  testing::GLTestContext context_;
};

TEST_F(Shapes, DiscCoversThePixelsWithinItsRadius) {
  const glm::dvec3 centre{30.3, 33.6, 0};
  const double radius = 20;
  disc(centre, radius, 64);
  const Image image = read_frame(kSize, kSize);
  long inside = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double d = std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y);
      // A 64-gon's edge lies at most r(1 - cos(π/64)) = 0.024 px inside the circle.
      if (d < radius - 0.5) {
        ASSERT_TRUE(lit(image, x, y)) << x << "," << y;
      }
      if (d > radius + 0.5) {
        ASSERT_FALSE(lit(image, x, y)) << x << "," << y;
      }
      inside += lit(image, x, y);
    }
  }
  EXPECT_NEAR(double(inside), std::numbers::pi * radius * radius, 2 * std::numbers::pi * radius * 0.5);
}

TEST_F(Shapes, DiscLiesInThePlaneOfItsCentre) {
  use_aspect_ortho(kSize, kSize);  // z in [-1, 1], window depth (1 - z) / 2
  glEnable(GL_DEPTH_TEST);
  disc({0, 0, 0.5}, 0.5, 32);
  EXPECT_NEAR(depth_at(kSize / 2, kSize / 2), 0.25, 1e-6);
  EXPECT_NEAR(depth_at(kSize / 2 + 10, kSize / 2 - 7), 0.25, 1e-6);
}

TEST_F(Shapes, StarReachesItsTipsAndItsInnerCorners) {
  glTranslatef(32, 32, 0);
  star(28, 0.4f);
  const Image image = read_frame(kSize, kSize);
  for (int tip = 0; tip < 5; ++tip) {
    const double a = std::numbers::pi / 2 + tip * 2 * std::numbers::pi / 5;
    const double between = a + std::numbers::pi / 5;
    // Along a tip's direction the star is lit out to nearly 28 px, between two tips only to 11.2 px.
    EXPECT_TRUE(lit(image, int(32 + 25 * std::cos(a)), int(32 + 25 * std::sin(a)))) << "tip " << tip;
    EXPECT_TRUE(lit(image, int(32 + 9 * std::cos(between)), int(32 + 9 * std::sin(between)))) << "corner " << tip;
    EXPECT_FALSE(lit(image, int(32 + 14 * std::cos(between)), int(32 + 14 * std::sin(between)))) << "notch " << tip;
  }
}

TEST_F(Shapes, RectCoversExactlyItsPixelsAtItsDepth) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kSize, 0, kSize, -1, 1);  // a larger z is nearer: window depth (1 - z) / 2
  glEnable(GL_DEPTH_TEST);
  rect(10, 20, 30, 50, 0.5);
  const Image image = read_frame(kSize, kSize);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      ASSERT_EQ(lit(image, x, y), x >= 10 && x < 30 && y >= 20 && y < 50) << x << "," << y;
    }
  }
  EXPECT_NEAR(depth_at(15, 25), 0.25, 1e-6);
}

TEST_F(Shapes, RectIsCounterClockwiseSoItFacesTheEye) {
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  rect(0, 0, kSize, kSize);
  EXPECT_TRUE(lit(read_frame(kSize, kSize), kSize / 2, kSize / 2)) << "culled as a back face";
}

TEST_F(Shapes, FillViewportCoversEveryPixelWhateverTheMatricesAndKeepsThem) {
  glViewport(8, 4, 40, 50);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-7, 3, 2, 9, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glRotatef(30, 0, 0, 1);
  const testing::GLStateSnapshot before;
  fill_viewport();
  EXPECT_EQ(before.difference(testing::GLStateSnapshot()), "");
  const Image image = read_frame(kSize, kSize);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      ASSERT_EQ(lit(image, x, y), x >= 8 && x < 48 && y >= 4 && y < 54) << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace cglab::shapes
