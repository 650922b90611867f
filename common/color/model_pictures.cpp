#include "color/model_pictures.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cglab::color {

Vec3 OrbitView::eye_of(Vec3 m) const {
  const double cy = std::cos(rot_y * std::numbers::pi / 180), sy = std::sin(rot_y * std::numbers::pi / 180);
  const double cx = std::cos(rot_x * std::numbers::pi / 180), sx = std::sin(rot_x * std::numbers::pi / 180);
  const Vec3 a{cy * m.x + sy * m.z, m.y, -sy * m.x + cy * m.z};
  return {a.x, cx * a.y - sx * a.z, sx * a.y + cx * a.z};
}

Vec3 OrbitView::model_of(Vec3 e) const {
  const double cy = std::cos(rot_y * std::numbers::pi / 180), sy = std::sin(rot_y * std::numbers::pi / 180);
  const double cx = std::cos(rot_x * std::numbers::pi / 180), sx = std::sin(rot_x * std::numbers::pi / 180);
  const Vec3 a{e.x, cx * e.y + sx * e.z, -sx * e.y + cx * e.z};
  return {cy * a.x - sy * a.z, a.y, sy * a.x + cy * a.z};
}

Vec3 OrbitView::window_of(Vec3 m) const {
  const Vec3 e = eye_of(m);
  return {(e.x / aspect() + 1) / 2 * width, (e.y + 1) / 2 * height, (-e.z / 3 + 1) / 2};
}

Vec3 OrbitView::model_at(double wx, double wy, double depth) const {
  return model_of({(2 * wx / width - 1) * aspect(), 2 * wy / height - 1, -3 * (2 * depth - 1)});
}

Rgb cube_colour(bool cmy, Vec3 c) {
  if (cmy) return cmy_to_rgb({c.x, c.y, c.z});
  return {c.x, c.y, c.z};
}

Vec3 hexagon_corner(int i) {
  const double h = 60.0 * i * std::numbers::pi / 180;
  return {kRadius * std::cos(h), kTop, -kRadius * std::sin(h)};
}

Rgb hexcone_colour(Vec3 p) {
  const double v = std::clamp((p.y - kApex) / (kTop - kApex), 0.0, 1.0);
  if (v <= 0) return {0, 0, 0};
  const double qx = p.x / (kRadius * v), qy = -p.z / (kRadius * v);  // unit hexagon, y = hue 90°
  double angle = std::atan2(qy, qx) * 180 / std::numbers::pi;
  if (angle < 0) angle += 360;
  const int sector = std::min(int(angle / 60), 5);
  const double mid = (60.0 * sector + 30) * std::numbers::pi / 180;
  const double s = std::min(1.0, (qx * std::cos(mid) + qy * std::sin(mid)) / std::cos(std::numbers::pi / 6));
  if (s <= 0) return {v, v, v};
  // Where the point's ray meets the rim: t from corner `sector` to the next.
  const double c0 = 60.0 * sector * std::numbers::pi / 180, c1 = 60.0 * (sector + 1) * std::numbers::pi / 180;
  const double rx = qx / s - std::cos(c0), ry = qy / s - std::sin(c0);
  const double t = std::clamp(rx * (std::cos(c1) - std::cos(c0)) + ry * (std::sin(c1) - std::sin(c0)), 0.0, 1.0);
  return hsv_to_rgb({60.0 * (sector + t), s, v});
}

double lab_axis(double fraction) { return -kLabRange + 2 * kLabRange * fraction; }

Rect lab_square(int width, int height, int text_px) {
  const int margin = 3 * text_px;
  const int side = std::max(8, std::min(width - 2 * margin, height - 3 * margin - text_px));
  return {(width - side) / 2, margin, side, side};
}

LabGrid::LabGrid(double lightness, int cells_) : cells(cells_) {
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const Rgb c = lab_to_rgb({lightness, lab_axis(double(i) / cells), lab_axis(double(j) / cells)});
      vertex.push_back(c);
      inside.push_back(in_gamut(c));
    }
  }
}

bool LabGrid::cell_drawn(int i, int j) const {
  auto at = [&](int a, int b) { return inside[size_t(b) * (cells + 1) + a]; };
  return at(i, j) && at(i + 1, j) && at(i + 1, j + 1) && at(i, j + 1);
}

std::vector<std::string> swatch_lines(const Hsv& hsv) {
  const HsvSteps s = hsv_steps(hsv);
  auto n = [](double v) { return format_decimal(v, 4); };
  const AllModels all = all_models(s.rgb);
  return {"H = " + n(hsv.h) + "°, S = " + n(hsv.s) + ", V = " + n(hsv.v),
          "C = V·S = " + n(s.c),
          "X = C·(1 − |(H/60°) mod 2 − 1|) = " + n(s.x),
          "m = V − C = " + n(s.m),
          "(R′, G′, B′) = (" + n(s.primed.r) + ", " + n(s.primed.g) + ", " + n(s.primed.b) + ")",
          "(R, G, B)·255 = (" + n(s.rgb.r * 255) + ", " + n(s.rgb.g * 255) + ", " + n(s.rgb.b * 255) + ")",
          "rounded, halves up: " + format_rgb(all.bytes),
          format_cmyk(all.cmyk),
          format_hsv(all.hsv),
          format_lab(all.lab)};
}

