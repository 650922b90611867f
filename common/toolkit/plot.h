// A plot drawn with GL inside a demo's picture: a frame with ticks and tick labels on both axes,
// axis titles, an optional grid, lines, points, labels at data points and a legend, on linear or
// log10 axes. Text goes through toolkit/text.h (DejaVu Sans, whole pixels).
//
// Contract:
// - `area` is a rectangle of the current viewport in pixels ((x, y) its bottom-left corner). The
//   plot lays itself out inside it: the data area is what is left after room for the tick labels
//   (the widest label of each axis, measured with the font), the tick marks and the two axis
//   titles (x centred below the tick labels, y above the top left corner of the data area). So no
//   tick label or title is ever clipped by `area`; the constructor throws RuntimeError when the
//   area is too small to leave a data area of at least 16 × 16 pixels.
// - An axis spans [min, max]; log10 axes need 0 < min. Empty `ticks` are chosen automatically: the
//   decades of a log10 axis, the largest 1-2-5 step of a linear one that gives at least 4 intervals. A tick label is
//   the shortest plain number ("0.25", "1000"), on a log10 axis a power of ten is written 10⁻³. Bad axes (min ≥ max,
//   non-finite, min ≤ 0 on a log axis) throw RuntimeError (a bug in the caller).
// - to_pixels() maps data to viewport pixels (continuous: pixel column i covers [i, i + 1));
//   line() and points() draw through that map, clipped to the data area; non-finite data are
//   skipped (a line breaks there). Tick marks, grid lines and the frame sit on pixel centres.
// - Every drawing call leaves the GL state as it found it (glPushAttrib and both matrix stacks, via
//   SavedState); it draws over the colour buffer, ignoring depth, stencil and lighting. Colours are
//   chosen for a dark background (the demos clear to black).
#pragma once
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace cglab::plot {

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;  // viewport pixels, y up
};

struct Axis {
  std::string title{};
  double min = 0, max = 1;
  bool log10 = false;
  std::vector<double> ticks{};  // data values; empty: chosen automatically
};

enum class Corner { top_left, top_right, bottom_left, bottom_right };

class Plot {
 public:
  Plot(Rect area, Axis x, Axis y, int font_pixels);

  // The frame, ticks, tick labels, axis titles and (with `grid`) a grid line at every tick.
  void draw_axes(bool grid = true) const;
  // A polyline through `data`, `width` pixels wide; a non-empty `legend` adds an entry.
  void line(const std::vector<glm::dvec2>& data, glm::vec3 colour, float width, const std::string& legend = "");
  // A filled dot of `size` pixels across at each point; a non-empty `legend` adds an entry.
  void points(const std::vector<glm::dvec2>& data, glm::vec3 colour, float size, const std::string& legend = "");
  // `text` beside the data point `at`: vertically centred on it, starting half an em to its right
  // (or ending half an em to its left), moved inside `area` where it would stick out.
  void label(glm::dvec2 at, const std::string& text, glm::vec3 colour, bool left_of_point = false) const;
  // The entries of line() and points() in the order they were added, in a box in a corner of the data area.
  void draw_legend(Corner corner = Corner::top_right) const;

  glm::dvec2 to_pixels(glm::dvec2 data) const;
  Rect data_area() const { return data_; }
  const std::vector<double>& x_ticks() const { return x_.ticks; }
  const std::vector<double>& y_ticks() const { return y_.ticks; }
  // A tick label as draw_axes writes it.
  std::string tick_label(const Axis& axis, double value) const;

 private:
  struct Entry {
    std::string text;
    glm::vec3 colour;
    float line_width;  // > 0: a line sample
    float point_size;  // > 0: a dot
  };
  double along(const Axis& axis, double value) const;  // 0 at min, 1 at max

  Rect area_, data_;
  Axis x_, y_;
  int font_;
  std::vector<Entry> legend_;
};

}  // namespace cglab::plot
