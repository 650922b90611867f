// shading — lecture 7.4 "Schattierung": flat, Gouraud and Phong shading of the same polygon mesh
// under the same light and material, against the exact surface lit per pixel.
//  - flat:    glShadeModel(GL_FLAT); every triangle carries its face normal (the slide's cross
//             product); GL lights its vertices and fills the triangle with the colour of one of them,
//             the provoking vertex (glProvokingVertex: the last by default, or the first).
//  - gouraud: glShadeModel(GL_SMOOTH); vertex normals averaged over the adjacent faces within the
//             crease angle (Grenzwinkel); GL lights the vertices and interpolates their colours.
//  - phong:   the GLSL shader of shaders/ (lighting/phong_shader.h) on the same vertex normals: GL
//             interpolates the normal, the shader renormalises it and lights every pixel.
// The exact reference (geometry/exact_render.h) is the analytic surface lit per pixel with the same
// equation; layouts put the methods side by side (with the exact picture), methods against
// tessellations (the book's comparison figure), or the slide's comparison table; view=error shows the
// per-pixel difference from the exact picture as a heat map. The light can orbit the object
// (light_speed, degrees per second of --time): Gouraud's highlight flickers as it passes vertices.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>
#include <optional>

#include "app/demo.h"
#include "core/errors.h"
#include "geometry/exact_render.h"
#include "geometry/normals.h"
#include "lighting/phong_shader.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"

