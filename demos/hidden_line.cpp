// hidden_line — lecture 6.3 "Stencil Buffer", slide "Hidden Line mit Stencil Buffer", and the
// exercise "Nennen und beschreiben Sie ein Verfahren für eine Hidden-Line-Darstellung eines
// Würfels. Welche Zeichen- und Verarbeitungsschritte sind nötig?"
//
// A hidden-line picture shows only the edges a solid cube would not hide. The faces are filled in
// the background colour so that they hide what lies behind them, and the outlines are drawn on
// top. But an outline lies at exactly the depth of its own filled face, and lines and polygons
// are interpolated differently: the depth test passes for some edge pixels and fails for others
// (method=naive, the slide's "Ohne Korrektur: Z-Fighting"). Two fixes:
//   method=stencil (the slide's "Mit Stencil Buffer", the Red Book's method), face by face:
//     1. draw the outline into the stencil buffer only (stencil = 1 on the outline),
//     2. fill the face in the background colour where stencil != 1, writing depth,
//     3. draw the outline in the line colour and set its stencil back to 0.
//     The outline is never depth-tested against its own face, only against the faces that are
//     really in front of it.
//   method=polygon_offset: glPolygonOffset(factor, units) pushes the filled faces back in depth,
//     so the outlines win the depth test against their own face.
// view=difference compares the chosen method with the stencil method pixel by pixel: red where
// an edge pixel is missing, yellow where one is extra, grey where both agree.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "app/demo.h"
#include "toolkit/readback.h"

namespace {

const float kCorners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
// Each face counter-clockwise seen from outside.
const int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
const float kLineColour[3] = {1.0f, 0.95f, 0.8f};
const float kBackground[3] = {0, 0, 0};  // the base clears to black

void face(int i) {
  glBegin(GL_QUADS);
  for (int corner : kFaces[i]) glVertex3fv(kCorners[corner]);
  glEnd();
}

void fill_face(int i) {
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  face(i);
}

void outline_face(int i) {
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  face(i);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void set_view(const cglab::ParamValues& p, double aspect) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.5, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -7);
  glRotatef(float(p.num("rot_x")), 1, 0, 0);
  glRotatef(float(p.num("rot_y")), 0, 1, 0);
}

// Ohne Korrektur: fill in the background colour, then the outlines at the same depth.
void draw_naive() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glColor3fv(kBackground);
  for (int i = 0; i < 6; ++i) fill_face(i);
  glColor3fv(kLineColour);
  for (int i = 0; i < 6; ++i) outline_face(i);
}

// Mit Stencil Buffer: the three steps per face.
void draw_stencil() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0x1);
  for (int i = 0; i < 6; ++i) {
    // 1. The outline into the stencil buffer only: stencil = 1 wherever the outline is, hidden or not.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0x1);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    outline_face(i);
    // 2. The face in the background colour where stencil != 1: it hides what is behind it.
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_NOTEQUAL, 1, 0x1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3fv(kBackground);
    fill_face(i);
    // 3. The outline in the line colour, depth-tested against the other faces only; stencil back to 0.
    glStencilFunc(GL_ALWAYS, 0, 0x1);
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
    glColor3fv(kLineColour);
    outline_face(i);
  }
  glDisable(GL_STENCIL_TEST);
  glStencilMask(~0u);
}

// The faces pushed back by factor * (depth slope) + units * (smallest depth step).
void draw_polygon_offset(float factor, float units) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(factor, units);
  glColor3fv(kBackground);
  for (int i = 0; i < 6; ++i) fill_face(i);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glColor3fv(kLineColour);
  for (int i = 0; i < 6; ++i) outline_face(i);
}

void draw_cube(const cglab::ParamValues& p, const std::string& method, double aspect) {
  set_view(p, aspect);
  glLineWidth(float(p.num("line_width")));
  if (method == "naive") draw_naive();
  if (method == "stencil") draw_stencil();
  if (method == "polygon_offset") draw_polygon_offset(float(p.num("offset_factor")), float(p.num("offset_units")));
  glDisable(GL_DEPTH_TEST);
  glLineWidth(1);
}

bool lit(const std::uint8_t* rgb) { return rgb[0] > 127 || rgb[1] > 127 || rgb[2] > 127; }

// The difference view's colours: both dark, both lit (grey), missing in the method (red), extra (yellow).
const std::uint8_t kAgreement[4][3] = {{0, 0, 0}, {110, 110, 110}, {255, 40, 40}, {255, 230, 0}};
enum Agreement { kBothDark, kBothLit, kMissing, kExtra };

Agreement compare_pixel(const std::uint8_t* method, const std::uint8_t* stencil) {
  if (lit(method) == lit(stencil)) return lit(method) ? kBothLit : kBothDark;
  return lit(stencil) ? kMissing : kExtra;
}

