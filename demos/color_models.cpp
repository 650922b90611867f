// color_models — lecture 7.1 "Farbmodelle": the RGB cube (additive, black at the origin), the CMY
// cube (subtractive, C = 1 - R: the same cube seen from its white corner), the HSV hexcone (hue H
// the angle, saturation S the distance from the axis, value V the height) and a slice of CIE L*a*b*
// at one lightness L*, with the part outside sRGB left dark. The cubes and the hexcone are drawn
// with one glColor per vertex: GL's interpolation inside each face is exactly the model (the
// colour is affine on every face of the cube and on every triangle of the hexcone), which the
// metrics check pixel by pixel against color/color_models.h. The L*a*b* slice is not affine in
// sRGB: it is a grid of `cells`² quads, and the metrics report what the per-vertex interpolation
// costs against the exact colour at each pixel (`--bench` sweeps the grid).
//
// The swatch view works the slide's example H = 60°, S = 1, V = 0.5 through the lecture's steps,
// and `--convert MODEL=a,b,c[,d]` prints any colour in every model (the same code).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "app/demo.h"
#include "color/color_models.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

namespace color = cglab::color;

struct Vec3 {
  double x, y, z;
};

// The 3D models' view: glOrtho over x in [-aspect, aspect], y and z in [-1, 1]·(1, 3), the model
// turned by rot_x about x after rot_y about y. The same transform on the CPU places the labels
// and takes pixels back to model coordinates.
struct OrbitView {
  int width, height;
  double rot_x, rot_y;  // degrees
  double aspect() const { return double(width) / height; }

  void use() const {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-aspect(), aspect(), -1, 1, -3, 3);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotated(rot_x, 1, 0, 0);
    glRotated(rot_y, 0, 1, 0);
  }
  Vec3 eye_of(Vec3 m) const {
    const double cy = std::cos(rot_y * std::numbers::pi / 180), sy = std::sin(rot_y * std::numbers::pi / 180);
    const double cx = std::cos(rot_x * std::numbers::pi / 180), sx = std::sin(rot_x * std::numbers::pi / 180);
    const Vec3 a{cy * m.x + sy * m.z, m.y, -sy * m.x + cy * m.z};
    return {a.x, cx * a.y - sx * a.z, sx * a.y + cx * a.z};
  }
  Vec3 model_of(Vec3 e) const {
    const double cy = std::cos(rot_y * std::numbers::pi / 180), sy = std::sin(rot_y * std::numbers::pi / 180);
    const double cx = std::cos(rot_x * std::numbers::pi / 180), sx = std::sin(rot_x * std::numbers::pi / 180);
    const Vec3 a{e.x, cx * e.y + sx * e.z, -sx * e.y + cx * e.z};
    return {cy * a.x - sy * a.z, a.y, sy * a.x + cy * a.z};
  }
  // Window pixels (y up) and window depth 0..1.
  Vec3 window_of(Vec3 m) const {
    const Vec3 e = eye_of(m);
    return {(e.x / aspect() + 1) / 2 * width, (e.y + 1) / 2 * height, (-e.z / 3 + 1) / 2};
  }
  Vec3 model_at(double wx, double wy, double depth) const {
    return model_of({(2 * wx / width - 1) * aspect(), 2 * wy / height - 1, -3 * (2 * depth - 1)});
  }
  bool faces_eye(Vec3 normal) const { return eye_of(normal).z > 1e-9; }
};

// The cube around the origin, kCubeSide wide; corner k has coordinates (k & 1, k >> 1 & 1, k >> 2 & 1).
constexpr double kCubeSide = 0.85;
Vec3 corner_coordinates(int k) { return {double(k & 1), double(k >> 1 & 1), double(k >> 2 & 1)}; }
constexpr int kCubeFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};

// RGB cube: position (r, g, b) - 0.5 has colour (r, g, b). CMY cube: position (c, m, y) - 0.5 has
// colour (1 - c, 1 - m, 1 - y), the lecture's duality.
color::Rgb cube_colour(bool cmy, Vec3 c) {
  if (cmy) return color::cmy_to_rgb({c.x, c.y, c.z});
  return {c.x, c.y, c.z};
}