namespace {

using cglab::ParamSpec;
using cglab::ParamValues;

// The object's centre in eye coordinates, in front of the eye at the origin (glOrtho depths 1..20).
constexpr double kObjectZ = -5;
const GLfloat kDiffuse[4] = {0.25f, 0.45f, 0.9f, 1};  // also ambient: every lit pixel >= 6 LSB per channel
const GLfloat kSpecular[4] = {0.7f, 0.7f, 0.7f, 1};
const GLfloat kSceneAmbient[4] = {0.1f, 0.1f, 0.1f, 1};
const std::array<std::uint8_t, 3> kBackground{0, 0, 0};  // the base's glClearColor

const std::vector<std::string> kMethods{"flat", "gouraud", "phong"};

// The bench's sweep: 8 to 261120 triangles, about 1.5x more cells per step.
constexpr int kBenchTessellations[] = {4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512};
constexpr int kBenchRounds = 3;

// How each surface is placed: scale and the rotation that shows its shape.
struct Pose {
  double scale, rot_x, rot_y;
};
Pose pose(const std::string& surface) {
  if (surface == "torus") return {0.6, 60, 0};
  if (surface == "cube") return {0.5, 25, 35};
  if (surface == "saddle") return {0.62, -55, 25};
  return {0.8, 20, 0};
}

// The object's modelview: what draw() builds with glTranslate/glRotate/glScale, for the reference.
glm::dmat4 model_matrix(const ParamValues& p) {
  const Pose base = pose(p.text("surface"));
  glm::dmat4 m = glm::translate(glm::dmat4(1), glm::dvec3(0, 0, kObjectZ));
  m = glm::rotate(m, glm::radians(base.rot_x + p.num("rot_x")), glm::dvec3(1, 0, 0));
  m = glm::rotate(m, glm::radians(base.rot_y + p.num("rot_y")), glm::dvec3(0, 1, 0));
  return glm::scale(m, glm::dvec3(base.scale));
}

// glOrtho of a panel: the unit square around the object fits the shorter side.
struct Ortho {
  double half_width, half_height;
};
Ortho panel_ortho(const cglab::Viewport& v) {
  const double aspect = double(v.width) / v.height;
  return aspect >= 1 ? Ortho{aspect, 1} : Ortho{1, 1 / aspect};
}
glm::dmat4 projection_matrix(const cglab::Viewport& v) {
  const Ortho o = panel_ortho(v);
  return glm::ortho(-o.half_width, o.half_width, -o.half_height, o.half_height, 1.0, 20.0);
}

// The light as draw() passes it to glLight, in eye coordinates (the modelview at identity).
struct SceneLight {
  glm::vec4 position;
  glm::vec3 spot_direction{0, 0, -1};
  float spot_cutoff = 180, spot_exponent = 0;
};
SceneLight scene_light(const ParamValues& p, double time) {
  // The offset from the object's centre, turned about the vertical axis through it by
  // light_angle + light_speed * time: the light orbits in front of the object.
  const double angle = glm::radians(p.num("light_angle") + p.num("light_speed") * time);
  const double x = p.num("light_x"), z = p.num("light_z");
  const glm::dvec3 offset(x * std::cos(angle) + z * std::sin(angle), p.num("light_y"),
                          -x * std::sin(angle) + z * std::cos(angle));
  const glm::dvec3 centre(0, 0, kObjectZ);
  SceneLight light;
  if (p.text("light") == "directional") {
    light.position = glm::vec4(glm::vec3(offset), 0);
  } else {
    light.position = glm::vec4(glm::vec3(centre + offset), 1);
  }
  if (p.text("light") == "spot") {
    light.spot_direction = glm::vec3(-offset);  // at the centre
    light.spot_cutoff = float(p.num("spot_cutoff"));
    light.spot_exponent = float(p.num("spot_exponent"));
  }
  return light;
}

// The GL lighting state draw() sets up, built without GL for the bench's reference (a test checks
// it against what GL holds after draw()).
cglab::lighting::LightingState lighting_state(const ParamValues& p, double time) {
  cglab::lighting::LightingState s;
  const auto v4 = [](const GLfloat(&c)[4]) { return glm::dvec4(c[0], c[1], c[2], c[3]); };
  s.model.ambient = v4(kSceneAmbient);
  s.front.ambient = s.front.diffuse = v4(kDiffuse);
  s.front.specular = v4(kSpecular);
  s.front.shininess = float(p.num("shininess"));
  const SceneLight light = scene_light(p, time);
  s.lights[0].enabled = true;
  s.lights[0].position = glm::dvec4(light.position);
  s.lights[0].spot_direction = glm::dvec3(light.spot_direction);
  s.lights[0].spot_cutoff = light.spot_cutoff;
  s.lights[0].spot_exponent = light.spot_exponent;
  return s;
}

// One picture of the frame: a method at a tessellation in a viewport (method "exact": the reference).
struct Panel {
  cglab::Viewport viewport;
  std::string method;
  int tessellation;
  std::string overlay;  // the overlay parameter's choices
  std::string title;    // drawn in the band above it; empty for none
};

int font_pixels(int height) { return std::max(9, height / 26); }
// A line of text and its margins.
int text_band(int height) {
  return cglab::text::ascent(font_pixels(height)) + cglab::text::descent(font_pixels(height)) + 3;
}

const char* const kTitles[3] = {"Flat", "Gouraud", "Phong"};
// The slide's comparison table, row by row: its heading, then one entry per method.
constexpr int kTableRows = 3;
const char* const kTable[kTableRows][4] = {
    {"Verwendete Normale", "Flächennormale", "Vertexnormale", "interpoliert"},
    {"Beleuchtungsrechnung an", "einem Vertex", "allen Vertices", "jedem Pixel"},
    {"Farbe des Pixels", "konstant", "interpoliert", "je Pixel"},
};

// The panels of a layout. Titles sit in a band above each panel, outside its viewport.
std::vector<Panel> layout_panels(const ParamValues& p, int width, int height) {
  const std::string& layout = p.text("layout");
  const int tessellation = p.integer("tessellation");
  const std::string& overlay = p.text("overlay");
  const int band = text_band(height);
  if (layout == "methods") {  // 2 x 2: flat, gouraud / phong, exact
    std::vector<Panel> panels;
    const int w = width / 2, h = height / 2;
    const char* names[4] = {"flat", "gouraud", "phong", "exact"};
    const char* titles[4] = {"Flat", "Gouraud", "Phong", "exakt"};
    for (int i = 0; i < 4; ++i) {
      const int x = (i % 2) * w, y = (1 - i / 2) * h;
      panels.push_back({{x, y, w, h - band}, names[i], tessellation, overlay, titles[i]});
    }
    return panels;
  }
  if (layout == "grid") {  // rows: methods; columns: tessellation x 1, 2, 4
    std::vector<Panel> panels;
    const int w = width / 3, h = (height - band) / 3;
    for (int row = 0; row < 3; ++row) {
      for (int column = 0; column < 3; ++column) {
        const int y = (2 - row) * h;
        panels.push_back({{column * w, y, w, h}, kMethods[row], tessellation << column, overlay, ""});
      }
    }
    return panels;
  }
  if (layout == "table") {  // columns: methods; the mesh with its normals, then the shaded mesh
    std::vector<Panel> panels;
    const int w = width / 3, text_rows = kTableRows * 2 * band, h = (height - band - text_rows) / 2;
    for (int column = 0; column < 3; ++column) {
      panels.push_back({{column * w, text_rows + h, w, h}, kMethods[column], tessellation, "normals", kTitles[column]});
      panels.push_back({{column * w, text_rows, w, h}, kMethods[column], tessellation, "none", ""});
    }
    return panels;
  }
  // One picture above a band for its caption.
  return {{{0, band, width, height - band}, p.text("method"), tessellation, overlay, ""}};
}

// The exact picture as GL would store it: 8 bits, rounded.
cglab::Image rounded(const cglab::ExactFrame& exact) {
  cglab::Image image{exact.width(), exact.height(),
                     std::vector<std::uint8_t>(size_t(exact.width()) * exact.height() * 3)};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int k = 0; k < 3; ++k) {
        image.pixel(x, y)[k] = std::uint8_t(std::lround(std::clamp(exact.colour(x, y)[k], 0.0, 1.0) * 255));
      }
    }
  }
  return image;
}

// The viewport's pixels of `from` into `into` (both of the frame's size).
void paste(const cglab::Image& from, const cglab::Viewport& v, cglab::Image& into) {
  for (int y = into.height - v.y - v.height; y < into.height - v.y; ++y) {
    std::copy_n(from.pixel(v.x, y), 3 * v.width, into.pixel(v.x, y));
  }
}

