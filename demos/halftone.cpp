// halftone — lecture 7.1 "Halbtonverfahren": intensity levels on a bi-level display by spatial
// integration. An n×n cell of black and white pixels shows n² + 1 levels; a dither matrix orders
// its pixels (color/halftone.h), and level k lights the k pixels with the smallest entries.
//
// view=patterns draws the n² + 1 patterns with glBitmap (each pattern pixel enlarged zoom times; at
// zoom 1 the eye integrates them into greys). view=dither is ordered dithering of a gradient, the
// slide's "Farbverlauf mit 8x8 Dither-Matrizen": the columns whose intensity rounds to level k are
// filled through glPolygonStipple with level k's pattern. The stipple is anchored to the window, so
// neighbouring strips continue one matrix: pixel (x, y) is lit exactly when D[y mod n][x mod n] < k.
// matrix=1 is plain thresholding at ½ (no dithering), for comparison. gradient=colour dithers R, G
// and B each through its own glColorMask pass. Below the 1:1 rows, glPixelZoom + glCopyPixels
// magnify the left end of the dithered row.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/demo.h"
#include "color/color_models.h"
#include "color/halftone.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

namespace halftone = cglab::halftone;
using cglab::text::Align;

int text_pixels(int height) { return std::clamp(height / 22, 10, 28); }

struct Rect {
  int x, y, width, height;  // window pixels, y up
};

// --- patterns ---------------------------------------------------------------------------------

// The n²+1 tiles in a grid, each a whole number of (zoomed) cells so that its mean is exactly k/n².
struct PatternGrid {
  int n, zoom, columns, side, gap;
  Rect tile(int k, int width, int height, int text_px) const {
    const int rows = (n * n + 1 + columns - 1) / columns;
    const int grid_w = columns * side + (columns - 1) * gap, grid_h = rows * (side + gap + text_px);
    const int left = (width - grid_w) / 2, top = height - 2 * text_px - (height - 2 * text_px - grid_h) / 2;
    const int row = k / columns, column = k % columns;
    return {left + column * (side + gap), top - row * (side + gap + text_px) - side, side, side};
  }
};

