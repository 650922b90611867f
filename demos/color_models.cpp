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
#include <ostream>
#include <string>

#include "app/demo.h"
#include "color/color_models.h"
#include "color/model_pictures.h"
#include "toolkit/labels.h"
#include "toolkit/readback.h"
#include "toolkit/view.h"

namespace {

namespace color = cglab::color;
using namespace cglab::color;  // the models' geometry and colours (color/model_pictures.h)

// The view's glOrtho and rotations, as OrbitView computes them.
void use(const OrbitView& view) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-view.aspect(), view.aspect(), -1, 1, -3, 3);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotated(view.rot_x, 1, 0, 0);
  glRotated(view.rot_y, 0, 1, 0);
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

void draw_lab_grid(const LabGrid& grid, const Rect& r) {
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
    labels_.begin(text_pixels(f.height), f.width);
    glClearColor(0.12f, 0.12f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);  // GL interpolates the vertex colours across each face
    if (model == "rgb_cube" || model == "cmy_cube") {
      const OrbitView view = orbit(f);
      use(view);
      glEnable(GL_DEPTH_TEST);
      draw_cube(model == "cmy_cube");
      glDisable(GL_DEPTH_TEST);
      if (p.on("labels")) draw_labels(cube_labels(view, model == "cmy_cube", labels_.pixels()));
    } else if (model == "hsv_hexcone") {
      const OrbitView view = orbit(f);
      use(view);
      glEnable(GL_DEPTH_TEST);
      draw_hexcone();
      glDisable(GL_DEPTH_TEST);
      if (p.on("labels")) draw_labels(hexcone_labels(view, labels_.pixels()));
    } else if (model == "lab_slice") {
      cglab::use_pixel_ortho(f.width, f.height);
      const Rect square = lab_square(f.width, f.height, labels_.pixels());
      draw_lab_grid(LabGrid(p.num("lightness"), p.integer("cells")), square);
      if (p.on("labels")) draw_labels(lab_labels(square, p.num("lightness"), f.width, f.height, labels_.pixels()));
    } else {
      cglab::use_pixel_ortho(f.width, f.height);
      const color::Hsv hsv{p.num("hue"), p.num("saturation"), p.num("value")};
      const color::Rgb8 bytes = color::to_bytes(color::hsv_to_rgb(hsv));
      const Rect r = swatch_rect(f.width, f.height);
      glColor3ub(GLubyte(bytes.r), GLubyte(bytes.g), GLubyte(bytes.b));  // exactly the printed bytes
      glRecti(r.x, r.y, r.x + r.width, r.y + r.height);
      if (p.on("labels")) draw_labels(swatch_labels(r, hsv, labels_.pixels()));
    }
  }

  // 3D models and the slice: every compared pixel against the model's colour at that point (the
  // pixel centre taken back through the depth buffer to model coordinates); pixels under a label
  // are left out. The swatch: its centre pixel.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    return model_metrics(f.params, cglab::read_frame(f.width, f.height), cglab::read_depth(f.width, f.height).values,
                         labels_.pixels(), [&](int x, int y) { return labels_.covers(x, y); });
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
  static OrbitView orbit(const cglab::Frame& f) {
    return {f.width, f.height, f.params.num("rot_x"), f.params.num("rot_y")};
  }

  // Draws the labels, each remembered so that the metrics leave its pixels out.
  void draw_labels(const std::vector<color::Label>& labels) {
    for (const color::Label& l : labels) {
      labels_.draw(l.text, l.x, l.y,
                   l.align == color::Label::Align::left     ? cglab::text::Align::left
                   : l.align == color::Label::Align::centre ? cglab::text::Align::centre
                                                            : cglab::text::Align::right);
    }
  }

  cglab::LabelSet labels_;  // the metrics leave the pixels under them out
};

}  // namespace

CGLAB_DEMO(ColorModels)