// The error heat map: navy (0) - blue - green - yellow - red (>= scale LSB).
glm::dvec3 heat(double fraction) {
  static const glm::dvec3 stops[5] = {
      {0.05, 0.05, 0.35}, {0.1, 0.45, 0.95}, {0.2, 0.8, 0.3}, {1, 0.85, 0.1}, {1, 0.1, 0.1}};
  const double f = std::clamp(fraction, 0.0, 1.0) * 4;
  const int i = std::min(3, int(f));
  return glm::mix(stops[i], stops[i + 1], f - i);
}

std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// A point light close in front of a coarse sphere: the three vertices of a triangle are lit
// differently, so the provoking vertex shows.
const cglab::Settings kProvoking{{"method", "flat"},  {"tessellation", "8"}, {"overlay", "provoking"},
                                 {"light_x", "-0.3"}, {"light_y", "0.4"},    {"light_z", "1.6"}};

// The light orbiting at the height of the sphere's equator, whose 16 vertices lie 22.5 degrees
// apart: the highlight moves about half as fast as the light, from a vertex (t = 0) to between two
// (t = 3 s) and on towards the next.
const cglab::Settings kFlicker{{"layout", "methods"}, {"tessellation", "16"}, {"shininess", "90"},
                               {"rot_x", "-20"},      {"light_x", "0"},       {"light_y", "0"},
                               {"light_z", "2.4"},    {"light_speed", "7.5"}};

cglab::Settings with(cglab::Settings settings, const cglab::Settings& more) {
  settings.insert(settings.end(), more.begin(), more.end());
  return settings;
}

