#include "color/halftone_picture.h"

#include <algorithm>
#include <cmath>

namespace cglab::halftone {

namespace {

const std::uint8_t* at(const Image& image, int x, int y) { return image.pixel(x, image.height - 1 - y); }  // y up

}  // namespace

color::Rect PatternGrid::tile(int k, int width, int height, int text_px) const {
  const int rows = (n * n + 1 + columns - 1) / columns;
  const int grid_w = columns * side + (columns - 1) * gap, grid_h = rows * (side + gap + text_px);
  const int left = (width - grid_w) / 2, top = height - 2 * text_px - (height - 2 * text_px - grid_h) / 2;
  const int row = k / columns, column = k % columns;
  return {left + column * (side + gap), top - row * (side + gap + text_px) - side, side, side};
}

PatternGrid pattern_grid(int n, int zoom, int width, int height) {
  const int t = color::text_pixels(height), count = n * n + 1, gap = t / 2;
  for (int z = zoom; z >= 1; --z) {
    PatternGrid best{n, z, 0, 0, gap};
    for (int columns = 1; columns <= count; ++columns) {
      const int rows = (count + columns - 1) / columns;
      const int side_w = (width - t - (columns - 1) * gap) / columns;
      const int side_h = (height - 3 * t) / rows - gap - t;
      const int side = std::min(side_w, side_h) / (n * z) * (n * z);
      if (side > best.side) best = {n, z, columns, side, gap};
    }
    if (best.side > 0) return best;
  }
  return {n, 1, count, n, gap};  // a window too small for any grid: one row of single cells
}

DitherLayout dither_layout(int width, int height, int zoom) {
  const int t = color::text_pixels(height);
  const int left = t / 2, w = width - t;
  const int row = std::max(8, (height - 7 * t) / 3 / 8 * 8);
  const color::Rect original{left, height - 2 * t - row, w, row};
  const color::Rect dithered{left, original.y - 2 * t - row, w, row};
  const color::Rect magnified{left, dithered.y - 2 * t - row, w / zoom * zoom, row / zoom * zoom};
  return {original, dithered, magnified, zoom};
}

double gradient_at(const color::Rect& r, int x) { return (x - r.x + 0.5) / r.width; }

std::vector<Run> level_runs(const color::Rect& r, int n, const ColourRamp& ramp, int c) {
  std::vector<Run> runs;
  for (int x = r.x; x < r.x + r.width; ++x) {
    const int k = level_of(ramp.channel(c, gradient_at(r, x)), n);
    if (runs.empty() || runs.back().level != k) {
      runs.push_back({x, x + 1, k});
    } else {
      runs.back().x1 = x + 1;
    }
  }
  return runs;
}

int dithered_model(const DitherMatrix& m, const color::Rect& r, const ColourRamp& ramp, int c, int x, int y) {
  return m.lit(level_of(ramp.channel(c, gradient_at(r, x)), m.n), x, y) ? 255 : 0;
}

PatternCheck check_patterns(const Image& image, int n, int zoom) {
  const int t = color::text_pixels(image.height);
  const DitherMatrix m = dither_matrix(n);
  const PatternGrid grid = pattern_grid(n, zoom, image.width, image.height);
  PatternCheck check;
  std::vector<double> means;
  for (int k = 0; k <= n * n; ++k) {
    const color::Rect r = grid.tile(k, image.width, image.height, t);
    if (r.x < 0 || r.y < 0 || r.x + r.width > image.width || r.y + r.height > image.height) continue;  // too small
    long lit = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        const int v = at(image, x, y)[0];
        lit += v == 255;
        check.pixels_not_as_modelled += v != (m.lit(k, (x - r.x) / grid.zoom, (y - r.y) / grid.zoom) ? 255 : 0);
      }
    }
    const double mean = double(lit) / (double(r.width) * r.height);
    check.mean_max_error = std::max(check.mean_max_error, std::abs(mean - double(k) / (n * n)));
    means.push_back(mean);
  }
  std::sort(means.begin(), means.end());
  check.distinct_means = double(std::unique(means.begin(), means.end()) - means.begin());
  return check;
}

DitherCheck check_dither(const Image& image, int n, const ColourRamp& ramp, int zoom) {
  const DitherMatrix m = dither_matrix(n);
  color::Rect d = dither_layout(image.width, image.height, zoom).dithered;
  if (d.y < 0 || d.width <= 0) d.height = 0;  // a frame too small for the row: nothing to compare
  DitherCheck check{.window_columns = 4 * std::max(n, 2)};
  const int window = check.window_columns;
  for (int c = 0; c < 3; ++c) {
    for (int x0 = (d.x + n - 1) / n * n; x0 + window <= d.x + d.width; x0 += n) {
      double lit = 0, wanted = 0;
      for (int x = x0; x < x0 + window; ++x) {
        wanted += ramp.channel(c, gradient_at(d, x)) * d.height;
        for (int y = d.y; y < d.y + d.height; ++y) lit += at(image, x, y)[c] / 255.0;
      }
      check.local_mean_max_error =
          std::max(check.local_mean_max_error, std::abs(lit - wanted) / (double(window) * d.height));
    }
    for (int y = d.y; y < d.y + d.height; ++y) {
      for (int x = d.x; x < d.x + d.width; ++x)
        check.pixels_not_as_modelled += at(image, x, y)[c] != dithered_model(m, d, ramp, c, x, y);
    }
  }
  return check;
}

}  // namespace cglab::halftone
