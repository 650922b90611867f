#include "toolkit/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "backends/gl.h"
#include "core/errors.h"
#include "toolkit/saved_state.h"
#include "toolkit/shapes.h"
#include "toolkit/text.h"

namespace cglab::plot {

namespace {

const glm::vec3 kInk{0.85f, 0.85f, 0.85f};   // frame, ticks, labels, titles
const glm::vec3 kGrid{0.30f, 0.30f, 0.30f};  // grid lines
constexpr int kPad = 1;                      // empty pixels kept along the area's edge

int tick_length(int font) { return std::max(3, font / 3); }
int gap(int font) { return std::max(2, font / 4); }
int line_height(int font) { return text::ascent(font) + text::descent(font); }
// The baseline that centres a line of text vertically on y.
int centred_baseline(double y, int font) {
  return int(std::lround(y - (text::ascent(font) - text::descent(font)) / 2.0));
}

// Pixel space of the viewport with the state a flat drawing needs; everything comes back at the end.
class PixelSpace {
 public:
  PixelSpace() {
    glGetIntegerv(GL_VIEWPORT, viewport);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, viewport[2], 0, viewport[3], -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_ALPHA_TEST, GL_LIGHTING, GL_TEXTURE_2D, GL_CULL_FACE,
                       GL_BLEND, GL_FOG, GL_COLOR_LOGIC_OP, GL_SCISSOR_TEST, GL_LINE_SMOOTH}) {
      glDisable(cap);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  // Drawing from here on stays inside `r`.
  void clip_to(const Rect& r) const {
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport[0] + r.x, viewport[1] + r.y, r.width, r.height);
  }
  void text(const std::string& s, int x, int y, int font, glm::vec3 colour, text::Align align) const {
    text::draw(s, viewport[0] + x, viewport[1] + y,
               text::Style{.pixels = font, .r = colour.r, .g = colour.g, .b = colour.b, .align = align});
  }
  GLint viewport[4] = {0, 0, 0, 0};

 private:
  SavedState saved_{GL_ENABLE_BIT | GL_CURRENT_BIT | GL_LINE_BIT | GL_SCISSOR_BIT | GL_COLOR_BUFFER_BIT |
                    GL_POLYGON_BIT};
};

void colour(glm::vec3 c) { glColor3f(c.r, c.g, c.b); }
// A filled pixel rectangle [x0, x1) × [y0, y1): exact on every rasteriser.
void pixels(int x0, int y0, int x1, int y1) { glRecti(x0, y0, x1, y1); }

void check(const Axis& a, const char* which) {
  const bool bad = !std::isfinite(a.min) || !std::isfinite(a.max) || a.min >= a.max || (a.log10 && a.min <= 0);
  if (bad) {
    throw RuntimeError(std::string("plot: the ") + which + " axis needs finite min < max" +
                       (a.log10 ? " and min > 0 (log10)" : ""));
  }
}

std::vector<double> automatic_ticks(const Axis& a) {
  std::vector<double> ticks;
  if (a.log10) {
    const int first = int(std::ceil(std::log10(a.min) - 1e-9)), last = int(std::floor(std::log10(a.max) + 1e-9));
    const int stride = std::max(1, (last - first + 8) / 9);  // at most about 9 decades labelled
    for (int k = first; k <= last; k += stride) ticks.push_back(std::pow(10.0, k));
    return ticks;
  }
  // The largest 1-2-5 step that still gives at least 4 intervals.
  const double range = a.max - a.min, magnitude = std::pow(10.0, std::floor(std::log10(range)));
  double step = magnitude / 10;
  for (double m : {5.0, 2.0, 1.0, 0.5, 0.2}) {
    if (range / (m * magnitude) >= 4) {
      step = m * magnitude;
      break;
    }
  }
  for (double k = std::ceil(a.min / step - 1e-9); k * step <= a.max + 1e-9 * step; ++k) {
    ticks.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);
  }
  return ticks;
}

// 10 with a superscript exponent: 10⁻³, 10⁶; 1 and 10 as they are.
std::string power_of_ten(int exponent) {
  if (exponent == 0) return "1";
  if (exponent == 1) return "10";
  static const char* const kSuperscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string digits;
  for (int e = std::abs(exponent); e > 0; e /= 10) digits.insert(0, kSuperscript[e % 10]);
  return std::string("10") + (exponent < 0 ? "⁻" : "") + digits;
}

