// reflection_color — lecture 7.1 "Wechselwirkung von Licht und Materie", exercise "Wie entsteht
// die Farbwahrnehmung eines Objekts bei Bestrahlung mit weißem Licht?": a material absorbs the
// share A(λ) of the light and reflects R(λ) = 1 − A(λ); sampled at red, green and blue the surface
// has three coefficients (R_r, R_g, R_b), and under light (L_r, L_g, L_b) it sends L_c·R_c back per
// channel. Under white light it appears in the colour of its coefficients; under coloured light
// only the channels the light contains can come back.
//
// Four spheres are lit by GL's fixed-function lighting: one directional light from the eye with
// GL_DIFFUSE = L, the material's GL_DIFFUSE = R, no ambient or specular term, so the pixel where
// the normal faces the light is L·R per channel. Under each sphere three bars, one per channel:
// the incoming light L_c is the bar's height, split into the reflected part L_c·R_c (the channel's
// colour) and the absorbed part L_c·A_c (dark); under white light each bar is A + R = 1.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "app/demo.h"
#include "color/color_models.h"
#include "color/picture.h"
#include "geometry/mesh.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"

namespace {

namespace color = cglab::color;
using cglab::color::Rect;
using cglab::color::text_pixels;
using cglab::text::Align;

std::string number_text(double v) { return color::format_decimal(v, 2); }

struct Surface {
  const char* name;
  std::array<double, 3> reflect;  // (R_r, R_g, R_b)
};

// Column i of four: the sphere on top, the three bars below, the name and coefficients under them.
struct Column {
  double cx, cy, radius;
  Rect bars;
};

Column column(int i, int count, int width, int height) {
  const int t = text_pixels(height);
  const double w = double(width) / count;
  const double radius = std::min(w * 0.38, height * 0.16);
  const double cy = height - 3.2 * t - radius;
  const int bar_top = int(cy - radius - 1.5 * t);
  const int bar_bottom = 3 * t + t / 2;
  const int bar_w = int(w * 0.7);
  return {w * (i + 0.5), cy, radius, {int(w * (i + 0.5)) - bar_w / 2, bar_bottom, bar_w, bar_top - bar_bottom}};
}

// Bar c of three inside the column's bar area.
Rect bar(const Rect& area, int c) {
  const int w = area.width / 3;
  return {area.x + c * w + 1, area.y, w - 2, area.height};
}

class ReflectionColor final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "reflection_color",
        .section = "7.1 Wechselwirkung von Licht und Materie: A(λ) + R(λ) = 1",
        .summary = "surfaces with reflection coefficients (R_r, R_g, R_b) under white and coloured light",
        .variants = {{"white_light",
                      "white light: every surface appears in the colour of its reflection coefficients; each bar "
                      "is A + R = 1",
                      {}},
                     {"red_light",
                      "red light: only red can come back; the green surface turns almost black (its 15% red)",
                      {{"light_r", "1"}, {"light_g", "0"}, {"light_b", "0"}}},
                     {"green_light",
                      "green light: the red surface turns almost black (its 10% green), yellow and white look green",
                      {{"light_r", "0"}, {"light_g", "1"}, {"light_b", "0"}}},
                     {"yellow_light",
                      "yellow light (red + green, no blue): the white surface looks yellow",
                      {{"light_r", "1"}, {"light_g", "0.9"}, {"light_b", "0"}}},
                     {"dim_white",
                      "half-bright white light: the same colours, every reflected part halved",
                      {{"light_r", "0.5"}, {"light_g", "0.5"}, {"light_b", "0.5"}}}},
        .params = {ParamSpec::number("light_r", 1, 0, 1, "light colour L, red"),
                   ParamSpec::number("light_g", 1, 0, 1, "light colour L, green"),
                   ParamSpec::number("light_b", 1, 0, 1, "light colour L, blue"),
                   ParamSpec::number("reflect_r", 0.8, 0, 1, "first surface: R_r"),
                   ParamSpec::number("reflect_g", 0.1, 0, 1, "first surface: R_g"),
                   ParamSpec::number("reflect_b", 0.1, 0, 1, "first surface: R_b"),
                   ParamSpec::integral("tessellation", 48, 8, 128, "sphere slices (stacks: half)"),
                   ParamSpec::toggle("labels", true, "names, coefficients and the light")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {.depth_bits = 24}; }