Rect swatch_rect(int width, int height) {
  const int side = std::min(width, height) / 4, margin = text_pixels(height);
  return {margin, height - margin - side, side, side};
}

void ErrorSum::add(const std::uint8_t* got, const Rgb8& want) {
  for (const auto& [g, w] : {std::pair{got[0], want.r}, {got[1], want.g}, {got[2], want.b}}) {
    const double e = std::abs(int(g) - w);
    max = std::max(max, e);
    total += e;
  }
  ++count;
}

ErrorSum compare_solid(const Image& image, const std::vector<float>& depth, const std::string& model,
                       const OrbitView& view, const std::function<bool(int, int)>& skip) {
  ErrorSum sum;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double d = depth[size_t(y) * image.width + x];
      if (d >= 1 || skip(x, y)) continue;
      const Vec3 m = view.model_at(x + 0.5, y + 0.5, d);
      const Rgb expected =
          model == "hsv_hexcone"
              ? hexcone_colour(m)
              : cube_colour(model == "cmy_cube", {m.x / kCubeSide + 0.5, m.y / kCubeSide + 0.5, m.z / kCubeSide + 0.5});
      sum.add(image.pixel(x, image.height - 1 - y), to_bytes(expected));
    }
  }
  return sum;
}

LabCheck compare_lab_slice(const Image& image, double lightness, int cells, int text_px,
                           const std::function<bool(int, int)>& skip) {
  const Rect square = lab_square(image.width, image.height, text_px), frame{0, 0, image.width, image.height};
  const LabGrid grid(lightness, cells);
  LabCheck c;
  for (int y = square.y; y < square.y + square.height; ++y) {
    for (int x = square.x; x < square.x + square.width; ++x) {
      const double u = (x + 0.5 - square.x) / square.width, v = (y + 0.5 - square.y) / square.height;
      const Rgb exact = lab_to_rgb({lightness, lab_axis(u), lab_axis(v)});
      if (!in_gamut(exact) || !frame.contains(x, y)) continue;
      ++c.in_gamut;
      c.a_min = std::min(c.a_min, lab_axis(u)), c.a_max = std::max(c.a_max, lab_axis(u));
      c.b_min = std::min(c.b_min, lab_axis(v)), c.b_max = std::max(c.b_max, lab_axis(v));
      if (!grid.cell_drawn(std::min(int(u * grid.cells), grid.cells - 1),
                           std::min(int(v * grid.cells), grid.cells - 1))) {
        ++c.in_gamut_not_drawn;
      } else if (!skip(x, y)) {
        c.error.add(image.pixel(x, image.height - 1 - y), to_bytes(exact));
      }
    }
  }
  c.gamut_fraction = double(c.in_gamut) / (double(square.width) * square.height);
  return c;
}

namespace {

// A label beside the window point `at`, pushed outwards from `centre`: to the right, left or
// centred above or below as the direction from the centre points.
Label beside(const OrbitView& view, Vec3 at, Vec3 centre, const std::string& text, int t) {
  const Vec3 w = view.window_of(at), c = view.window_of(centre);
  const double dx = w.x - c.x, dy = w.y - c.y, length = std::max(1e-9, std::hypot(dx, dy));
  const int x = int(std::lround(w.x + dx / length * t * 0.6));
  const int y = int(std::lround(w.y + dy / length * t * 0.8 - t / 3.0));
  const Label::Align align = dx > length * 0.3    ? Label::Align::left
                             : dx < -length * 0.3 ? Label::Align::right
                                                  : Label::Align::centre;
  return {text, x, y, align};
}

Label title(const std::string& text, int width, int height, int t) {
  return {text, width / 2, height - t - t / 3, Label::Align::centre};
}

}  // namespace

std::vector<Label> cube_labels(const OrbitView& view, bool cmy, int t) {
  static const char* kRgbNames[8] = {"black", "red", "green", "yellow", "blue", "magenta", "cyan", "white"};
  static const char* kCmyNames[8] = {"white", "cyan", "magenta", "blue", "yellow", "green", "red", "black"};
  std::vector<Label> labels;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c = corner_coordinates(k);
    const bool visible = view.faces_eye({c.x * 2 - 1, 0, 0}) || view.faces_eye({0, c.y * 2 - 1, 0}) ||
                         view.faces_eye({0, 0, c.z * 2 - 1});
    if (!visible) continue;
    const std::string coords =
        "(" + std::to_string(int(c.x)) + "," + std::to_string(int(c.y)) + "," + std::to_string(int(c.z)) + ")";
    labels.push_back(beside(view, {kCubeSide * (c.x - 0.5), kCubeSide * (c.y - 0.5), kCubeSide * (c.z - 0.5)},
                            {0, 0, 0}, (cmy ? kCmyNames : kRgbNames)[k] + (" " + coords), t));
  }
  labels.push_back(title(cmy ? "CMY cube: (C, M, Y) = 1 − (R, G, B)" : "RGB cube (R, G, B): additive mixing",
                         view.width, view.height, t));
  return labels;
}

