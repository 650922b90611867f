// The picture of demos/halftone.cpp and what its metrics count, without GL: where the n²+1
// pattern tiles and the rows of the dither view go, the gradients dithered, the runs of columns
// of one level that glPolygonStipple fills, and the read-back frame checked against the model.
//
// Contract: rectangles are window pixels, y up (color/picture.h); an Image is read back top row
// first (core/image.h). A frame too small for a tile or a row leaves it out of the checks.
#pragma once
#include <vector>

#include "color/color_models.h"
#include "color/halftone.h"
#include "color/picture.h"
#include "core/image.h"

namespace cglab::halftone {

// The n²+1 tiles in a grid, each a whole number of (zoomed) cells so that its mean is exactly k/n².
struct PatternGrid {
  int n, zoom, columns, side, gap;
  // Tile k (level k/n²) of a width × height frame, its label text_px tall below it.
  color::Rect tile(int k, int width, int height, int text_px) const;
};

// The largest tiles that fit, over every column count; where no tile of zoomed cells fits, the
// zoom is lowered (the title names the zoom drawn).
PatternGrid pattern_grid(int n, int zoom, int width, int height);

// Rows of the dither view: the smooth gradient, the dithered gradient at 1:1, the magnified part.
// Heights are multiples of 8, so each row holds whole cells of every matrix.
struct DitherLayout {
  color::Rect original, dithered, magnified;
  int zoom;
};
DitherLayout dither_layout(int width, int height, int zoom);

// The gradient: intensity rises from 0 to 1 across the row, sampled at pixel centres.
double gradient_at(const color::Rect& r, int x);

struct ColourRamp {
  color::Rgb from, to;
  double channel(int c, double t) const {
    const double a[3] = {from.r, from.g, from.b}, b[3] = {to.r, to.g, to.b};
    return a[c] + (b[c] - a[c]) * t;
  }
};
constexpr ColourRamp kGrey{{0, 0, 0}, {1, 1, 1}};
constexpr ColourRamp kColour{{0.05, 0.15, 0.6}, {1, 0.75, 0.1}};  // deep blue to orange

// The runs of columns of one level for channel c: [x0, x1) and the level.
struct Run {
  int x0, x1, level;
};
std::vector<Run> level_runs(const color::Rect& r, int n, const ColourRamp& ramp, int c);

// What the CPU model says pixel (x, y) of the dithered row holds in channel c: 0 or 255.
int dithered_model(const DitherMatrix& m, const color::Rect& r, const ColourRamp& ramp, int c, int x, int y);

// The pattern tiles of a frame: each tile's share of lit pixels against k/n², how many tiles
// differ, and every pixel against the pattern (the tile's corner anchors it).
struct PatternCheck {
  double distinct_means = 0, mean_max_error = 0;
  long pixels_not_as_modelled = 0;
};
PatternCheck check_patterns(const Image& image, int n, int zoom);

// The dithered row against the CPU model, pixel by pixel, and its local mean against the
// gradient: windows of `window_columns` (4n, whole cells), the row's full height.
struct DitherCheck {
  double local_mean_max_error = 0;
  int window_columns = 0;
  long pixels_not_as_modelled = 0;
};
DitherCheck check_dither(const Image& image, int n, const ColourRamp& ramp, int zoom);

}  // namespace cglab::halftone
