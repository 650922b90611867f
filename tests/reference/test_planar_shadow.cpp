// reference/planar_shadow.h on its own: the shadow matrix sends every point where the line from
// the light through it meets the floor (and leaves floor points where they are), and the convex
// hull test keeps the hull's inside and edge and rejects what lies beyond it.
#include <gtest/gtest.h>

#include "reference/planar_shadow.h"

namespace cglab::shadow {
namespace {

TEST(PlanarShadow, TheMatrixProjectsAlongTheLightRayOntoTheFloor) {
  const glm::dvec3 light{-2, 5, -2};
  for (const glm::dvec3 p : {glm::dvec3{0, 1.1, 0}, glm::dvec3{1.6, 1.2, -0.6}, glm::dvec3{-3, 4.5, 2}}) {
    const glm::dvec4 q = shadow_matrix(light) * glm::dvec4(p, 1);
    const glm::dvec2 expected = on_floor(light, p);
    EXPECT_NEAR(q.y / q.w, 0, 1e-12);
    EXPECT_NEAR(q.x / q.w, expected.x, 1e-12);
    EXPECT_NEAR(q.z / q.w, expected.y, 1e-12);
    // on_floor's point lies on the ray from the light through p.
    const glm::dvec3 hit{expected.x, 0, expected.y};
    const glm::dvec3 along = (p - light) * (light.y / (light.y - p.y));
    EXPECT_NEAR(glm::length(light + along - hit), 0, 1e-12);
  }
  const glm::dvec4 floor_point = shadow_matrix(light) * glm::dvec4(1.5, 0, -0.5, 1);
  EXPECT_NEAR(floor_point.x / floor_point.w, 1.5, 1e-12);
  EXPECT_NEAR(floor_point.z / floor_point.w, -0.5, 1e-12);
}

TEST(PlanarShadow, TheConvexHullHoldsItsInsideAndEdgesOnly) {
  // A square's corners in any order, with a point inside that is not a corner of the hull.
  const std::vector<glm::dvec2> points{{1, 1}, {0, 0}, {0.5, 0.4}, {1, 0}, {0, 1}};
  EXPECT_TRUE(in_convex_hull(points, {0.5, 0.5}));
  EXPECT_TRUE(in_convex_hull(points, {0.9, 0.1}));
  EXPECT_TRUE(in_convex_hull(points, {1, 0.5}));  // on an edge
  EXPECT_FALSE(in_convex_hull(points, {1.01, 0.5}));
  EXPECT_FALSE(in_convex_hull(points, {0.5, -0.01}));
  EXPECT_FALSE(in_convex_hull(points, {-0.2, 1.2}));
  // A triangle: the point beyond its hypotenuse is outside though inside the bounding box.
  EXPECT_FALSE(in_convex_hull({{0, 0}, {2, 0}, {0, 2}}, {1.2, 1.2}));
  EXPECT_TRUE(in_convex_hull({{0, 0}, {2, 0}, {0, 2}}, {0.9, 0.9}));
}

}  // namespace
}  // namespace cglab::shadow