// The shortest plain decimal that reads back as `v` (to 1e-9 relative; %g only for very large or
// small values), with a real minus sign.
std::string plain_number(double v) {
  const bool plain = v == 0 || (std::abs(v) >= 1e-4 && std::abs(v) < 1e7);
  char buffer[40] = "0";
  for (int digits = plain ? 0 : 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, plain ? "%.*f" : "%.*g", digits, v);
    if (std::abs(std::strtod(buffer, nullptr) - v) <= 1e-9 * std::abs(v)) break;
  }
  std::string s = buffer;
  if (!s.empty() && s[0] == '-') s.replace(0, 1, "−");
  return s;
}

}  // namespace

std::string Plot::tick_label(const Axis& axis, double value) const {
  if (axis.log10) {
    const double exponent = std::log10(value);
    if (std::abs(exponent - std::round(exponent)) < 1e-9) return power_of_ten(int(std::lround(exponent)));
  }
  return plain_number(value);
}

Plot::Plot(Rect area, Axis x, Axis y, int font_pixels)
    : area_(area), x_(std::move(x)), y_(std::move(y)), font_(font_pixels) {
  check(x_, "x");
  check(y_, "y");
  for (Axis* a : {&x_, &y_}) {
    if (a->ticks.empty()) a->ticks = automatic_ticks(*a);
    std::erase_if(a->ticks, [&](double t) { return !(along(*a, t) >= -1e-9 && along(*a, t) <= 1 + 1e-9); });
  }
  int widest_x = 0, widest_y = 0;
  for (double t : x_.ticks) widest_x = std::max(widest_x, text::width(tick_label(x_, t), font_));
  for (double t : y_.ticks) widest_y = std::max(widest_y, text::width(tick_label(y_, t), font_));
  const int line = line_height(font_), tick = tick_length(font_), g = gap(font_);
  const int left = std::max(kPad + widest_y + g + tick, kPad + widest_x / 2 + 1);
  const int right = kPad + std::max(widest_x / 2 + 1, g);
  const int bottom = kPad + (x_.title.empty() ? 0 : line + g) + line + g + tick;
  const int top = kPad + std::max(y_.title.empty() ? 0 : line + g, line / 2 + 1);
  data_ = {area_.x + left, area_.y + bottom, area_.width - left - right, area_.height - bottom - top};
  for (const std::string* title : {&x_.title, &y_.title}) {
    if (text::width(*title, font_) > area_.width - 2 * kPad) {
      throw RuntimeError("plot: the axis title \"" + *title + "\" is wider than the plot");
    }
  }
  if (data_.width < 16 || data_.height < 16) {
    throw RuntimeError("plot: an area of " + std::to_string(area_.width) + "x" + std::to_string(area_.height) +
                       " pixels leaves no room for the data at " + std::to_string(font_) + " px text");
  }
}

double Plot::along(const Axis& a, double v) const {
  if (a.log10) return (std::log10(v) - std::log10(a.min)) / (std::log10(a.max) - std::log10(a.min));
  return (v - a.min) / (a.max - a.min);
}

glm::dvec2 Plot::to_pixels(glm::dvec2 data) const {
  return {data_.x + along(x_, data.x) * data_.width, data_.y + along(y_, data.y) * data_.height};
}

void Plot::draw_axes(bool grid) const {
  const PixelSpace space;
  const int tick = tick_length(font_), g = gap(font_);
  const int x0 = data_.x, y0 = data_.y, x1 = data_.x + data_.width, y1 = data_.y + data_.height;
  // The tick's pixel column (row): the one its value maps into, kept on the data area.
  const auto column = [&](double v) { return std::clamp(int(std::floor(to_pixels({v, y_.min}).x)), x0, x1 - 1); };
  const auto row = [&](double v) { return std::clamp(int(std::floor(to_pixels({x_.min, v}).y)), y0, y1 - 1); };
  if (grid) {
    colour(kGrid);
    for (double t : x_.ticks) pixels(column(t), y0, column(t) + 1, y1);
    for (double t : y_.ticks) pixels(x0, row(t), x1, row(t) + 1);
  }
  colour(kInk);
  pixels(x0, y0, x1, y0 + 1);  // the frame
  pixels(x0, y1 - 1, x1, y1);
  pixels(x0, y0, x0 + 1, y1);
  pixels(x1 - 1, y0, x1, y1);
  for (double t : x_.ticks) pixels(column(t), y0 - tick, column(t) + 1, y0);
  for (double t : y_.ticks) pixels(x0 - tick, row(t), x0, row(t) + 1);
  const int x_label_baseline = y0 - tick - g - text::ascent(font_);
  for (double t : x_.ticks) {
    space.text(tick_label(x_, t), column(t), x_label_baseline, font_, kInk, text::Align::centre);
  }
  for (double t : y_.ticks) {
    space.text(tick_label(y_, t), x0 - tick - g, centred_baseline(row(t) + 0.5, font_), font_, kInk,
               text::Align::right);
  }
  if (!x_.title.empty()) {
    const int half = text::width(x_.title, font_) / 2;
    const int centre = std::clamp((x0 + x1) / 2, area_.x + kPad + half, area_.x + area_.width - kPad - half);
    space.text(x_.title, centre, x_label_baseline - text::descent(font_) - g - text::ascent(font_), font_, kInk,
               text::Align::centre);
  }
  if (!y_.title.empty()) {
    space.text(y_.title, area_.x + kPad, y1 + g + text::descent(font_), font_, kInk, text::Align::left);
  }
}

