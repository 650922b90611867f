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
#include <string>
#include <vector>

#include "app/demo.h"
#include "color/halftone.h"
#include "color/halftone_picture.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

namespace halftone = cglab::halftone;
using cglab::color::Rect;
using cglab::color::text_pixels;
using cglab::text::Align;
using namespace cglab::halftone;  // the tiles, the rows, the ramps and their checks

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

  // The patterns: n²+1 distinct means, each k/n², every pixel as modelled. The dither: the row
  // pixel for pixel against the model, its local mean against the gradient.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const cglab::Image image = cglab::read_frame(f.width, f.height);
    if (p.text("view") == "patterns") {
      const int n = p.integer("n");
      const PatternCheck c = check_patterns(image, n, p.integer("zoom"));
      return {{"levels", n * n + 1.0},
              {"distinct_pattern_means", c.distinct_means},
              {"pattern_mean_max_error", c.mean_max_error},
              {"pixels_not_as_modelled", double(c.pixels_not_as_modelled)}};
    }
    const int n = p.choice_value("matrix");
    const DitherCheck c = check_dither(image, n, p.text("gradient") == "colour" ? kColour : kGrey, p.integer("zoom"));
    return {{"levels", n * n + 1.0},
            {"local_mean_max_error", c.local_mean_max_error},
            {"local_mean_window_columns", double(c.window_columns)},
            {"quantisation_bound", 0.5 / (n * n)},
            {"pixels_not_as_modelled", double(c.pixels_not_as_modelled)}};
  }

 private:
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
};

}  // namespace

CGLAB_DEMO(Halftone)
