#include "lighting/lit_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "lighting/gl_state.h"
#include "toolkit/readback.h"
#include "toolkit/shapes.h"
#include "toolkit/text.h"

namespace cglab {

namespace {

ParamSpec shading_param(const std::string& default_value) {
  return ParamSpec::choice("shading", default_value, {{"gouraud", 0}, {"per_pixel", 1}},
                           "gouraud: fixed-function glLight per vertex; per_pixel: the GLSL Phong shader");
}

ParamSpec reflection_param(const std::string& default_value) {
  return ParamSpec::choice("reflection", default_value, {{"blinn", 0}, {"phong", 1}},
                           "specular term: blinn (h.N)^S as GL computes it, phong (r.a)^S (needs per_pixel)");
}

lighting::SpecularTerm specular_term(const ParamValues& params) {
  return params.text("reflection") == "phong" ? lighting::SpecularTerm::phong : lighting::SpecularTerm::blinn;
}

// glScale shrinks the normals by the radius; GL_RESCALE_NORMAL makes them unit again.
void draw_scaled_sphere(const Mesh& unit_sphere, const glm::dvec3& centre, double radius) {
  glPushMatrix();
  glTranslated(centre.x, centre.y, centre.z);
  glScaled(radius, radius, radius);
  glEnable(GL_RESCALE_NORMAL);
  draw_mesh(unit_sphere);
  glDisable(GL_RESCALE_NORMAL);
  glPopMatrix();
}

}  // namespace

ParamSpec slices_param(int default_value) {
  return ParamSpec::integral("slices", default_value, 4, 256,
                             "tessellation: sphere slices around (stacks = slices/2), wall quads per side");
}

std::vector<ParamSpec> with_lit_scene_params(std::vector<ParamSpec> own, const std::string& default_shading,
                                             int default_slices) {
  own.insert(own.end(), {shading_param(default_shading), reflection_param("blinn"), slices_param(default_slices)});
  return own;
}

void Shading::begin(const ParamValues& params) {
  if (params.text("shading") != "per_pixel") {
    glUseProgram(0);
    term_ = lighting::SpecularTerm::blinn;
    return;
  }
  use(specular_term(params));
}

void Shading::use(lighting::SpecularTerm term) {
  if (!shader_) shader_ = std::make_unique<PhongShader>();
  shader_->use(term);
  term_ = term;
}

void Shading::end() { glUseProgram(0); }

const Mesh& MeshCache::sphere(int slices, double open_degrees) {
  if (slices != sphere_slices_ || open_degrees != open_degrees_) {
    sphere_ = sphere_mesh(slices, std::max(2, slices / 2), open_degrees);
    sphere_slices_ = slices;
    open_degrees_ = open_degrees;
  }
  return sphere_;
}

const Mesh& MeshCache::square(int cells) {
  if (cells != square_cells_) {
    square_ = square_mesh(cells);
    square_cells_ = cells;
  }
  return square_;
}

void draw_light_marker(const glm::dvec3& position) {
  glDisable(GL_LIGHTING);
  glColor3f(1, 1, 0.7f);
  shapes::disc(position, 0.04, 16);
}

void LitScene::begin(const Frame& frame) {
  const double aspect = double(frame.width) / frame.height;
  view_ = {-aspect, aspect, -1, 1};
  width_ = frame.width;
  height_ = frame.height;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(view_.left, view_.right, view_.bottom, view_.top, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  spheres_.clear();
}

void LitScene::end() {
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
}

void LitScene::draw_sphere(const Mesh& unit_sphere, const glm::dvec3& centre, double radius) {
  draw_scaled_sphere(unit_sphere, centre, radius);
  remember(centre, radius, 0, {0, 1, 0});
}

void LitScene::draw_open_sphere(int slices, double open_degrees, double tilt_degrees, const glm::dvec3& centre,
                                double radius) {
  glPushMatrix();
  glTranslated(centre.x, centre.y, centre.z);
  glRotated(tilt_degrees, 1, 0, 0);
  glScaled(radius, radius, radius);
  glEnable(GL_RESCALE_NORMAL);
  draw_mesh(meshes.sphere(slices, open_degrees));
  glDisable(GL_RESCALE_NORMAL);
  glPopMatrix();
  const double tilt = tilt_degrees * std::numbers::pi / 180;
  remember(centre, radius, open_degrees, {0, std::cos(tilt), std::sin(tilt)});
}

void LitScene::remember(const glm::dvec3& centre, double radius, double open_degrees, const glm::dvec3& pole) {
  SphereProbe probe{centre, radius, lighting::read_lighting_state(), open_degrees, pole};
  probe.state.specular_term = shading.term();
  spheres_.push_back(probe);
}

void LitScene::label(std::string_view utf8, double x, double y, float box_alpha) const {
  const int pixels = std::max(10, std::min(width_, height_) / 20);
  const int px = int(std::lround((x - view_.left) / (view_.right - view_.left) * width_));
  int baseline = int(std::lround((y - view_.bottom) / (view_.top - view_.bottom) * height_)) - text::ascent(pixels);
  const text::Style style{
      .pixels = pixels, .r = 0.85f, .g = 0.85f, .b = 0.85f, .align = text::Align::centre, .box_alpha = box_alpha};
  for (size_t start = 0; start <= utf8.size();) {
    const size_t end = std::min(utf8.find('\n', start), utf8.size());
    text::draw(utf8.substr(start, end - start), px, baseline, style);
    baseline -= text::ascent(pixels) + text::descent(pixels) + pixels / 5;
    start = end + 1;
  }
}

void LitScene::draw_wall(int cells, const GLfloat (&colour)[4]) {
  const GLfloat black[4] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
  glMaterialfv(GL_FRONT, GL_SPECULAR, black);
  glPushMatrix();
  glTranslated((view_.left + view_.right) / 2, (view_.bottom + view_.top) / 2, kWallZ);
  glScaled((view_.right - view_.left) / 2, (view_.top - view_.bottom) / 2, 1);  // keeps the normal (0,0,1)
  draw_mesh(meshes.square(cells));
  glPopMatrix();
}

Metrics LitScene::reference_metrics(const Frame& frame) const {
  const ReferenceError e = sphere_reference_error(read_frame(frame.width, frame.height), view_, spheres_, 0.9);
  return {{"reference_max_error_lsb", e.max_lsb},
          {"reference_rms_error_lsb", e.rms_lsb},
          {"reference_pixels", double(e.pixels)},
          {"saturated_pixels", double(e.saturated_pixels)}};
}

}  // namespace cglab