class Shading final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    return {
        .name = "shading",
        .section = "7.4 Schattierung",
        .summary = "flat, Gouraud and Phong shading of one mesh against the exact surface lit per pixel",
        .variants = variants(),
        .params = {
            ParamSpec::choice("method", "gouraud", {{"flat", 0}, {"gouraud", 1}, {"phong", 2}},
                              "flat: GL_FLAT, face normals; gouraud: GL_SMOOTH, vertex normals; phong: the GLSL "
                              "shader, normals interpolated and renormalised"),
            ParamSpec::choice("layout", "single", {{"single", 0}, {"methods", 1}, {"grid", 2}, {"table", 3}},
                              "single: one method; methods: flat, Gouraud, Phong and the exact picture; grid: "
                              "methods x tessellation, 2x, 4x; table: the slide's comparison table"),
            ParamSpec::choice("view", "shaded", {{"shaded", 0}, {"error", 1}},
                              "shaded: the frame; error: its per-pixel difference from the exact picture"),
            ParamSpec::choice("surface", "sphere", {{"sphere", 0}, {"torus", 1}, {"cube", 2}, {"saddle", 3}},
                              "the mesh: sphere, torus, cube, an open saddle surface"),
            ParamSpec::integral("tessellation", 16, cglab::kMinTessellation, 512,
                                "cells around (sphere, torus) or per side (cube, saddle)"),
            ParamSpec::number("crease", 60, 0, 180,
                              "Grenzwinkel: a vertex normal averages the faces within this angle (degrees)"),
            ParamSpec::choice("provoking", "last",
                              {{"last", GL_LAST_VERTEX_CONVENTION}, {"first", GL_FIRST_VERTEX_CONVENTION}},
                              "glProvokingVertex: the vertex whose colour a flat triangle gets"),
            ParamSpec::choice("overlay", "none",
                              {{"none", 0}, {"wireframe", 1}, {"provoking", 2}, {"normals", 3}, {"silhouette", 4}},
                              "wireframe; provoking: a dot in the corner GL lights a flat triangle at; normals: "
                              "where the lighting is evaluated and with which normal; silhouette: the exact outline"),
            ParamSpec::choice("light", "point", {{"directional", 0}, {"point", 1}, {"spot", 2}},
                              "GL_LIGHT0: directional (w = 0), point, or a spot aimed at the object's centre"),
            ParamSpec::number("light_x", -1.2, -5, 5, "the light's offset from the object's centre, x (eye)"),
            ParamSpec::number("light_y", 1.0, -5, 5, "offset y"),
            ParamSpec::number("light_z", 1.8, -3, 5, "offset z (towards the eye)"),
            ParamSpec::number("light_angle", 0, -360, 360,
                              "the offset turned about the vertical axis through the centre (degrees)"),
            ParamSpec::number("light_speed", 0, -360, 360, "degrees per second of --time the light orbits"),
            ParamSpec::number("spot_cutoff", 20, 1, 90, "spot: GL_SPOT_CUTOFF (degrees)"),
            ParamSpec::number("spot_exponent", 0, 0, 128, "spot: GL_SPOT_EXPONENT"),
            ParamSpec::number("shininess", 40, 0, 128, "GL_SHININESS, S of Blinn's (h.N)^S"),
            ParamSpec::number("rot_x", 0, -180, 180, "the object turned about x beyond its pose (degrees)"),
            ParamSpec::number("rot_y", 0, -180, 180, "turned about y (degrees)"),
            ParamSpec::number("error_scale", 16, 1, 255, "view=error: the LSB at the top of the colour bar")}};
  }

  cglab::FramebufferNeeds needs(const ParamValues&) const override {
    // A depth buffer for the mesh, GLSL for the Phong shader: every layout may show it, and a
    // window keeps its context when the method changes.
    return {.depth_bits = 24, .glsl = true};
  }

  void validate(const ParamValues& p) const override {
    if (p.text("layout") == "grid" && (p.integer("tessellation") << 2) > 512) {
      throw cglab::UsageError("layout=grid draws tessellation x 4: tessellation must be <= 128, got " +
                              p.text("tessellation"));
    }
    if (p.text("light") == "directional" && p.num("light_x") == 0 && p.num("light_y") == 0 && p.num("light_z") == 0) {
      throw cglab::UsageError("a directional light needs a direction: light_x, light_y, light_z are all 0");
    }
  }

  void init(const cglab::Frame&) override {
    provoking_vertex_ = glProvokingVertex ? glProvokingVertex : glProvokingVertexEXT;
  }

  void draw(const cglab::Frame& f) override {
    const ParamValues& p = f.params;
    frame_width_ = f.width;
    frame_height_ = f.height;
    time_ = f.time;
    layout_ = p.text("layout");
    panels_ = layout_panels(p, f.width, f.height);
    for (const Panel& panel : panels_) {
      if (panel.method == "exact") continue;
      glViewport(panel.viewport.x, panel.viewport.y, panel.viewport.width, panel.viewport.height);
      draw_mesh_panel(p, panel);
    }
    glViewport(0, 0, f.width, f.height);
    // The CPU's pictures go in by glDrawPixels: the exact one, and view=error's heat maps.
    errors_.clear();
    const bool error_view = p.text("view") == "error";
    if (error_view || layout_ == "methods") {
      const cglab::Image frame = cglab::read_frame(f.width, f.height);
      cglab::Image composed = frame;
      for (const Panel& panel : panels_) {
        if (panel.method == "exact") {
          put_exact(p, panel.viewport, composed);
        } else if (error_view) {
          errors_.push_back(error_of(p, frame, panel));
          put_heat_map(p, frame, panel.viewport, composed);
        }
      }
      cglab::draw_frame(composed);
    }
    draw_labels(p, f);
  }

  // Per panel (prefixed by method, and tessellation in the grid): the frame against the exact
  // picture, inside the silhouette and on it, and the triangles drawn. Panels with lines over
  // them are left out.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    if (f.params.text("view") == "error") return {};  // the frame is the heat map
    const cglab::Image frame = cglab::read_frame(f.width, f.height);
    cglab::Metrics m;
    for (const Panel& panel : panels_) {
      if (panel.method == "exact" || panel.overlay != "none") continue;
      const cglab::ExactError e = error_of(f.params, frame, panel);
      std::string prefix;
      if (layout_ == "grid") prefix = panel.method + "_" + std::to_string(panel.tessellation) + "_";
      if (layout_ == "methods" || layout_ == "table") prefix = panel.method + "_";
      const double triangles = double(arrays(f.params, panel.method, panel.tessellation).triangles());
      m.insert(m.end(), {{prefix + "rmse_lsb", e.inside.rms_lsb},
                         {prefix + "max_error_lsb", e.inside.max_lsb},
                         {prefix + "silhouette_rmse_lsb", e.silhouette.rms_lsb},
                         {prefix + "inside_pixels", double(e.inside.pixels)},
                         {prefix + "silhouette_pixels", double(e.silhouette.pixels)},
                         {prefix + "triangles", triangles}});
    }
    return m;
  }

  // Run time against error: every method at every tessellation of kBenchTessellations, the default
  // scene (the sphere under the point light, one picture), its triangles and vertices (flat's three
  // per triangle, the smooth methods' shared ones), each frame against the exact picture:
  // inside the silhouette (rmse_lsb, inside_max_error_lsb) and on it (silhouette_rmse_lsb,
  // silhouette_pixels). The fixed columns compare the whole picture, background included, with the
  // exact one rounded to 8 bits. The machine is shared: the three methods of a tessellation are
  // measured one after the other, so that a change of load hits them alike, in kBenchRounds rounds,
  // and a row keeps its fastest round's median (the one least disturbed by other processes).
  void bench(cglab::BenchRunner& runner) override {
    const cglab::DemoInfo demo = info();  // params refers to its specs
    cglab::Settings defaults;             // every parameter at its default, whatever the variant
    for (const ParamSpec& spec : demo.params) defaults.emplace_back(spec.name, spec.default_value);
    const auto settings = [&](const std::string& method, int tessellation) {
      return with(defaults, {{"method", method}, {"tessellation", std::to_string(tessellation)}});
    };
    std::map<std::pair<std::string, int>, cglab::BenchSample> fastest;
    for (int round = 0; round < kBenchRounds; ++round) {
      for (int tessellation : kBenchTessellations) {
        for (const std::string& method : kMethods) {
          cglab::BenchSample sample = runner.measure(settings(method, tessellation));
          auto [it, first] = fastest.try_emplace({method, tessellation}, sample);
          if (!first && sample.ms_per_frame < it->second.ms_per_frame) it->second.ms_per_frame = sample.ms_per_frame;
        }
      }
    }
    ParamValues params(demo.params);
    std::optional<cglab::ExactFrame> exact;
    cglab::Image exact_image;
    for (const std::string& method : kMethods) {  // rows grouped by method: one line each in the plot
      for (int tessellation : kBenchTessellations) {
        const cglab::BenchSample& sample = fastest.at({method, tessellation});
        for (const auto& [name, value] : settings(method, tessellation)) params.set(name, value);
        const Panel panel = layout_panels(params, sample.image.width, sample.image.height).front();
        if (!exact) {  // the same for every method and tessellation
          frame_width_ = sample.image.width;
          frame_height_ = sample.image.height;
          exact.emplace(frame_width_, frame_height_, glm::dvec3(0));
          exact->render(surface(params), projection_matrix(panel.viewport), model_matrix(params),
                        lighting_state(params, 0), panel.viewport);
          exact_image = rounded(*exact);
        }
        const cglab::ExactError e = cglab::exact_error(sample.image, *exact, panel.viewport, kBackground);
        cglab::Image reference = sample.image;  // the caption below the picture as drawn
        paste(exact_image, panel.viewport, reference);
        const cglab::Mesh& mesh = arrays(params, method, tessellation);
        runner.row(method, std::to_string(tessellation), sample, reference,
                   {{"tessellation", tessellation},
                    {"triangles", double(mesh.triangles())},
                    {"vertices", double(mesh.positions.size() / 3)},  // GL lights each once per frame
                    {"rmse_lsb", e.inside.rms_lsb},
                    {"inside_max_error_lsb", e.inside.max_lsb},
                    {"silhouette_rmse_lsb", e.silhouette.rms_lsb},
                    {"silhouette_pixels", double(e.silhouette.pixels)}});
      }
    }
  }

 private:
  static std::vector<cglab::Variant> variants() {
    return {
        {"flat", "glShadeModel(GL_FLAT): one colour per triangle, facets everywhere", {{"method", "flat"}}},
        {"gouraud", "glShadeModel(GL_SMOOTH): vertex colours interpolated; the highlight follows the mesh", {}},
        {"phong", "the Phong shader: the interpolated normal renormalised and lit per pixel", {{"method", "phong"}}},
        {"flat_fine",
         "flat at 64 cells: the facets shrink, the steps remain",
         {{"method", "flat"}, {"tessellation", "64"}}},
        {"gouraud_coarse", "Gouraud at 8 cells: the highlight turns into a star", {{"tessellation", "8"}}},
        {"phong_coarse",
         "Phong at 8 cells: a round highlight on a polygonal outline",
         {{"method", "phong"}, {"tessellation", "8"}}},
        {"methods", "flat, Gouraud, Phong and the exact surface lit per pixel, 16 cells", {{"layout", "methods"}}},
        {"comparison",
         "methods x tessellation 8, 16, 32: simpler shading needs a finer mesh",
         {{"layout", "grid"}, {"tessellation", "8"}}},
        {"table",
         "the slide's table: which normal, where the lighting is evaluated, the pixel colour",
         {{"layout", "table"}, {"tessellation", "6"}}},
        {"provoking_last", "flat, 8 cells, the light close: each triangle has the colour of its last vertex (dot)",
         kProvoking},
        {"provoking_first", "glProvokingVertex(GL_FIRST_VERTEX_CONVENTION): now the first vertex's colour",
         with(kProvoking, {{"provoking", "first"}})},
        {"error_flat", "|flat - exact| per pixel", {{"method", "flat"}, {"view", "error"}}},
        {"error_gouraud", "|Gouraud - exact| per pixel: the error sits between the vertices", {{"view", "error"}}},
        {"error_phong",
         "|Phong - exact| per pixel: only the outline's facets remain",
         {{"method", "phong"}, {"view", "error"}}},
        {"error_methods", "the three differences side by side, 16 cells", {{"layout", "methods"}, {"view", "error"}}},
        {"highlight_missed",
         "8 cells, S = 90, the highlight between vertices: Gouraud misses it",
         {{"layout", "methods"}, {"tessellation", "8"}, {"shininess", "90"}, {"light_angle", "12"}}},
        {"flicker_on_vertex", "the orbiting light (7.5 degrees/s) puts the highlight on a vertex: Gouraud flashes up",
         kFlicker},
        {"flicker_between", "3 s later the highlight lies between two vertices: Gouraud's is gone, Phong's stays",
         with(kFlicker, {{"light_angle", "22.5"}})},
        {"spot_ragged",
         "a spotlight's cone on 12 cells: Gouraud frays its edge, Phong keeps it round",
         {{"layout", "methods"},
          {"tessellation", "12"},
          {"light", "spot"},
          {"light_x", "0"},
          {"light_y", "0"},
          {"light_z", "2"},
          {"spot_cutoff", "18"}}},
        {"silhouette",
         "8 cells with the exact outline: the silhouette stays polygonal for every method",
         {{"layout", "methods"}, {"tessellation", "8"}, {"overlay", "silhouette"}}},
        {"torus", "the torus, Gouraud, 24 cells", {{"surface", "torus"}, {"tessellation", "24"}}},
        {"cube_crease", "the cube, crease 60: the edges stay sharp", {{"surface", "cube"}, {"tessellation", "4"}}},
        {"cube_no_crease",
         "crease 100: corners averaged over faces 90 degrees apart, the cube looks dented",
         {{"surface", "cube"}, {"tessellation", "4"}, {"crease", "100"}}},
        {"saddle", "the open saddle, Phong, 16 cells", {{"surface", "saddle"}, {"method", "phong"}}},
    };
  }

  // The vertex arrays of a method: flat's unshared triangles, or the shared smooth vertices.
  const cglab::Mesh& arrays(const ParamValues& p, const std::string& method, int tessellation) {
    const std::string key = p.text("surface") + "/" + std::to_string(tessellation) + "/" +
                            (method == "flat" ? "flat" : "smooth/" + p.text("crease"));
    auto it = meshes_.find(key);
    if (it == meshes_.end()) {
      if (meshes_.size() > 16) meshes_.clear();  // a window sweeping the knobs
      const cglab::IndexedMesh mesh = surface(p).tessellate(tessellation);
      it = meshes_.emplace(key, method == "flat" ? cglab::flat_mesh(mesh) : cglab::smooth_mesh(mesh, p.num("crease")))
               .first;
    }
    return it->second;
  }

  const cglab::Surface& surface(const ParamValues& p) {
    if (!surface_ || surface_->name() != p.text("surface")) surface_ = cglab::make_surface(p.text("surface"));
    return *surface_;
  }

  // The lesson: one mesh, one light, one material; the method decides the normals and where GL lights.
  void draw_mesh_panel(const ParamValues& p, const Panel& panel) {
    const Ortho o = panel_ortho(panel.viewport);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-o.half_width, o.half_width, -o.half_height, o.half_height, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();  // glLight positions are eye coordinates

    const SceneLight light = scene_light(p, time_);
    glLightfv(GL_LIGHT0, GL_POSITION, &light.position[0]);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &light.spot_direction[0]);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, light.spot_cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, light.spot_exponent);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, kSceneAmbient);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, kDiffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, kSpecular);
    glMaterialf(GL_FRONT, GL_SHININESS, GLfloat(p.num("shininess")));
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);

    const Pose base = pose(p.text("surface"));
    glTranslated(0, 0, kObjectZ);
    glRotated(base.rot_x + p.num("rot_x"), 1, 0, 0);
    glRotated(base.rot_y + p.num("rot_y"), 0, 1, 0);
    glScaled(base.scale, base.scale, base.scale);
    glEnable(GL_RESCALE_NORMAL);  // the uniform scale would shorten the normals

    const cglab::Mesh& mesh = arrays(p, panel.method, panel.tessellation);
    if (panel.method == "flat") {
      glShadeModel(GL_FLAT);  // the provoking vertex's colour fills the triangle
      set_provoking_vertex(GLenum(p.choice_value("provoking")));
    } else {
      glShadeModel(GL_SMOOTH);  // Gouraud: vertex colours interpolated
    }
    if (panel.method == "phong") phong().use(cglab::lighting::SpecularTerm::blinn);
    if (p.text("overlay") != "none") {
      glEnable(GL_POLYGON_OFFSET_FILL);  // the overlay's lines and dots lie on the surface
      glPolygonOffset(1, 1);
    }
    cglab::draw_mesh(mesh);
    glUseProgram(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glShadeModel(GL_SMOOTH);
    set_provoking_vertex(GL_LAST_VERTEX_CONVENTION);
    glDisable(GL_LIGHTING);
    glDisable(GL_RESCALE_NORMAL);

    draw_overlay(p, panel, mesh);
    glDisable(GL_DEPTH_TEST);
  }

  void set_provoking_vertex(GLenum convention) {
    if (provoking_vertex_) {
      provoking_vertex_(convention);
    } else if (convention != GL_LAST_VERTEX_CONVENTION) {
      throw cglab::RuntimeError(
          "provoking=first needs glProvokingVertex (GL 3.2, GL_ARB_provoking_vertex or GL_EXT_provoking_vertex), which "
          "this context lacks");
    }
  }

  cglab::PhongShader& phong() {
    if (!phong_) phong_ = std::make_unique<cglab::PhongShader>();  // a broken shader throws RuntimeError
    return *phong_;
  }

  // Lines and dots over the shaded mesh, in the object's coordinates (the modelview still set).
  void draw_overlay(const ParamValues& p, const Panel& panel, const cglab::Mesh& mesh) {
    const std::string& overlay = panel.overlay;
    if (overlay == "silhouette") return draw_exact_outline(p, panel);
    if (overlay == "none") return;
    glDepthFunc(GL_LEQUAL);
    glColor3f(0.85f, 0.85f, 0.85f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    cglab::draw_mesh(mesh);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    const auto vertex = [&](const cglab::Mesh& m, size_t corner) {
      const size_t v = m.indices.empty() ? corner : m.indices[corner];
      return glm::dvec3(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
    };
    const auto normal = [&](const cglab::Mesh& m, size_t corner) {
      const size_t v = m.indices.empty() ? corner : m.indices[corner];
      return glm::dvec3(m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]);
    };
    const bool first = p.text("provoking") == "first";
    if (overlay == "provoking") {
      // A dot a quarter of the way from the provoking corner to the centroid: that triangle's lit vertex.
      glPointSize(std::max(4.0f, panel.viewport.height / 64.0f));
      glColor3f(1, 0.85f, 0.2f);
      glBegin(GL_POINTS);
      for (size_t t = 0; t < mesh.triangles(); ++t) {
        const glm::dvec3 a = vertex(mesh, 3 * t), b = vertex(mesh, 3 * t + 1), c = vertex(mesh, 3 * t + 2);
        const glm::dvec3 corner = first ? a : c, dot = corner + 0.25 * ((a + b + c) / 3.0 - corner);
        glVertex3d(dot.x, dot.y, dot.z);
      }
      glEnd();
      glPointSize(1);
    }
    if (overlay == "normals") {
      // Where the method evaluates the lighting, and the normal it uses there.
      const double length = 0.25;
      glColor3f(1, 0.85f, 0.2f);
      glBegin(GL_LINES);
      const auto arrow = [&](const glm::dvec3& at, const glm::dvec3& n) {
        const glm::dvec3 tip = at + length * glm::normalize(n);
        glVertex3d(at.x, at.y, at.z);
        glVertex3d(tip.x, tip.y, tip.z);
      };
      for (size_t t = 0; t < mesh.triangles(); ++t) {
        const glm::dvec3 a = vertex(mesh, 3 * t), b = vertex(mesh, 3 * t + 1), c = vertex(mesh, 3 * t + 2);
        if (panel.method == "flat") {
          const glm::dvec3 corner = first ? a : c;
          arrow(corner + 0.25 * ((a + b + c) / 3.0 - corner), normal(mesh, 3 * t));
        } else if (panel.method == "gouraud") {
          for (int k = 0; k < 3; ++k) arrow(vertex(mesh, 3 * t + k), normal(mesh, 3 * t + k));
        } else {
          // Phong: at every pixel; drawn at a few points per triangle, the interpolated normal renormalised.
          for (const glm::dvec3 w : {glm::dvec3(1, 1, 1) / 3.0, glm::dvec3(4, 1, 1) / 6.0, glm::dvec3(1, 4, 1) / 6.0,
                                     glm::dvec3(1, 1, 4) / 6.0}) {
            arrow(w.x * a + w.y * b + w.z * c,
                  w.x * normal(mesh, 3 * t) + w.y * normal(mesh, 3 * t + 1) + w.z * normal(mesh, 3 * t + 2));
          }
        }
      }
      glEnd();
    }
    glDepthFunc(GL_LESS);
  }

  // The outline of the exact surface: covered pixels next to uncovered ones, drawn as pixel points.
  void draw_exact_outline(const ParamValues& p, const Panel& panel) {
    const cglab::ExactFrame& exact = exact_frame(p, panel.viewport);
    const cglab::Viewport& v = panel.viewport;
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, v.width, 0, v.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 0.9f, 0.2f);
    glBegin(GL_POINTS);
    for (int row = 0; row < v.height; ++row) {
      for (int column = 0; column < v.width; ++column) {
        const int x = v.x + column, y = exact.height() - 1 - (v.y + row);
        if (!exact.covered(x, y)) continue;
        const bool edge = column == 0 || row == 0 || column == v.width - 1 || row == v.height - 1 ||
                          !exact.covered(x - 1, y) || !exact.covered(x + 1, y) || !exact.covered(x, y - 1) ||
                          !exact.covered(x, y + 1);
        if (edge) glVertex2d(column + 0.5, row + 0.5);
      }
    }
    glEnd();
  }

  // The exact picture of the whole frame for these parameters and time, rendered once.
  const cglab::ExactFrame& exact_frame(const ParamValues& p, const cglab::Viewport& v) {
    std::string key = std::to_string(time_) + "/" + std::to_string(frame_width_) + "x" + std::to_string(frame_height_) +
                      "/" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.width) + "," +
                      std::to_string(v.height);
    for (const auto& [name, value] : p.all()) key += "/" + name + "=" + value;
    auto it = exact_.find(key);
    if (it == exact_.end()) {
      if (exact_.size() > 8) exact_.clear();
      cglab::ExactFrame frame(frame_width_, frame_height_, glm::dvec3(0));
      frame.render(surface(p), projection_matrix(v), model_matrix(p), lighting_state(p, time_), v);
      it = exact_.emplace(key, std::move(frame)).first;
    }
    return it->second;
  }

  // The exact picture into the viewport's pixels of `image`.
  void put_exact(const ParamValues& p, const cglab::Viewport& v, cglab::Image& image) {
    paste(rounded(exact_frame(p, v)), v, image);
  }

  // view=error: the viewport's pixels of `image` become the heat map of the frame's difference
  // from the exact picture; the background (neither covers the pixel) stays black.
  void put_heat_map(const ParamValues& p, const cglab::Image& frame, const cglab::Viewport& v, cglab::Image& image) {
    const cglab::ExactFrame& exact = exact_frame(p, v);
    const double scale = p.num("error_scale");
    for (int y = image.height - v.y - v.height; y < image.height - v.y; ++y) {
      for (int x = v.x; x < v.x + v.width; ++x) {
        const std::uint8_t* pixel = frame.pixel(x, y);
        if (!cglab::frame_covers(pixel, kBackground) && !exact.covered(x, y)) continue;
        const glm::dvec3 c = heat(cglab::pixel_error_lsb(pixel, exact.colour(x, y)) / scale);
        for (int k = 0; k < 3; ++k) image.pixel(x, y)[k] = std::uint8_t(std::lround(c[k] * 255));
      }
    }
  }

  cglab::ExactError error_of(const ParamValues& p, const cglab::Image& frame, const Panel& panel) {
    return cglab::exact_error(frame, exact_frame(p, panel.viewport), panel.viewport, kBackground);
  }

  // Titles, the table's text, the heat map's colour bar and numbers: whole pixels, over the frame.
  void draw_labels(const ParamValues& p, const cglab::Frame& f) {
    const int font = font_pixels(f.height), band = text_band(f.height);
    const cglab::text::Style title{
        .pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f, .align = cglab::text::Align::centre};
    const int baseline = cglab::text::descent(font) + 2;  // of a band's text
    const bool error_view = p.text("view") == "error";
    size_t error_index = 0;
    for (const Panel& panel : panels_) {
      const cglab::Viewport& v = panel.viewport;
      std::string text = panel.title;
      if (error_view && panel.method != "exact") {
        const cglab::ExactError& e = errors_[error_index++];
        if (layout_ == "single") {
          cglab::text::draw(std::string(kTitles[method_index(panel.method)]) + ": RMSE " + fixed(e.inside.rms_lsb, 1) +
                                " LSB, max " + fixed(e.inside.max_lsb, 0) + "; silhouette " +
                                fixed(e.silhouette.rms_lsb, 0),
                            4, baseline, {.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f});
        } else {
          text += (text.empty() ? "" : ": ") + std::string("RMSE ") + fixed(e.inside.rms_lsb, 1);
        }
      }
      if (!text.empty()) cglab::text::draw(text, v.x + v.width / 2, v.y + v.height + baseline, title);
    }
    if (layout_ == "single" && !error_view) {
      const Panel& panel = panels_.front();
      cglab::text::draw(std::string(kTitles[method_index(panel.method)]) + ", " +
                            std::to_string(arrays(p, panel.method, panel.tessellation).triangles()) + " triangles",
                        4, baseline, {.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f});
    }
    if (layout_ == "grid") {
      const int w = f.width / 3, h = (f.height - band) / 3;
      for (int column = 0; column < 3; ++column) {
        const int tessellation = p.integer("tessellation") << column;
        cglab::text::draw(std::to_string(arrays(p, "gouraud", tessellation).triangles()) + " triangles",
                          column * w + w / 2, 3 * h + baseline, title);
      }
      for (int row = 0; row < 3; ++row) {
        cglab::text::draw(kTitles[row], 3, (2 - row) * h + h - cglab::text::ascent(font) - 2,
                          {.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f});
      }
    }
    if (layout_ == "table") {
      const int w = f.width / 3;
      for (int row = 0; row < kTableRows; ++row) {
        const int heading = (2 * (kTableRows - row) - 1) * band, entries = heading - band;
        cglab::text::draw(kTable[row][0], f.width / 2, heading + baseline,
                          {.pixels = font, .r = 1, .g = 0.85f, .b = 0.3f, .align = cglab::text::Align::centre});
        for (int column = 0; column < 3; ++column) {
          cglab::text::draw(kTable[row][column + 1], column * w + w / 2, entries + baseline, title);
        }
      }
    }
    if (error_view) draw_colour_bar(p, f);
  }

  // The heat map's scale, 0 to error_scale LSB: a bar along the top of a single picture, along the
  // bottom of several (their titles are on top).
  void draw_colour_bar(const ParamValues& p, const cglab::Frame& f) {
    const int font = font_pixels(f.height), height = std::max(4, font / 2);
    const int y = layout_ == "single" ? f.height - cglab::text::ascent(font) - 4 : cglab::text::descent(font) + 2;
    const cglab::Viewport bar{f.width / 4, y, f.width / 2, height};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, f.width, 0, f.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 16; ++i) {
      const glm::dvec3 c = heat(i / 16.0);
      glColor3d(c.r, c.g, c.b);
      glVertex2d(bar.x + bar.width * i / 16.0, bar.y);
      glVertex2d(bar.x + bar.width * i / 16.0, bar.y + bar.height);
    }
    glEnd();
    const cglab::text::Style label{.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f, .align = cglab::text::Align::right};
    cglab::text::draw("0", bar.x - 3, bar.y, label);
    cglab::text::draw("≥ " + fixed(p.num("error_scale"), 0) + " LSB", bar.x + bar.width + 3, bar.y,
                      {.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f});
  }

  static int method_index(const std::string& method) {
    return int(std::find(kMethods.begin(), kMethods.end(), method) - kMethods.begin());
  }

  std::map<std::string, cglab::Mesh> meshes_;
  std::map<std::string, cglab::ExactFrame> exact_;
  std::unique_ptr<cglab::Surface> surface_;
  std::unique_ptr<cglab::PhongShader> phong_;
  PFNGLPROVOKINGVERTEXPROC provoking_vertex_ = nullptr;
  // The frame being drawn: its panels, and the error of each mesh panel for view=error.
  std::vector<Panel> panels_;
  std::vector<cglab::ExactError> errors_;
  std::string layout_;
  int frame_width_ = 0, frame_height_ = 0;
  double time_ = 0;
};

}  // namespace

CGLAB_DEMO(Shading)