bool shows(const std::uint8_t* rgb, Agreement a) { return std::equal(rgb, rgb + 3, kAgreement[a]); }

class HiddenLine final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "hidden_line",
        .section = "6.3 Stencil Buffer: Hidden Line",
        .summary = "a hidden-line cube: outlines over background-coloured faces, z-fighting and two fixes",
        .variants = {{"naive",
                      "Ohne Korrektur: outlines at the depth of their own faces, z-fighting gaps in the edges",
                      {{"method", "naive"}}},
                     {"stencil",
                      "Mit Stencil Buffer: outline into stencil, fill where stencil != 1, outline again",
                      {}},
                     {"polygon_offset",
                      "glPolygonOffset(1, 1) pushes the faces back: the outlines win",
                      {{"method", "polygon_offset"}}},
                     {"difference",
                      "naive against stencil: red edge pixels lost to z-fighting, grey where both agree",
                      {{"method", "naive"}, {"view", "difference"}}}},
        .params = {
            ParamSpec::choice("method", "stencil", {{"naive", 0}, {"stencil", 1}, {"polygon_offset", 2}},
                              "how the outlines are kept from fighting with their own faces"),
            ParamSpec::choice("view", "image", {{"image", 0}, {"difference", 1}},
                              "the picture, or its difference from the stencil method"),
            ParamSpec::number("rot_x", 25, -180, 180, "rotation of the cube about the x axis (degrees)"),
            ParamSpec::number("rot_y", 35, -180, 180, "rotation of the cube about the y axis (degrees)"),
            ParamSpec::number("line_width", 1, 1, 8, "glLineWidth of the outlines (pixels)"),
            ParamSpec::number("offset_factor", 1, -4, 16, "glPolygonOffset factor (times the face's depth slope)"),
            ParamSpec::number("offset_units", 1, -16, 256, "glPolygonOffset units (times the smallest depth step)")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override {
    cglab::FramebufferNeeds n;
    n.depth_bits = 24;
    n.stencil_bits = 8;  // the method uses bit 0
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const double aspect = double(f.width) / f.height;
    if (p.text("view") == "image") {
      draw_cube(p, p.text("method"), aspect);
      return;
    }
    draw_cube(p, "stencil", aspect);
    const cglab::Image stencil = cglab::read_frame(f.width, f.height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    draw_cube(p, p.text("method"), aspect);
    cglab::Image picture = cglab::read_frame(f.width, f.height);
    for (size_t i = 0; i < picture.rgb.size(); i += 3)
      std::copy_n(kAgreement[compare_pixel(&picture.rgb[i], &stencil.rgb[i])], 3, &picture.rgb[i]);
    cglab::draw_frame(picture);
  }

  // Edge pixels of the picture and the box around them (which cube, seen how); in the difference
  // view the missing and extra ones.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::Image frame = cglab::read_frame(f.width, f.height);
    const std::vector<std::uint8_t>& rgb = frame.rgb;
    if (f.params.text("view") == "image") {
      double edge = 0;
      int left = f.width, right = -1, top = f.height, bottom = -1;
      for (int y = 0; y < f.height; ++y) {
        for (int x = 0; x < f.width; ++x) {
          if (!lit(frame.pixel(x, y))) continue;
          ++edge;
          left = std::min(left, x), right = std::max(right, x), top = std::min(top, y), bottom = std::max(bottom, y);
        }
      }
      return {{"edge_pixels", edge},
              {"outline_width_px", double(std::max(0, right - left + 1))},
              {"outline_height_px", double(std::max(0, bottom - top + 1))}};
    }
    double missing = 0, extra = 0;
    for (size_t i = 0; i < rgb.size(); i += 3) {
      missing += shows(&rgb[i], kMissing);
      extra += shows(&rgb[i], kExtra);
    }
    return {{"missing_edge_pixels", missing}, {"extra_edge_pixels", extra}};
  }

  // Each method's frame time and its error against the stencil method; then the polygon offset
  // factor: 0 leaves the fighting, too much lets hidden edges show through near the silhouette.
  void bench(cglab::BenchRunner& runner) override {
    const cglab::BenchSample reference = runner.measure({{"view", "image"}, {"method", "stencil"}});
    for (const char* method : {"naive", "stencil", "polygon_offset"}) {
      runner.row("method", method, runner.measure({{"view", "image"}, {"method", method}}), reference.image);
    }
    for (const char* factor : {"0", "0.5", "1", "2", "4", "16"}) {
      runner.row("offset_factor", factor,
                 runner.measure({{"view", "image"}, {"method", "polygon_offset"}, {"offset_factor", factor}}),
                 reference.image);
    }
  }
};

}  // namespace

CGLAB_DEMO(HiddenLine)