std::vector<Label> hexcone_labels(const OrbitView& view, int t) {
  static const char* kHues[6] = {"0° red", "60° yellow", "120° green", "180° cyan", "240° blue", "300° magenta"};
  std::vector<Label> labels;
  for (int i = 0; i < 6; ++i) labels.push_back(beside(view, hexagon_corner(i), {0, kTop, 0}, kHues[i], t));
  labels.push_back(beside(view, {0, kApex, 0}, {0, 0, 0}, "V = 0: black", t));
  labels.push_back(title("HSV hexcone", view.width, view.height, t));
  labels.push_back({"H: angle, S: from the axis, V: height", view.width / 2, t / 2, Label::Align::centre});
  return labels;
}

std::vector<Label> lab_labels(const Rect& r, double lightness, int width, int height, int t) {
  std::vector<Label> labels;
  const int below = r.y - t - 2;
  for (int tick = -100; tick <= 100; tick += 50) {
    const int x = r.x + int(std::lround((tick + kLabRange) / (2 * kLabRange) * r.width));
    const int y = r.y + int(std::lround((tick + kLabRange) / (2 * kLabRange) * r.height));
    labels.push_back({std::to_string(tick), x, below, Label::Align::centre});
    labels.push_back({std::to_string(tick), r.x - 4, y - t / 3, Label::Align::right});
  }
  labels.push_back({"a* →", r.x + r.width, below - t - 2, Label::Align::right});
  labels.push_back({"b* ↑", r.x - 4, r.y + r.height + 4, Label::Align::right});
  labels.push_back(
      title("CIE L*a*b* at L* = " + format_decimal(lightness, 2) + "; dark: outside sRGB", width, height, t));
  return labels;
}

std::vector<Label> swatch_labels(const Rect& r, const Hsv& hsv, int t) {
  const int step = t + t / 3;
  std::vector<Label> labels{{"HSV → RGB,", r.x + r.width + t, r.y + r.height - t},
                            {"the lecture's steps", r.x + r.width + t, r.y + r.height - t - step}};
  int y = r.y - step;
  for (const std::string& line : swatch_lines(hsv)) {
    labels.push_back({line, r.x, y});
    y -= step;
  }
  return labels;
}

std::vector<std::pair<std::string, double>> model_metrics(const ParamValues& p, const Image& image,
                                                          const std::vector<float>& depth, int text_px,
                                                          const std::function<bool(int, int)>& skip) {
  const std::string& model = p.text("model");
  if (model == "swatch") {
    const Rect r = swatch_rect(image.width, image.height);
    const int cx = r.x + r.width / 2, cy = r.y + r.height / 2;
    const HsvSteps s = hsv_steps({p.num("hue"), p.num("saturation"), p.num("value")});
    const Rgb8 bytes = to_bytes(s.rgb);
    if (!Rect{0, 0, image.width, image.height}.contains(cx, cy)) return {{"c", s.c}, {"x", s.x}, {"m", s.m}};
    const std::uint8_t* c = image.pixel(cx, image.height - 1 - cy);
    return {{"swatch_r", c[0]},
            {"swatch_g", c[1]},
            {"swatch_b", c[2]},
            {"expected_r", bytes.r},
            {"expected_g", bytes.g},
            {"expected_b", bytes.b},
            {"c", s.c},
            {"x", s.x},
            {"m", s.m}};
  }
  if (model == "lab_slice") {
    const LabCheck c = compare_lab_slice(image, p.num("lightness"), p.integer("cells"), text_px, skip);
    return {{"max_error_lsb", c.error.max},
            {"mean_error_lsb", c.error.mean()},
            {"compared_pixels", double(c.error.count)},
            {"gamut_fraction", c.gamut_fraction},
            {"in_gamut_pixels_not_drawn", double(c.in_gamut_not_drawn)},
            {"gamut_a_min", c.a_min},
            {"gamut_a_max", c.a_max},
            {"gamut_b_min", c.b_min},
            {"gamut_b_max", c.b_max}};
  }
  const OrbitView view{image.width, image.height, p.num("rot_x"), p.num("rot_y")};
  const ErrorSum sum = compare_solid(image, depth, model, view, skip);
  return {{"max_error_lsb", sum.max}, {"mean_error_lsb", sum.mean()}, {"compared_pixels", double(sum.count)}};
}

}  // namespace cglab::color