void draw_cube(bool cmy) {
  glBegin(GL_QUADS);
  for (const auto& face : kCubeFaces) {
    for (int k : face) {
      const Vec3 c = corner_coordinates(k);
      const color::Rgb rgb = cube_colour(cmy, c);
      glColor3d(rgb.r, rgb.g, rgb.b);
      glVertex3d(kCubeSide * (c.x - 0.5), kCubeSide * (c.y - 0.5), kCubeSide * (c.z - 0.5));
    }
  }
  glEnd();
}

// The hexcone: apex (black, V = 0) at y = kApex, the hexagon V = 1 at y = kTop with radius kRadius;
// corner i has hue 60°·i, counter-clockwise seen from above.
constexpr double kApex = -0.55, kTop = 0.5, kRadius = 0.62;

Vec3 hexagon_corner(int i) {
  const double h = 60.0 * i * std::numbers::pi / 180;
  return {kRadius * std::cos(h), kTop, -kRadius * std::sin(h)};
}

void draw_hexcone() {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 6; ++i) {
    const Vec3 a = hexagon_corner(i), b = hexagon_corner(i + 1);
    const color::Rgb ca = color::hsv_to_rgb({60.0 * i, 1, 1}), cb = color::hsv_to_rgb({60.0 * ((i + 1) % 6), 1, 1});
    // Top: white centre (S = 0) to the pure hues (S = 1).
    glColor3d(1, 1, 1);
    glVertex3d(0, kTop, 0);
    glColor3d(ca.r, ca.g, ca.b);
    glVertex3d(a.x, a.y, a.z);
    glColor3d(cb.r, cb.g, cb.b);
    glVertex3d(b.x, b.y, b.z);
    // Side: from the hue at V = 1 down to black at the apex.
    glColor3d(cb.r, cb.g, cb.b);
    glVertex3d(b.x, b.y, b.z);
    glColor3d(ca.r, ca.g, ca.b);
    glVertex3d(a.x, a.y, a.z);
    glColor3d(0, 0, 0);
    glVertex3d(0, kApex, 0);
  }
  glEnd();
}

// The HSV colour of a point of the solid hexcone: V from the height, then H and S from where the
// point lies in the hexagon of that height (S = 1 on its rim).
color::Rgb hexcone_colour(Vec3 p) {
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
  return color::hsv_to_rgb({60.0 * (sector + t), s, v});
}

// The L*a*b* slice: a* to the right, b* up, each over [-kLabRange, kLabRange].
constexpr double kLabRange = 110;

