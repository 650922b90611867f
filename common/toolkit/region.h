// Which pixels of a frame lie well inside a convex polygon given in window coordinates: the pixels
// a measurement may count without meeting the polygon's edge pixels, whose coverage and colour
// depend on the rasteriser.
#pragma once
#include <cmath>
#include <vector>

#include <glm/vec2.hpp>

#include "core/image.h"

namespace cglab {

// Calls visit(x, row, rgb) for every pixel of `image` (row 0 at the top, like Image) whose centre
// lies at least `margin` pixels inside `polygon`, a convex polygon in window coordinates (y up)
// listed counter-clockwise.
template <typename Visit>
void for_pixels_inside(const Image& image, const std::vector<glm::dvec2>& polygon, double margin, Visit visit) {
  for (int row = 0; row < image.height; ++row) {
    for (int x = 0; x < image.width; ++x) {
      const glm::dvec2 c{x + 0.5, image.height - row - 0.5};
      bool inside = true;
      for (size_t i = 0; i < polygon.size() && inside; ++i) {
        const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);  // > 0: left of a→b
        inside = cross / std::hypot(b.x - a.x, b.y - a.y) >= margin;
      }
      if (inside) visit(x, row, image.pixel(x, row));
    }
  }
}

}  // namespace cglab