// The largest tiles that fit, over every column count; where no tile of zoomed cells fits, the
// zoom is lowered (the title names the zoom drawn).
PatternGrid pattern_grid(int n, int zoom, int width, int height) {
  const int t = text_pixels(height), count = n * n + 1, gap = t / 2;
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

void draw_pattern(const halftone::DitherMatrix& m, int level, const Rect& r, int zoom) {
  glColor3f(0, 0, 0);
  glRecti(r.x, r.y, r.x + r.width, r.y + r.height);
  const std::vector<GLubyte> bits = halftone::bitmap(m, level, r.width, r.height, zoom);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows padded to bytes only
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glColor3f(1, 1, 1);  // the raster colour is the current colour at glWindowPos
  glWindowPos2i(r.x, r.y);
  glBitmap(r.width, r.height, 0, 0, 0, 0, bits.data());
  glPopClientAttrib();
}

// --- dithering --------------------------------------------------------------------------------

// Rows of the dither view: the smooth gradient, the dithered gradient at 1:1, the magnified part.
// Heights are multiples of 8, so each row holds whole cells of every matrix.
struct DitherLayout {
  Rect original, dithered, magnified;
  int zoom;
};

DitherLayout dither_layout(int width, int height, int zoom) {
  const int t = text_pixels(height);
  const int left = t / 2, w = width - t;
  const int row = std::max(8, (height - 7 * t) / 3 / 8 * 8);
  const Rect original{left, height - 2 * t - row, w, row};
  const Rect dithered{left, original.y - 2 * t - row, w, row};
  const Rect magnified{left, dithered.y - 2 * t - row, w / zoom * zoom, row / zoom * zoom};
  return {original, dithered, magnified, zoom};
}

// The gradient: intensity rises from 0 to 1 across the row, sampled at pixel centres.
double gradient_at(const Rect& r, int x) { return (x - r.x + 0.5) / r.width; }

struct ColourRamp {
  cglab::color::Rgb from, to;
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
std::vector<Run> level_runs(const Rect& r, int n, const ColourRamp& ramp, int c) {
  std::vector<Run> runs;
  for (int x = r.x; x < r.x + r.width; ++x) {
    const int k = halftone::level_of(ramp.channel(c, gradient_at(r, x)), n);
    if (runs.empty() || runs.back().level != k) {
      runs.push_back({x, x + 1, k});
    } else {
      runs.back().x1 = x + 1;
    }
  }
  return runs;
}

// What the CPU model says pixel (x, y) of the dithered row holds in channel c: 0 or 255.
int dithered_model(const halftone::DitherMatrix& m, const Rect& r, const ColourRamp& ramp, int c, int x, int y) {
  return m.lit(halftone::level_of(ramp.channel(c, gradient_at(r, x)), m.n), x, y) ? 255 : 0;
}

class Halftone final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "halftone",
        .section = "7.1 Halbtonverfahren",
        .summary = "n×n halftone patterns (n²+1 levels) and ordered dithering of a gradient with glPolygonStipple",
        .variants = {{"patterns_4x4", "the 17 patterns of a 4×4 cell, each pattern pixel shown 3 times enlarged", {}},
                     {"patterns_3x3", "the 10 patterns of a 3×3 cell", {{"n", "3"}, {"zoom", "4"}}},
                     {"patterns_1to1", "the 17 patterns at 1:1: the eye integrates them into greys", {{"zoom", "1"}}},
                     {"dither_2x2",
                      "ordered dithering of a gradient with the 2×2 matrix: 5 levels",
                      {{"view", "dither"}, {"matrix", "2"}}},
                     {"dither_4x4",
                      "ordered dithering with the 4×4 matrix: 17 levels",
                      {{"view", "dither"}, {"matrix", "4"}}},
                     {"dither_8x8",
                      "the slide's example: ordered dithering with the 8×8 matrix, 65 levels",
                      {{"view", "dither"}, {"matrix", "8"}}},
                     {"threshold",
                      "no dithering: every pixel thresholded at ½, two levels and a hard edge",
                      {{"view", "dither"}, {"matrix", "1"}}},
                     {"dither_8x8_colour",
                      "a colour gradient, R, G and B each dithered with the 8×8 matrix: 8 colours",
                      {{"view", "dither"}, {"matrix", "8"}, {"gradient", "colour"}}}},
        .params = {ParamSpec::choice("view", "patterns", {{"patterns", 0}, {"dither", 1}},
                                     "the halftone patterns or a dithered gradient"),
                   ParamSpec::integral("n", 4, 1, 8, "patterns: the cell is n×n pixels"),
                   ParamSpec::integral("zoom", 3, 1, 8, "enlargement of each pattern pixel, and of the inset"),
                   ParamSpec::choice("matrix", "8", {{"1", 1}, {"2", 2}, {"4", 4}, {"8", 8}},
                                     "dither: the dither matrix size (1 = threshold only)"),
                   ParamSpec::choice("gradient", "grey", {{"grey", 0}, {"colour", 1}},
                                     "dither: a grey ramp or a colour ramp dithered per channel"),
                   ParamSpec::toggle("labels", true, "titles and levels")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {}; }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    glClearColor(0.3f, 0.3f, 0.4f, 1);  // not black or white: the bi-level pixels stand apart from it
    glClear(GL_COLOR_BUFFER_BIT);
    cglab::use_pixel_ortho(f.width, f.height);
    if (p.text("view") == "patterns") {
      draw_patterns(f);
    } else {
      draw_dither(f);
    }
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::Image image = cglab::read_frame(f.width, f.height);
    return f.params.text("view") == "patterns" ? pattern_metrics(f, image) : dither_metrics(f, image);
  }

 private:
  static const std::uint8_t* at(const cglab::Image& image, int x, int y) {  // window y up
    return image.pixel(x, image.height - 1 - y);
  }

  void draw_patterns(const cglab::Frame& f) {
    const cglab::ParamValues& p = f.params;
    const int n = p.integer("n"), zoom = p.integer("zoom"), t = text_pixels(f.height);
    const halftone::DitherMatrix m = halftone::dither_matrix(n);
    const PatternGrid grid = pattern_grid(n, zoom, f.width, f.height);
    for (int k = 0; k <= n * n; ++k) {
      const Rect r = grid.tile(k, f.width, f.height, t);
      draw_pattern(m, k, r, grid.zoom);
      if (p.on("labels")) {
        cglab::text::draw(std::to_string(k) + "/" + std::to_string(n * n), r.x + r.width / 2, r.y - t,
                          {.pixels = std::max(9, t - 2), .align = Align::centre});
      }
    }
    if (p.on("labels")) {
      const std::string size = std::to_string(n) + "×" + std::to_string(n);
      cglab::text::draw(size + " cell: " + std::to_string(n * n + 1) + " levels" +
                            (grid.zoom > 1 ? ", pixels ×" + std::to_string(grid.zoom) : ", 1:1"),
                        f.width / 2, f.height - t - t / 3, {.pixels = t, .align = Align::centre});
    }
  }

  void draw_dither(const cglab::Frame& f) {
    const cglab::ParamValues& p = f.params;
    const int n = p.choice_value("matrix"), t = text_pixels(f.height);
    const halftone::DitherMatrix m = halftone::dither_matrix(n);
    const ColourRamp& ramp = p.text("gradient") == "colour" ? kColour : kGrey;
    const DitherLayout l = dither_layout(f.width, f.height, p.integer("zoom"));

    // The original: a smooth ramp, interpolated by GL between the two ends.
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3d(ramp.channel(0, 0), ramp.channel(1, 0), ramp.channel(2, 0));
    glVertex2i(l.original.x, l.original.y);
    glColor3d(ramp.channel(0, 1), ramp.channel(1, 1), ramp.channel(2, 1));
    glVertex2i(l.original.x + l.original.width, l.original.y);
    glVertex2i(l.original.x + l.original.width, l.original.y + l.original.height);
    glColor3d(ramp.channel(0, 0), ramp.channel(1, 0), ramp.channel(2, 0));
    glVertex2i(l.original.x, l.original.y + l.original.height);
    glEnd();

    // The dithered row: black, then for each channel each level's columns through its stipple.
    const Rect& d = l.dithered;
    glColor3f(0, 0, 0);
    glRecti(d.x, d.y, d.x + d.width, d.y + d.height);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1, 1, 1);
    for (int c = 0; c < 3; ++c) {
      glColorMask(c == 0, c == 1, c == 2, GL_TRUE);
      for (const Run& run : level_runs(d, n, ramp, c)) {
        const auto mask = halftone::stipple(m, run.level);
        glPolygonStipple(mask.data());
        glRecti(run.x0, d.y, run.x1, d.y + d.height);
      }
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_POLYGON_STIPPLE);

    // The inset: the left end of the dithered row, zoom times enlarged.
    const Rect& z = l.magnified;
    if (z.width > 0 && z.height > 0) {  // (a frame too small leaves no room for it)
      glPixelZoom(float(l.zoom), float(l.zoom));
      glWindowPos2i(z.x, z.y);
      glCopyPixels(d.x, d.y, z.width / l.zoom, z.height / l.zoom, GL_COLOR);
      glPixelZoom(1, 1);
    }

    if (p.on("labels")) {
      const cglab::text::Style s{.pixels = t};
      const std::string matrix = n == 1 ? "threshold at ½ (no dither matrix): 2 levels"
                                        : std::to_string(n) + "×" + std::to_string(n) +
                                              " dither matrix: " + std::to_string(n * n + 1) + " levels";
      cglab::text::draw("original gradient", l.original.x, l.original.y + l.original.height + t / 3, s);
      cglab::text::draw(matrix + ", 1:1", d.x, d.y + d.height + t / 3, s);
      cglab::text::draw("its left end ×" + std::to_string(l.zoom), z.x, z.y + z.height + t / 3, s);
    }
  }

  cglab::Metrics pattern_metrics(const cglab::Frame& f, const cglab::Image& image) {
    const cglab::ParamValues& p = f.params;
    const int n = p.integer("n"), zoom = p.integer("zoom"), t = text_pixels(f.height);
    const halftone::DitherMatrix m = halftone::dither_matrix(n);
    const PatternGrid grid = pattern_grid(n, zoom, f.width, f.height);
    double worst = 0;
    long wrong_pixels = 0;
    std::vector<double> means;
    for (int k = 0; k <= n * n; ++k) {
      const Rect r = grid.tile(k, f.width, f.height, t);
      if (r.x < 0 || r.y < 0 || r.x + r.width > f.width || r.y + r.height > f.height) continue;  // a frame too small
      long lit = 0;
      for (int y = r.y; y < r.y + r.height; ++y) {
        for (int x = r.x; x < r.x + r.width; ++x) {
          const int v = at(image, x, y)[0];
          lit += v == 255;
          wrong_pixels += v != (m.lit(k, (x - r.x) / grid.zoom, (y - r.y) / grid.zoom) ? 255 : 0);
        }
      }
      const double mean = double(lit) / (double(r.width) * r.height);
      worst = std::max(worst, std::abs(mean - double(k) / (n * n)));
      means.push_back(mean);
    }
    std::sort(means.begin(), means.end());
    const double distinct = double(std::unique(means.begin(), means.end()) - means.begin());
    return {{"levels", n * n + 1.0},
            {"distinct_pattern_means", distinct},
            {"pattern_mean_max_error", worst},
            {"pixels_not_as_modelled", double(wrong_pixels)}};
  }

  // The dithered row against the CPU model, pixel by pixel, and its local mean against the
  // gradient: windows of 4n columns (whole cells), the row's full height.
  cglab::Metrics dither_metrics(const cglab::Frame& f, const cglab::Image& image) {
    const cglab::ParamValues& p = f.params;
    const int n = p.choice_value("matrix");
    const halftone::DitherMatrix m = halftone::dither_matrix(n);
    const ColourRamp& ramp = p.text("gradient") == "colour" ? kColour : kGrey;
    Rect d = dither_layout(f.width, f.height, p.integer("zoom")).dithered;
    if (d.y < 0 || d.width <= 0) d.height = 0;  // a frame too small for the row: nothing to compare
    long wrong_pixels = 0;
    double worst_local = 0;
    const int window = 4 * std::max(n, 2);
    for (int c = 0; c < 3; ++c) {
      for (int x0 = (d.x + n - 1) / n * n; x0 + window <= d.x + d.width; x0 += n) {
        double lit = 0, wanted = 0;
        for (int x = x0; x < x0 + window; ++x) {
          wanted += ramp.channel(c, gradient_at(d, x)) * d.height;
          for (int y = d.y; y < d.y + d.height; ++y) lit += at(image, x, y)[c] / 255.0;
        }
        worst_local = std::max(worst_local, std::abs(lit - wanted) / (double(window) * d.height));
      }
      for (int y = d.y; y < d.y + d.height; ++y) {
        for (int x = d.x; x < d.x + d.width; ++x)
          wrong_pixels += at(image, x, y)[c] != dithered_model(m, d, ramp, c, x, y);
      }
    }
    return {{"levels", n * n + 1.0},
            {"local_mean_max_error", worst_local},
            {"local_mean_window_columns", double(window)},
            {"quantisation_bound", 0.5 / (n * n)},
            {"pixels_not_as_modelled", double(wrong_pixels)}};
  }
};

}  // namespace

CGLAB_DEMO(Halftone)
