#include "lighting/shading_scene.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/normals.h"
#include "toolkit/text.h"

namespace cglab::shading {

std::vector<ParamSpec> scene_params() {
  return {ParamSpec::choice("method", "gouraud", {{"flat", 0}, {"gouraud", 1}, {"phong", 2}},
                            "flat: GL_FLAT, face normals; gouraud: GL_SMOOTH, vertex normals; phong: the GLSL "
                            "shader, normals interpolated and renormalised"),
          ParamSpec::choice("layout", "single", {{"single", 0}, {"methods", 1}, {"grid", 2}, {"table", 3}},
                            "single: one method; methods: flat, Gouraud, Phong and the exact picture; grid: "
                            "methods x tessellation, 2x, 4x; table: the slide's comparison table"),
          ParamSpec::choice("view", "shaded", {{"shaded", 0}, {"error", 1}},
                            "shaded: the frame; error: its per-pixel difference from the exact picture"),
          ParamSpec::choice("surface", "sphere", {{"sphere", 0}, {"torus", 1}, {"cube", 2}, {"saddle", 3}},
                            "the mesh: sphere, torus, cube, an open saddle surface"),
          ParamSpec::integral("tessellation", 16, kMinTessellation, 512,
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
          ParamSpec::number("error_scale", 16, 1, 255, "view=error: the LSB at the top of the colour bar")};
}

int method_index(const std::string& method) {
  return int(std::find(kMethods.begin(), kMethods.end(), method) - kMethods.begin());
}

Pose pose(const std::string& surface) {
  if (surface == "torus") return {0.6, 60, 0};
  if (surface == "cube") return {0.5, 25, 35};
  if (surface == "saddle") return {0.62, -55, 25};
  return {0.8, 20, 0};
}

glm::dmat4 model_matrix(const ParamValues& p) {
  const Pose base = pose(p.text("surface"));
  glm::dmat4 m = glm::translate(glm::dmat4(1), glm::dvec3(0, 0, kObjectZ));
  m = glm::rotate(m, glm::radians(base.rot_x + p.num("rot_x")), glm::dvec3(1, 0, 0));
  m = glm::rotate(m, glm::radians(base.rot_y + p.num("rot_y")), glm::dvec3(0, 1, 0));
  return glm::scale(m, glm::dvec3(base.scale));
}

Ortho panel_ortho(const Viewport& v) {
  const double aspect = double(v.width) / v.height;
  return aspect >= 1 ? Ortho{aspect, 1} : Ortho{1, 1 / aspect};
}

glm::dmat4 projection_matrix(const Viewport& v) {
  const Ortho o = panel_ortho(v);
  return glm::ortho(-o.half_width, o.half_width, -o.half_height, o.half_height, 1.0, 20.0);
}

SceneLight scene_light(const ParamValues& p, double time) {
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

lighting::LightingState lighting_state(const ParamValues& p, double time) {
  lighting::LightingState s;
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

int font_pixels(int height) { return std::max(9, height / 26); }

int text_band(int height) { return text::ascent(font_pixels(height)) + text::descent(font_pixels(height)) + 3; }

std::vector<Panel> layout_panels(const ParamValues& p, int width, int height) {
  const std::string& layout = p.text("layout");
  const int tessellation = p.integer("tessellation");
  const std::string& overlay = p.text("overlay");
  const int band = text_band(height);
  if (layout == "methods") {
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
  if (layout == "grid") {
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
  if (layout == "table") {
    std::vector<Panel> panels;
    const int w = width / 3, text_rows = kTableRows * 2 * band, h = (height - band - text_rows) / 2;
    for (int column = 0; column < 3; ++column) {
      panels.push_back({{column * w, text_rows + h, w, h}, kMethods[column], tessellation, "normals", kTitles[column]});
      panels.push_back({{column * w, text_rows, w, h}, kMethods[column], tessellation, "none", ""});
    }
    return panels;
  }
  return {{{0, band, width, height - band}, p.text("method"), tessellation, overlay, ""}};
}

const Mesh& SceneCache::arrays(const ParamValues& p, const std::string& method, int tessellation) {
  const std::string key = p.text("surface") + "/" + std::to_string(tessellation) + "/" +
                          (method == "flat" ? "flat" : "smooth/" + p.text("crease"));
  auto it = meshes_.find(key);
  if (it == meshes_.end()) {
    if (meshes_.size() > 16) meshes_.clear();  // a window sweeping the knobs
    const IndexedMesh mesh = surface(p).tessellate(tessellation);
    it = meshes_.emplace(key, method == "flat" ? flat_mesh(mesh) : smooth_mesh(mesh, p.num("crease"))).first;
  }
  return it->second;
}

const Surface& SceneCache::surface(const ParamValues& p) {
  if (!surface_ || surface_->name() != p.text("surface")) surface_ = make_surface(p.text("surface"));
  return *surface_;
}

void SceneCache::set_frame(int width, int height, double time) {
  frame_width_ = width;
  frame_height_ = height;
  time_ = time;
}

const ExactFrame& SceneCache::exact_frame(const ParamValues& p, const Viewport& v) {
  std::string key = std::to_string(time_) + "/" + std::to_string(frame_width_) + "x" + std::to_string(frame_height_) +
                    "/" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.width) + "," +
                    std::to_string(v.height);
  for (const auto& [name, value] : p.all()) key += "/" + name + "=" + value;
  auto it = exact_.find(key);
  if (it == exact_.end()) {
    if (exact_.size() > 8) exact_.clear();
    ExactFrame frame(frame_width_, frame_height_, glm::dvec3(0));
    frame.render(surface(p), projection_matrix(v), model_matrix(p), lighting_state(p, time_), v);
    it = exact_.emplace(key, std::move(frame)).first;
  }
  return it->second;
}

}  // namespace cglab::shading