  static std::vector<Surface> surfaces(const cglab::ParamValues& p) {
    return {{"red", {p.num("reflect_r"), p.num("reflect_g"), p.num("reflect_b")}},
            {"green", {0.15, 0.7, 0.2}},
            {"yellow", {0.85, 0.8, 0.1}},
            {"white", {0.9, 0.9, 0.9}}};
  }
  static std::array<double, 3> light(const cglab::ParamValues& p) {
    return {p.num("light_r"), p.num("light_g"), p.num("light_b")};
  }

  void init(const cglab::Frame& f) override {
    sphere_ = cglab::sphere_mesh(f.params.integer("tessellation"), f.params.integer("tessellation") / 2);
    tessellation_ = f.params.integer("tessellation");
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    if (p.integer("tessellation") != tessellation_) init(f);
    const std::array<double, 3> l = light(p);
    const std::vector<Surface> s = surfaces(p);
    glClearColor(0.18f, 0.18f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    // One unit per pixel, z deep enough for the spheres.
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, f.width, 0, f.height, -f.width, f.width);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    // The light: directional, from the eye (+z), colour L; no ambient anywhere, no highlight.
    const GLfloat light_colour[4] = {GLfloat(l[0]), GLfloat(l[1]), GLfloat(l[2]), 1};
    const GLfloat from_eye[4] = {0, 0, 1, 0};
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, from_eye);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_colour);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_SPECULAR, none);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);  // the spheres are scaled to pixels
    glEnable(GL_DEPTH_TEST);
    for (size_t i = 0; i < s.size(); ++i) {
      const Column c = column(int(i), int(s.size()), f.width, f.height);
      // The material: reflects R_c of channel c; absorbs the rest, A_c = 1 − R_c.
      const GLfloat reflect[4] = {GLfloat(s[i].reflect[0]), GLfloat(s[i].reflect[1]), GLfloat(s[i].reflect[2]), 1};
      glMaterialfv(GL_FRONT, GL_DIFFUSE, reflect);
      glMaterialfv(GL_FRONT, GL_AMBIENT, none);
      glMaterialfv(GL_FRONT, GL_SPECULAR, none);
      glPushMatrix();
      glTranslated(c.cx, c.cy, 0);
      glScaled(c.radius, c.radius, c.radius);
      cglab::draw_mesh(sphere_);
      glPopMatrix();
    }
    glDisable(GL_DEPTH_TEST);  // the bars and labels are flat and unlit
    glDisable(GL_LIGHTING);

    // The bars: incoming L_c, split into reflected L_c·R_c (bright) and absorbed L_c·A_c (dark).
    for (size_t i = 0; i < s.size(); ++i) {
      const Rect area = column(int(i), int(s.size()), f.width, f.height).bars;
      for (int ch = 0; ch < 3; ++ch) {
        const Rect b = bar(area, ch);
        const double incoming = l[ch], reflected = l[ch] * s[i].reflect[ch];
        const int top = b.y + int(std::lround(incoming * b.height));
        const int split = b.y + int(std::lround(reflected * b.height));
        glColor3f(0.32f, 0.32f, 0.34f);  // the frame the bar would fill under full light
        glRecti(b.x, b.y, b.x + b.width, b.y + b.height);
        glColor3f(0.08f, 0.08f, 0.08f);  // absorbed
        glRecti(b.x, split, b.x + b.width, top);
        glColor3f(ch == 0, ch == 1, ch == 2);  // reflected
        glRecti(b.x, b.y, b.x + b.width, split);
      }
    }
    if (p.on("labels")) label(f, s, l);
  }

  // Per surface: the sphere's centre pixel (where the normal faces the light) against L·R, and
  // the bars' reflected heights against R·L.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const std::array<double, 3> l = light(p);
    const std::vector<Surface> s = surfaces(p);
    const cglab::Image image = cglab::read_frame(f.width, f.height);
    cglab::Metrics m;
    double worst_centre = 0, worst_bar = 0;
    for (size_t i = 0; i < s.size(); ++i) {
      const Column c = column(int(i), int(s.size()), f.width, f.height);
      if (c.cy < 0 || c.bars.y < 0 || c.bars.y + c.bars.height > f.height) continue;  // a frame too small
      const std::uint8_t* px = image.pixel(int(c.cx), f.height - 1 - int(c.cy));
      for (int ch = 0; ch < 3; ++ch) {
        const std::string key = std::string(s[i].name) + "_seen_" + "rgb"[ch];
        m.emplace_back(key, px[ch] / 255.0);
        worst_centre = std::max(worst_centre, std::abs(px[ch] - 255.0 * l[ch] * s[i].reflect[ch]));
        // The bar's reflected part: the rows of channel colour from its bottom.
        const Rect b = bar(c.bars, ch);
        int rows = 0;
        for (int y = b.y; y < b.y + b.height; ++y) {
          const std::uint8_t* q = image.pixel(b.x + b.width / 2, f.height - 1 - y);
          rows += q[ch] == 255 && q[(ch + 1) % 3] == 0 && q[(ch + 2) % 3] == 0;
        }
        worst_bar = std::max(worst_bar, std::abs(rows - l[ch] * s[i].reflect[ch] * b.height));
      }
    }
    m.insert(m.begin(), {{"centre_max_error_lsb", worst_centre}, {"bar_max_error_pixels", worst_bar}});
    return m;
  }

  // The spheres' slices: GL lights per vertex, so a coarser mesh is faster and further from the
  // finest one (128 slices), in the shading between the vertices and along the outline.
  void bench(cglab::BenchRunner& runner) override {
    const cglab::BenchSample reference = runner.measure({{"tessellation", "128"}, {"labels", "off"}});
    for (const char* slices : {"8", "12", "16", "24", "32", "48", "64", "96", "128"}) {
      runner.row("tessellation", slices, runner.measure({{"tessellation", slices}, {"labels", "off"}}),
                 reference.image);
    }
  }

 private:
  void label(const cglab::Frame& f, const std::vector<Surface>& s, const std::array<double, 3>& l) {
    const int t = text_pixels(f.height);
    const std::string light_text =
        "light L = (" + number_text(l[0]) + ", " + number_text(l[1]) + ", " + number_text(l[2]) + ")";
    const int w = cglab::text::width(light_text, t);
    const int x = (f.width - w - t - t / 2) / 2, y = f.height - t - t / 3;
    glColor3d(l[0], l[1], l[2]);
    glRecti(x, y - t / 5, x + t, y + t - t / 5);  // a swatch of the light, as the spheres get it
    cglab::text::draw(light_text, x + t + t / 2, y, {.pixels = t});
    for (size_t i = 0; i < s.size(); ++i) {
      const Column c = column(int(i), int(s.size()), f.width, f.height);
      const int cx = int(std::lround(c.cx));
      cglab::text::draw(s[i].name, cx, c.bars.y - t - t / 4, {.pixels = t, .align = Align::centre});
      const std::string r =
          number_text(s[i].reflect[0]) + " " + number_text(s[i].reflect[1]) + " " + number_text(s[i].reflect[2]);
      cglab::text::draw(r, cx, c.bars.y - 2 * t - t / 2, {.pixels = std::max(9, t - 2), .align = Align::centre});
    }
    cglab::text::draw("bars r g b: light = reflected R + absorbed A", f.width / 2, bars_top(f) + t / 3,
                      {.pixels = std::max(9, t - 2), .align = Align::centre});
  }
  static int bars_top(const cglab::Frame& f) {
    const Rect b = column(0, 4, f.width, f.height).bars;
    return b.y + b.height;
  }

  cglab::Mesh sphere_;
  int tessellation_ = 0;
};

}  // namespace

CGLAB_DEMO(ReflectionColor)