struct PixelRect {
  int x, y, width, height;  // window pixels, y up
  bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

// The slice's square: the largest that leaves room for the title above and the axis labels.
PixelRect lab_square(int width, int height, int text_px) {
  const int margin = 3 * text_px;
  const int side = std::max(8, std::min(width - 2 * margin, height - 3 * margin - text_px));
  return {(width - side) / 2, margin, side, side};
}

double lab_axis(double fraction) { return -kLabRange + 2 * kLabRange * fraction; }

// Grid vertex (i, j) of `cells`, and whether each cell is drawn: all four corners inside sRGB.
struct LabGrid {
  int cells;
  std::vector<color::Rgb> vertex;  // (cells+1)² colours, row by row from the bottom
  std::vector<bool> inside;        // (cells+1)² in-gamut flags
  LabGrid(double lightness, int cells_) : cells(cells_) {
    for (int j = 0; j <= cells; ++j) {
      for (int i = 0; i <= cells; ++i) {
        const color::Rgb c = color::lab_to_rgb({lightness, lab_axis(double(i) / cells), lab_axis(double(j) / cells)});
        vertex.push_back(c);
        inside.push_back(color::in_gamut(c));
      }
    }
  }
  bool cell_drawn(int i, int j) const {
    auto at = [&](int a, int b) { return inside[size_t(b) * (cells + 1) + a]; };
    return at(i, j) && at(i + 1, j) && at(i + 1, j + 1) && at(i, j + 1);
  }
};

void draw_lab_grid(const LabGrid& grid, const PixelRect& r) {
  glBegin(GL_QUADS);
  for (int j = 0; j < grid.cells; ++j) {
    for (int i = 0; i < grid.cells; ++i) {
      if (!grid.cell_drawn(i, j)) continue;
      for (const auto& [a, b] : {std::pair{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}) {
        const color::Rgb& c = grid.vertex[size_t(b) * (grid.cells + 1) + a];
        glColor3d(std::clamp(c.r, 0.0, 1.0), std::clamp(c.g, 0.0, 1.0), std::clamp(c.b, 0.0, 1.0));
        glVertex2d(r.x + double(a) * r.width / grid.cells, r.y + double(b) * r.height / grid.cells);
      }
    }
  }
  glEnd();
}

// The slide's example (or any H, S, V) worked through the lecture's steps, with the calculator's lines.
std::vector<std::string> swatch_lines(const color::Hsv& hsv) {
  const color::HsvSteps s = color::hsv_steps(hsv);
  auto n = [](double v) { return color::format_decimal(v, 4); };
  const color::AllModels all = color::all_models(s.rgb);
  return {"H = " + n(hsv.h) + "°, S = " + n(hsv.s) + ", V = " + n(hsv.v),
          "C = V·S = " + n(s.c),
          "X = C·(1 − |(H/60°) mod 2 − 1|) = " + n(s.x),
          "m = V − C = " + n(s.m),
          "(R′, G′, B′) = (" + n(s.primed.r) + ", " + n(s.primed.g) + ", " + n(s.primed.b) + ")",
          "(R, G, B)·255 = (" + n(s.rgb.r * 255) + ", " + n(s.rgb.g * 255) + ", " + n(s.rgb.b * 255) + ")",
          "rounded, halves up: " + color::format_rgb(all.bytes),
          color::format_cmyk(all.cmyk),
          color::format_hsv(all.hsv),
          color::format_lab(all.lab)};
}

int text_pixels(int height) { return std::clamp(height / 22, 10, 28); }

// Top left, the worked steps below it.
PixelRect swatch_rect(int width, int height) {
  const int side = std::min(width, height) / 4, margin = text_pixels(height);
  return {margin, height - margin - side, side, side};
}

class ColorModels final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "color_models",
        .section = "7.1 Farbmodelle: RGB, CMY(K), HSV",
        .summary =
            "the RGB and CMY cubes and the HSV hexcone with per-vertex colours, a CIE L*a*b* slice, "
            "the slide's HSV example; --convert prints a colour in every model",
        .variants = {{"rgb_cube", "the RGB cube: additive mixing, black at the origin, white opposite", {}},
                     {"cmy_cube",
                      "the CMY cube: C = 1 − R, M = 1 − G, Y = 1 − B; white at the origin, black opposite",
                      {{"model", "cmy_cube"}}},
                     {"hsv_hexcone",
                      "the HSV hexcone: H the angle (0° red, 120° green, 240° blue), S the distance "
                      "from the axis, V the height",
                      {{"model", "hsv_hexcone"}, {"rot_x", "35"}, {"rot_y", "0"}}},
                     {"lab_slice",
                      "CIE L*a*b* at L* = 50: a* from green to red, b* from blue to yellow; dark where "
                      "sRGB has no such colour",
                      {{"model", "lab_slice"}}},
                     {"lab_slice_light",
                      "CIE L*a*b* at L* = 85: at this lightness sRGB reaches far towards yellow (b* > 0) "
                      "and hardly towards blue",
                      {{"model", "lab_slice"}, {"lightness", "85"}}},
                     {"hsv_example",
                      "the slide's example H = 60°, S = 1, V = 0.5 step by step: (127.5, 127.5, 0) "
                      "rounded to (128, 128, 0)",
                      {{"model", "swatch"}}}},
        .params = {
            ParamSpec::choice("model", "rgb_cube",
                              {{"rgb_cube", 0}, {"cmy_cube", 1}, {"hsv_hexcone", 2}, {"lab_slice", 3}, {"swatch", 4}},
                              "which model to draw"),
            ParamSpec::number("rot_x", 25, -90, 90, "tilt of the cube or hexcone about x, degrees"),
            ParamSpec::number("rot_y", -35, -180, 180, "turn of the cube or hexcone about y, degrees"),
            ParamSpec::number("lightness", 50, 0, 100, "L* of the L*a*b* slice"),
            ParamSpec::integral("cells", 128, 4, 512, "L*a*b* slice: grid cells per side (per-vertex colours)"),
            ParamSpec::number("hue", 60, 0, 360, "swatch: H in degrees"),
            ParamSpec::number("saturation", 1, 0, 1, "swatch: S"), ParamSpec::number("value", 0.5, 0, 1, "swatch: V"),
            ParamSpec::toggle("labels", true, "corner names, axes and titles")}};
  }

  // The cubes and the hexcone need the depth test; the flat views ask for it too, so that the
  // window (which keeps the buffers it was created with) switches between all views live.
  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {.depth_bits = 24}; }

  std::vector<cglab::DemoCommand> commands() const override {
    return {{"--convert", "MODEL=a,b,c[,d]",
             "print a colour in every model and exit: rgb=R,G,B (0-255), cmyk=c,m,y,k (0-1), hsv=H,S,V (H in "
             "degrees, S and V 0-1), lab=L,a,b (CIE L*a*b*, D65, within sRGB)",
             [](const std::string& value, std::ostream& out) {
               out << color::format_all(color::parse_conversion(value));
             }}};
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const std::string& model = p.text("model");
    labels_.clear();
    text_px_ = text_pixels(f.height);
    frame_width_ = f.width;
    glClearColor(0.12f, 0.12f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);  // GL interpolates the vertex colours across each face
    if (model == "rgb_cube" || model == "cmy_cube") {
      const OrbitView view = orbit(f);
      view.use();
      glEnable(GL_DEPTH_TEST);
      draw_cube(model == "cmy_cube");
      glDisable(GL_DEPTH_TEST);
      if (p.on("labels")) label_cube(view, model == "cmy_cube");
    } else if (model == "hsv_hexcone") {
      const OrbitView view = orbit(f);
      view.use();
      glEnable(GL_DEPTH_TEST);
      draw_hexcone();
      glDisable(GL_DEPTH_TEST);
      if (p.on("labels")) label_hexcone(view);
    } else if (model == "lab_slice") {
      cglab::use_pixel_ortho(f.width, f.height);
      const PixelRect square = lab_square(f.width, f.height, text_px_);
      draw_lab_grid(LabGrid(p.num("lightness"), p.integer("cells")), square);
      if (p.on("labels")) label_lab(square, p.num("lightness"), f.width, f.height);
    } else {
      cglab::use_pixel_ortho(f.width, f.height);
      const color::Hsv hsv{p.num("hue"), p.num("saturation"), p.num("value")};
      const color::Rgb8 bytes = color::to_bytes(color::hsv_to_rgb(hsv));
      const PixelRect r = swatch_rect(f.width, f.height);
      glColor3ub(GLubyte(bytes.r), GLubyte(bytes.g), GLubyte(bytes.b));  // exactly the printed bytes
      glRecti(r.x, r.y, r.x + r.width, r.y + r.height);
      if (p.on("labels")) label_swatch(r, hsv);
    }
  }

  // 3D models and the slice: every compared pixel against the model's colour at that point (the
  // pixel centre taken back through the depth buffer to model coordinates); pixels under a label
  // are left out. The swatch: its centre pixel.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const std::string& model = p.text("model");
    const cglab::Image image = cglab::read_frame(f.width, f.height);
    auto rgb_at = [&](int x, int y) { return image.pixel(x, f.height - 1 - y); };  // y up
    const PixelRect frame{0, 0, f.width, f.height};
    ErrorSum sum;
    if (model == "swatch") {
      const PixelRect r = swatch_rect(f.width, f.height);
      const int cx = r.x + r.width / 2, cy = r.y + r.height / 2;
      const color::HsvSteps s = color::hsv_steps({p.num("hue"), p.num("saturation"), p.num("value")});
      const color::Rgb8 bytes = color::to_bytes(s.rgb);
      if (!frame.contains(cx, cy)) return {{"c", s.c}, {"x", s.x}, {"m", s.m}};  // a frame too small for the swatch
      const std::uint8_t* c = rgb_at(cx, cy);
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
      const PixelRect square = lab_square(f.width, f.height, text_px_);
      const LabGrid grid(p.num("lightness"), p.integer("cells"));
      long in_gamut = 0, undrawn = 0;
      double a_min = 1e9, a_max = -1e9, b_min = 1e9, b_max = -1e9;  // the gamut's extent in the slice
      for (int y = square.y; y < square.y + square.height; ++y) {
        for (int x = square.x; x < square.x + square.width; ++x) {
          const double u = (x + 0.5 - square.x) / square.width, v = (y + 0.5 - square.y) / square.height;
          const color::Rgb exact = color::lab_to_rgb({p.num("lightness"), lab_axis(u), lab_axis(v)});
          if (!color::in_gamut(exact) || !frame.contains(x, y)) continue;
          ++in_gamut;
          a_min = std::min(a_min, lab_axis(u)), a_max = std::max(a_max, lab_axis(u));
          b_min = std::min(b_min, lab_axis(v)), b_max = std::max(b_max, lab_axis(v));
          if (!grid.cell_drawn(std::min(int(u * grid.cells), grid.cells - 1),
                               std::min(int(v * grid.cells), grid.cells - 1))) {
            ++undrawn;
          } else if (!under_label(x, y)) {
            sum.add(rgb_at(x, y), color::to_bytes(exact));
          }
        }
      }
      return {{"max_error_lsb", sum.max},
              {"mean_error_lsb", sum.mean()},
              {"compared_pixels", double(sum.count)},
              {"gamut_fraction", double(in_gamut) / (double(square.width) * square.height)},
              {"in_gamut_pixels_not_drawn", double(undrawn)},
              {"gamut_a_min", a_min},
              {"gamut_a_max", a_max},
              {"gamut_b_min", b_min},
              {"gamut_b_max", b_max}};
    }
    const cglab::BufferValues<float> depth = cglab::read_depth(f.width, f.height);
    const OrbitView view = orbit(f);
    for (int y = 0; y < f.height; ++y) {
      for (int x = 0; x < f.width; ++x) {
        const double d = depth.at(x, y);
        if (d >= 1 || under_label(x, y)) continue;
        const Vec3 m = view.model_at(x + 0.5, y + 0.5, d);
        const color::Rgb expected =
            model == "hsv_hexcone" ? hexcone_colour(m)
                                   : cube_colour(model == "cmy_cube",
                                                 {m.x / kCubeSide + 0.5, m.y / kCubeSide + 0.5, m.z / kCubeSide + 0.5});
        sum.add(rgb_at(x, y), color::to_bytes(expected));
      }
    }
    return {{"max_error_lsb", sum.max}, {"mean_error_lsb", sum.mean()}, {"compared_pixels", double(sum.count)}};
  }

  // The L*a*b* grid: coarser grids are faster and further from the exact colour.
  void bench(cglab::BenchRunner& runner) override {
    const cglab::BenchSample reference = runner.measure({{"model", "lab_slice"}, {"cells", "512"}, {"labels", "off"}});
    for (const char* cells : {"4", "8", "16", "32", "64", "128", "256", "512"}) {
      runner.row("cells", cells, runner.measure({{"model", "lab_slice"}, {"cells", cells}, {"labels", "off"}}),
                 reference.image);
    }
  }

 private:
  struct ErrorSum {
    double max = 0, total = 0;
    long count = 0;
    void add(const std::uint8_t* got, const color::Rgb8& want) {
      for (const auto& [g, w] : {std::pair{got[0], want.r}, {got[1], want.g}, {got[2], want.b}}) {
        const double e = std::abs(int(g) - w);
        max = std::max(max, e);
        total += e;
      }
      ++count;
    }
    double mean() const { return count ? total / (3.0 * count) : 0; }
  };

  static OrbitView orbit(const cglab::Frame& f) {
    return {f.width, f.height, f.params.num("rot_x"), f.params.num("rot_y")};
  }

  // Draws a label, moved inside the frame where it would stick out, and remembers its box, so
  // that the metrics leave its pixels out.
  void label(const std::string& text, int x, int y, cglab::text::Align align = cglab::text::Align::left) {
    const int w = cglab::text::width(text, text_px_);
    int left = align == cglab::text::Align::left ? x : align == cglab::text::Align::right ? x - w : x - w / 2;
    left = std::clamp(left, 2, std::max(2, frame_width_ - 2 - w));
    labels_.push_back({left - 2, y - cglab::text::descent(text_px_) - 2, w + 4,
                       cglab::text::ascent(text_px_) + cglab::text::descent(text_px_) + 4});
    cglab::text::draw(text, left, y, {.pixels = text_px_, .box_alpha = 0.55f});
  }
  bool under_label(int x, int y) const {
    return std::any_of(labels_.begin(), labels_.end(), [&](const PixelRect& r) { return r.contains(x, y); });
  }
  void title(const std::string& text, int width, int height) {
    label(text, width / 2, height - text_px_ - text_px_ / 3, cglab::text::Align::centre);
  }

  // A label beside a model point, pushed outwards from the projected centre.
  void label_point(const OrbitView& view, Vec3 at, Vec3 centre, const std::string& text) {
    const Vec3 w = view.window_of(at), c = view.window_of(centre);
    const double dx = w.x - c.x, dy = w.y - c.y, length = std::max(1e-9, std::hypot(dx, dy));
    const int x = int(std::lround(w.x + dx / length * text_px_ * 0.6));
    const int y = int(std::lround(w.y + dy / length * text_px_ * 0.8 - text_px_ / 3.0));
    const cglab::text::Align align = dx > length * 0.3    ? cglab::text::Align::left
                                     : dx < -length * 0.3 ? cglab::text::Align::right
                                                          : cglab::text::Align::centre;
    label(text, x, y, align);
  }

  void label_cube(const OrbitView& view, bool cmy) {
    static const char* kRgbNames[8] = {"black", "red", "green", "yellow", "blue", "magenta", "cyan", "white"};
    static const char* kCmyNames[8] = {"white", "cyan", "magenta", "blue", "yellow", "green", "red", "black"};
    for (int k = 0; k < 8; ++k) {
      const Vec3 c = corner_coordinates(k);
      const bool visible = view.faces_eye({c.x * 2 - 1, 0, 0}) || view.faces_eye({0, c.y * 2 - 1, 0}) ||
                           view.faces_eye({0, 0, c.z * 2 - 1});
      if (!visible) continue;
      const std::string coords =
          "(" + std::to_string(int(c.x)) + "," + std::to_string(int(c.y)) + "," + std::to_string(int(c.z)) + ")";
      label_point(view, {kCubeSide * (c.x - 0.5), kCubeSide * (c.y - 0.5), kCubeSide * (c.z - 0.5)}, {0, 0, 0},
                  (cmy ? kCmyNames : kRgbNames)[k] + (" " + coords));
    }
    title(cmy ? "CMY cube: (C, M, Y) = 1 − (R, G, B)" : "RGB cube (R, G, B): additive mixing", view.width, view.height);
  }

  void label_hexcone(const OrbitView& view) {
    static const char* kHues[6] = {"0° red", "60° yellow", "120° green", "180° cyan", "240° blue", "300° magenta"};
    for (int i = 0; i < 6; ++i) label_point(view, hexagon_corner(i), {0, kTop, 0}, kHues[i]);
    label_point(view, {0, kApex, 0}, {0, 0, 0}, "V = 0: black");
    title("HSV hexcone", view.width, view.height);
    label("H: angle, S: from the axis, V: height", view.width / 2, text_px_ / 2, cglab::text::Align::centre);
  }

  void label_lab(const PixelRect& r, double lightness, int width, int height) {
    const int below = r.y - text_px_ - 2;
    for (int tick = -100; tick <= 100; tick += 50) {
      const int x = r.x + int(std::lround((tick + kLabRange) / (2 * kLabRange) * r.width));
      const int y = r.y + int(std::lround((tick + kLabRange) / (2 * kLabRange) * r.height));
      label(std::to_string(tick), x, below, cglab::text::Align::centre);
      label(std::to_string(tick), r.x - 4, y - text_px_ / 3, cglab::text::Align::right);
    }
    label("a* →", r.x + r.width, below - text_px_ - 2, cglab::text::Align::right);
    label("b* ↑", r.x - 4, r.y + r.height + 4, cglab::text::Align::right);
    title("CIE L*a*b* at L* = " + color::format_decimal(lightness, 2) + "; dark: outside sRGB", width, height);
  }

  void label_swatch(const PixelRect& r, const color::Hsv& hsv) {
    const int step = text_px_ + text_px_ / 3;
    label("HSV → RGB,", r.x + r.width + text_px_, r.y + r.height - text_px_);
    label("the lecture's steps", r.x + r.width + text_px_, r.y + r.height - text_px_ - step);
    int y = r.y - step;
    for (const std::string& line : swatch_lines(hsv)) {
      label(line, r.x, y);
      y -= step;
    }
  }

  std::vector<PixelRect> labels_;
  int text_px_ = 12, frame_width_ = 0;
};

}  // namespace

CGLAB_DEMO(ColorModels)
