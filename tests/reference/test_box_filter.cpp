// reference/box_filter.h and the anti-aliasing test scene on their own: polygon areas, clipping to a
// pixel square, coverage values known in closed form, area conservation over the whole test scene,
// no two of its polygons overlapping, and the error measures.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "reference/aa_test_scene.h"
#include "reference/box_filter.h"

namespace cglab::aa {
namespace {

TEST(BoxFilter, PolygonAreaIsTheSameInBothOrientations) {
  const std::vector<Point> ccw{{0, 0}, {3, 0}, {3, 2}, {0, 2}};
  const std::vector<Point> cw{{0, 0}, {0, 2}, {3, 2}, {3, 0}};
  EXPECT_DOUBLE_EQ(polygon_area(ccw), 6);
  EXPECT_DOUBLE_EQ(polygon_area(cw), 6);
  EXPECT_DOUBLE_EQ(polygon_area({{0, 0}, {4, 0}, {0, 4}}), 8);
}

TEST(BoxFilter, ClippingToAPixelKeepsTheInsidePart) {
  const std::vector<Point> triangle{{0, 0}, {4, 0}, {0, 4}};                // x + y <= 4
  EXPECT_DOUBLE_EQ(polygon_area(clip_to_rect(triangle, 0, 0, 1, 1)), 1);    // inside
  EXPECT_DOUBLE_EQ(polygon_area(clip_to_rect(triangle, 1, 2, 2, 3)), 0.5);  // the diagonal halves it
  EXPECT_NEAR(polygon_area(clip_to_rect(triangle, 3, 0, 4, 1)), 0.5, 1e-12);
  EXPECT_TRUE(clip_to_rect(triangle, 3, 3, 4, 4).empty());  // outside
  EXPECT_DOUBLE_EQ(polygon_area(clip_to_rect(triangle, -10, -10, 10, 10)), 8);
}

TEST(BoxFilter, CoverageOfAHalfPlaneAndADiagonal) {
  // A bar over x in [0, 2.25] of a 4 x 1 frame: pixels 0 and 1 full, pixel 2 a quarter, pixel 3 none.
  const FlatScene bar{4, 1, {0, 0, 0}, {{{{0, 0}, {2.25, 0}, {2.25, 1}, {0, 1}}, {200, 100, 40}}}};
  const BoxFiltered b = box_filter(bar);
  EXPECT_DOUBLE_EQ(b.at(0, 0, 0), 200);
  EXPECT_DOUBLE_EQ(b.at(1, 1 - 1, 1), 100);
  EXPECT_NEAR(b.at(2, 0, 0), 50, 1e-9);
  EXPECT_NEAR(b.at(2, 0, 2), 10, 1e-9);
  EXPECT_DOUBLE_EQ(b.at(3, 0, 0), 0);
  EXPECT_FALSE(b.is_edge(0, 0));
  EXPECT_TRUE(b.is_edge(2, 0));
  EXPECT_FALSE(b.is_edge(3, 0));

  // The triangle x + y <= 4 in white on black in a 4 x 4 frame; row 0 of the result is the top (y = 3).
  const FlatScene diagonal{4, 4, {0, 0, 0}, {{{{0, 0}, {4, 0}, {0, 4}}, {255, 255, 255}}}};
  const BoxFiltered d = box_filter(diagonal);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const double expected = x + y < 3 ? 255 : (x + y == 3 ? 127.5 : 0);
      EXPECT_NEAR(d.at(x, 3 - y, 0), expected, 1e-9) << x << "," << y;
      EXPECT_EQ(d.is_edge(x, 3 - y), x + y == 3) << x << "," << y;
    }
  }
  EXPECT_EQ(d.rounded().pixel(1, 3 - 2)[0], 128);  // 127.5 rounds half away from zero
}

TEST(BoxFilter, TestSceneConservesEveryPolygonsAreaAndNoTwoOverlap) {
  for (const auto& [w, h] : {std::pair{512, 512}, std::pair{256, 256}, std::pair{320, 200}}) {
    const FlatScene scene = aa_test_scene(w, h);
    ASSERT_GE(scene.polygons.size(), 30u);
    double polygons = 0;
    for (const FlatPolygon& p : scene.polygons) polygons += polygon_area(p.vertices);
    const BoxFiltered exact = box_filter(scene);
    double covered = 0, most = 0;
    int edges = 0;
    for (size_t i = 0; i < exact.covered.size(); ++i) {
      covered += exact.covered[i];
      most = std::max(most, exact.covered[i]);
      edges += exact.edge[i];
    }
    EXPECT_NEAR(covered, polygons, 1e-6 * polygons) << w << "x" << h << ": every polygon lies inside the frame";
    EXPECT_LE(most, 1 + 1e-9) << w << "x" << h << ": a pixel covered more than once means two polygons overlap";
    EXPECT_GT(edges, (w + h) * 4) << w << "x" << h;
    EXPECT_LT(edges, w * h / 4) << w << "x" << h;
  }
}

TEST(BoxFilter, SiemensStarCentreIsTheMeanOfWedgesAndGaps) {
  const FlatScene scene = aa_test_scene(512, 512);
  const BoxFiltered exact = box_filter(scene);
  // The star's centre pixel: wedges and gaps of equal angle cover half of a square centred on the
  // centre each way; the centre lies at (153.6, 327.68), so the pixel around it is close to that.
  const int x = 153, row = 511 - 327;
  const double mean = (scene.background[0] + scene.polygons[0].colour[0]) / 2.0;
  EXPECT_NEAR(exact.at(x, row, 0), mean, 25);
  EXPECT_TRUE(exact.is_edge(x, row));
}

TEST(BoxFilter, ErrorMeasuresInLsb) {
  const FlatScene diagonal{4, 4, {0, 0, 0}, {{{{0, 0}, {4, 0}, {0, 4}}, {255, 255, 255}}}};
  const BoxFiltered exact = box_filter(diagonal);
  Image image = exact.rounded();
  AaError e = error_against(image, exact);
  EXPECT_DOUBLE_EQ(e.max_lsb, 0.5);  // the four 127.5 pixels, rounded
  EXPECT_EQ(e.edge_pixels, 4);
  EXPECT_DOUBLE_EQ(e.edge_rmse_lsb, 0.5);
  EXPECT_NEAR(e.rmse_lsb, std::sqrt(4 * 3 * 0.25 / 48), 1e-12);
  image.pixel(0, 3)[1] = 235;  // window pixel (0, 0), inside: an error of 20 in one channel
  e = error_against(image, exact);
  EXPECT_DOUBLE_EQ(e.max_lsb, 20);
  EXPECT_DOUBLE_EQ(e.edge_max_lsb, 0.5);
  EXPECT_THROW(error_against(Image{2, 2, std::vector<std::uint8_t>(12)}, exact), InternalError);
}

}  // namespace
}  // namespace cglab::aa
