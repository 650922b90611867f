#include "reference/box_filter.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace cglab::aa {

double polygon_area(const std::vector<Point>& polygon) {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) / 2;
}

namespace {

// One Sutherland-Hodgman step: keeps the part of `in` where inside(p) holds, cutting each edge that
// crosses the line at the point cut(a, b).
template <typename Inside, typename Cut>
std::vector<Point> clip_half_plane(const std::vector<Point>& in, Inside inside, Cut cut) {
  std::vector<Point> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const Point& a = in[i];
    const Point& b = in[(i + 1) % in.size()];
    const bool a_in = inside(a), b_in = inside(b);
    if (a_in) out.push_back(a);
    if (a_in != b_in) out.push_back(cut(a, b));
  }
  return out;
}

Point cut_at_x(const Point& a, const Point& b, double x) { return {x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}; }
Point cut_at_y(const Point& a, const Point& b, double y) { return {a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}; }

}  // namespace

std::vector<Point> clip_to_rect(const std::vector<Point>& polygon, double x0, double y0, double x1, double y1) {
  std::vector<Point> p = polygon;
  p = clip_half_plane(
      p, [&](const Point& q) { return q.x >= x0; }, [&](auto& a, auto& b) { return cut_at_x(a, b, x0); });
  p = clip_half_plane(
      p, [&](const Point& q) { return q.x <= x1; }, [&](auto& a, auto& b) { return cut_at_x(a, b, x1); });
  p = clip_half_plane(
      p, [&](const Point& q) { return q.y >= y0; }, [&](auto& a, auto& b) { return cut_at_y(a, b, y0); });
  p = clip_half_plane(
      p, [&](const Point& q) { return q.y <= y1; }, [&](auto& a, auto& b) { return cut_at_y(a, b, y1); });
  return p;
}

Image BoxFiltered::rounded() const {
  Image image{width, height, std::vector<std::uint8_t>(rgb.size())};
  for (size_t i = 0; i < rgb.size(); ++i) image.rgb[i] = std::uint8_t(std::clamp(std::lround(rgb[i]), 0L, 255L));
  return image;
}

BoxFiltered box_filter(const FlatScene& scene) {
  const int w = scene.width, h = scene.height;
  BoxFiltered out{w, h, std::vector<double>(size_t(w) * h * 3, 0.0), std::vector<std::uint8_t>(size_t(w) * h, 0),
                  std::vector<double>(size_t(w) * h, 0.0)};
  std::vector<double> largest(size_t(w) * h, 0.0);  // the largest share of one polygon in each pixel
  for (const FlatPolygon& polygon : scene.polygons) {
    double min_x = w, max_x = 0, min_y = h, max_y = 0;
    for (const Point& v : polygon.vertices) {
      min_x = std::min(min_x, v.x), max_x = std::max(max_x, v.x);
      min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
    }
    const int x_begin = std::max(0, int(std::floor(min_x))), x_end = std::min(w, int(std::ceil(max_x)));
    const int y_begin = std::max(0, int(std::floor(min_y))), y_end = std::min(h, int(std::ceil(max_y)));
    for (int y = y_begin; y < y_end; ++y) {
      for (int x = x_begin; x < x_end; ++x) {
        const double area = polygon_area(clip_to_rect(polygon.vertices, x, y, x + 1, y + 1));
        if (area <= 0) continue;
        const size_t i = size_t(h - 1 - y) * w + x;
        for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] += area * polygon.colour[c];
        out.covered[i] += area;
        largest[i] = std::max(largest[i], area);
      }
    }
  }
  constexpr double kWhole = 1 - 1e-9;  // a pixel one colour fills, up to rounding of the areas
  for (size_t i = 0; i < out.covered.size(); ++i) {
    const double rest = std::max(0.0, 1 - out.covered[i]);
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] += rest * scene.background[c];
    out.edge[i] = (largest[i] < kWhole && rest < kWhole) ? 1 : 0;
  }
  return out;
}

AaError error_against(const Image& image, const BoxFiltered& exact) {
  if (image.width != exact.width || image.height != exact.height) {
    throw InternalError("error_against: the image is " + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + ", the reference " + std::to_string(exact.width) + "x" +
                        std::to_string(exact.height));
  }
  AaError e;
  double sum = 0, edge_sum = 0;
  for (size_t i = 0; i < exact.edge.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(double(image.rgb[i * 3 + c]) - exact.rgb[i * 3 + c]);
      sum += d * d;
      e.max_lsb = std::max(e.max_lsb, d);
      if (exact.edge[i]) {
        edge_sum += d * d;
        e.edge_max_lsb = std::max(e.edge_max_lsb, d);
      }
    }
    e.edge_pixels += exact.edge[i];
  }
  e.rmse_lsb = std::sqrt(sum / double(exact.rgb.size()));
  e.edge_rmse_lsb = e.edge_pixels > 0 ? std::sqrt(edge_sum / (3.0 * e.edge_pixels)) : 0;
  return e;
}

}  // namespace cglab::aa
