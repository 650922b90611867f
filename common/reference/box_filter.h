// The exact box-filtered image of a flat-coloured 2-D scene (lecture "Szenen-Anti-Aliasing": the
// value every anti-aliasing technique approximates). A pixel's value is the mean of the scene over
// its pixel square: each polygon's area inside the square (the polygon clipped to the square,
// Sutherland-Hodgman, then the shoelace area) times its colour, plus the background for the rest.
//
// Contract: coordinates are window pixels with y up, pixel (x, y) is the square [x, x+1] × [y, y+1]
// (GL's pixel centres lie at x + 0.5). Polygons are convex and do not overlap one another (a point
// of the plane lies in at most one of them; they may share edges), so the areas add up. The result
// is in units of 8-bit steps (LSB, 0..255) before any rounding, top row first like an Image.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace cglab::aa {

struct Point {
  double x, y;
};

using Rgb8 = std::array<std::uint8_t, 3>;

struct FlatPolygon {
  std::vector<Point> vertices;  // convex, either orientation
  Rgb8 colour;
};

struct FlatScene {
  int width = 0, height = 0;  // the window the coordinates refer to
  Rgb8 background;
  std::vector<FlatPolygon> polygons;  // drawn after the background, none overlapping another
};

// The area of a simple polygon (shoelace formula), >= 0 whatever its orientation.
double polygon_area(const std::vector<Point>& polygon);
// `polygon` clipped to the rectangle [x0, x1] × [y0, y1] (Sutherland-Hodgman; exact for a convex
// polygon). Empty where they do not overlap.
std::vector<Point> clip_to_rect(const std::vector<Point>& polygon, double x0, double y0, double x1, double y1);

struct BoxFiltered {
  int width = 0, height = 0;
  std::vector<double> rgb;         // width * height * 3, in LSB (0..255), top row first
  std::vector<std::uint8_t> edge;  // width * height, top row first: 1 where no one colour fills the pixel
  std::vector<double> covered;     // width * height, top row first: the area of all polygons in the pixel

  double at(int x, int row, int channel) const { return rgb[(size_t(row) * width + x) * 3 + channel]; }
  bool is_edge(int x, int row) const { return edge[size_t(row) * width + x] != 0; }
  Image rounded() const;  // each value rounded to the nearest 8-bit step
};

BoxFiltered box_filter(const FlatScene& scene);

// An image's error against the exact values, in LSB over all channels: root mean square and
// maximum, over the whole image and over edge pixels only.
struct AaError {
  double rmse_lsb = 0, max_lsb = 0;
  double edge_rmse_lsb = 0, edge_max_lsb = 0;
  int edge_pixels = 0;
};
// Throws InternalError when the sizes differ.
AaError error_against(const Image& image, const BoxFiltered& exact);

}  // namespace cglab::aa