void Plot::line(const std::vector<glm::dvec2>& data, glm::vec3 c, float width, const std::string& legend) {
  {
    const PixelSpace space;
    space.clip_to(data_);
    colour(c);
    glLineWidth(width);
    glBegin(GL_LINE_STRIP);
    for (const glm::dvec2& d : data) {
      const glm::dvec2 p = to_pixels(d);
      if (std::isfinite(p.x) && std::isfinite(p.y)) {
        glVertex2d(p.x, p.y);
      } else {  // a gap: end the strip and start a new one
        glEnd();
        glBegin(GL_LINE_STRIP);
      }
    }
    glEnd();
  }
  if (!legend.empty()) legend_.push_back({legend, c, width, 0});
}

void Plot::points(const std::vector<glm::dvec2>& data, glm::vec3 c, float size, const std::string& legend) {
  {
    const PixelSpace space;
    space.clip_to(data_);
    colour(c);
    for (const glm::dvec2& d : data) {
      const glm::dvec2 p = to_pixels(d);
      if (std::isfinite(p.x) && std::isfinite(p.y)) shapes::disc({p.x, p.y, 0}, size / 2.0, 20);
    }
  }
  if (!legend.empty()) legend_.push_back({legend, c, 0, size});
}

void Plot::label(glm::dvec2 at, const std::string& s, glm::vec3 c, bool left_of_point) const {
  const PixelSpace space;
  const glm::dvec2 p = to_pixels(at);
  const int w = text::width(s, font_);
  const int start = int(std::lround(left_of_point ? p.x - font_ / 2.0 - w : p.x + font_ / 2.0));
  const int x = std::clamp(start, area_.x + kPad, area_.x + area_.width - kPad - w);
  const int y = std::clamp(centred_baseline(p.y, font_), area_.y + kPad + text::descent(font_),
                           area_.y + area_.height - kPad - text::ascent(font_));
  space.text(s, x, y, font_, c, text::Align::left);
}

void Plot::draw_legend(Corner corner) const {
  if (legend_.empty()) return;
  const PixelSpace space;
  const int g = gap(font_), line = line_height(font_), sample = 2 * font_;
  int widest = 0;
  for (const Entry& e : legend_) widest = std::max(widest, text::width(e.text, font_));
  const int w = g + sample + g + widest + g, h = g + int(legend_.size()) * line + g;
  const bool left = corner == Corner::top_left || corner == Corner::bottom_left;
  const bool top = corner == Corner::top_left || corner == Corner::top_right;
  const int x = left ? data_.x + g : data_.x + data_.width - g - w;
  const int y = top ? data_.y + data_.height - g - h : data_.y + g;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.05f, 0.05f, 0.05f, 0.85f);  // the box: the lines behind it stay faintly visible
  pixels(x, y, x + w, y + h);
  glDisable(GL_BLEND);
  colour(kInk);
  pixels(x, y, x + w, y + 1);
  pixels(x, y + h - 1, x + w, y + h);
  pixels(x, y, x + 1, y + h);
  pixels(x + w - 1, y, x + w, y + h);
  for (size_t i = 0; i < legend_.size(); ++i) {
    const Entry& e = legend_[i];
    const double centre = y + h - g - (double(i) + 0.5) * line;
    colour(e.colour);
    if (e.line_width > 0) {
      const int thickness = std::max(1, int(std::lround(e.line_width)));
      const int bottom = int(std::floor(centre - thickness / 2.0));
      pixels(x + g, bottom, x + g + sample, bottom + thickness);
    } else {
      shapes::disc({x + g + sample / 2.0, centre, 0}, e.point_size / 2.0, 20);
    }
    space.text(e.text, x + g + sample + g, centred_baseline(centre, font_), font_, kInk, text::Align::left);
  }
}

}  // namespace cglab::plot
