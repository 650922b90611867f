#include "reference/planar_shadow.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace cglab::shadow {

glm::dmat4 shadow_matrix(const glm::dvec3& light) {
  const glm::dvec4 plane{0, 1, 0, 0}, l{light, 1};
  glm::dmat4 m(0.0);
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) m[col][row] = (row == col ? glm::dot(plane, l) : 0.0) - l[row] * plane[col];
  }
  return m;
}

glm::dvec2 on_floor(const glm::dvec3& light, const glm::dvec3& p) {
  const double t = light.y / (light.y - p.y);
  return {light.x + (p.x - light.x) * t, light.z + (p.z - light.z) * t};
}

bool in_convex_hull(std::vector<glm::dvec2> points, glm::dvec2 q) {
  std::sort(points.begin(), points.end(),
            [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // Andrew's monotone chain, counter-clockwise
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = 0; i + 1 < k; ++i) {
    if (cross(hull[i], hull[i + 1], q) < 0) return false;
  }
  return true;
}

}  // namespace cglab::shadow
