// Test scenes for the lighting checks: a LightingState handed to GL through glLight/glMaterial/
// glLightModel, and a flat grid with one vertex exactly at every pixel centre. Under the
// orthographic view each pixel then shows one vertex: Gouraud interpolation is exact there, so a
// fixed-function pixel is GL's per-vertex lighting result, and a per-pixel shader sees exactly the
// vertex's position and normal. Every pixel can be compared with the reference.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "backends/gl.h"
#include "core/image.h"
#include "geometry/mesh.h"
#include "lighting/probe.h"
#include "reference/lighting_model.h"

namespace cglab::testing {

inline void gl_vec4(GLenum light, GLenum name, const glm::dvec4& v) {
  const GLfloat f[4] = {GLfloat(v.x), GLfloat(v.y), GLfloat(v.z), GLfloat(v.w)};
  glLightfv(light, name, f);
}

inline void gl_material(GLenum face, const lighting::Material& m) {
  const auto set = [face](GLenum name, const glm::dvec4& v) {
    const GLfloat f[4] = {GLfloat(v.x), GLfloat(v.y), GLfloat(v.z), GLfloat(v.w)};
    glMaterialfv(face, name, f);
  };
  set(GL_AMBIENT, m.ambient);
  set(GL_DIFFUSE, m.diffuse);
  set(GL_SPECULAR, m.specular);
  set(GL_EMISSION, m.emission);
  glMaterialf(face, GL_SHININESS, GLfloat(m.shininess));
}

// Loads `state` into GL with the modelview matrix at identity, so positions are eye coordinates.
inline void apply_lighting_state(const lighting::LightingState& state) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const glm::dvec4& a = state.model.ambient;
  const GLfloat ambient[4] = {GLfloat(a.x), GLfloat(a.y), GLfloat(a.z), GLfloat(a.w)};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, state.model.local_viewer);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, state.model.two_side);
  gl_material(GL_FRONT, state.front);
  gl_material(GL_BACK, state.back);
  for (int i = 0; i < 8; ++i) {
    const lighting::Light& l = state.lights[i];
    const GLenum id = GLenum(GL_LIGHT0 + i);
    gl_vec4(id, GL_AMBIENT, l.ambient);
    gl_vec4(id, GL_DIFFUSE, l.diffuse);
    gl_vec4(id, GL_SPECULAR, l.specular);
    gl_vec4(id, GL_POSITION, l.position);
    const GLfloat direction[3] = {GLfloat(l.spot_direction.x), GLfloat(l.spot_direction.y),
                                  GLfloat(l.spot_direction.z)};
    glLightfv(id, GL_SPOT_DIRECTION, direction);
    glLightf(id, GL_SPOT_EXPONENT, GLfloat(l.spot_exponent));
    glLightf(id, GL_SPOT_CUTOFF, GLfloat(l.spot_cutoff));
    glLightf(id, GL_CONSTANT_ATTENUATION, GLfloat(l.constant_attenuation));
    glLightf(id, GL_LINEAR_ATTENUATION, GLfloat(l.linear_attenuation));
    glLightf(id, GL_QUADRATIC_ATTENUATION, GLfloat(l.quadratic_attenuation));
    if (l.enabled) {
      glEnable(id);
    } else {
      glDisable(id);
    }
  }
  glEnable(GL_LIGHTING);
}

// The grid's view: x and y in [-1,1], the surface in the plane z = kGridZ (in front of the eye).
constexpr double kGridZ = -2;
inline const OrthoView kGridView{-1, 1, -1, 1};

inline void set_grid_projection() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(kGridView.left, kGridView.right, kGridView.bottom, kGridView.top, 0.5, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

inline glm::dvec2 pixel_centre(int px, int py_from_bottom, int width, int height) {
  return {-1 + (px + 0.5) * 2 / width, -1 + (py_from_bottom + 0.5) * 2 / height};
}

using NormalField = std::function<glm::dvec3(const glm::dvec2&)>;
using ColourField = std::function<glm::dvec4(const glm::dvec2&)>;

// The grid: a vertex at every pixel centre plus one ring outside the viewport, normals (and
// colours, for GL_COLOR_MATERIAL) from the fields, triangles counter-clockwise (front faces).
// Positions are divided by `shrink`, for a modelview glScale(shrink) to restore them.
inline void draw_pixel_grid(int width, int height, const NormalField& normal, const ColourField& colour = nullptr,
                            double shrink = 1) {
  Mesh grid;
  for_each_cell_corner(-1, width, -1, height, [&](int i, int j) {
    const glm::dvec2 p = pixel_centre(i, j, width, height);
    const glm::dvec3 n = normal(p);
    grid.positions.insert(grid.positions.end(),
                          {GLfloat(p.x / shrink), GLfloat(p.y / shrink), GLfloat(kGridZ / shrink)});
    grid.normals.insert(grid.normals.end(), {GLfloat(n.x), GLfloat(n.y), GLfloat(n.z)});
    if (colour) {
      const glm::dvec4 c = colour(p);
      grid.colours.insert(grid.colours.end(), {GLfloat(c.r), GLfloat(c.g), GLfloat(c.b), GLfloat(c.a)});
    }
  });
  draw_mesh(grid);
}

struct GridError {
  int max_lsb = 0;
  int worst_x = 0, worst_y = 0;  // pixel, rows from the top
  bool any_nan_expected = false;
  std::string describe() const {
    return "max " + std::to_string(max_lsb) + " LSB at pixel (" + std::to_string(worst_x) + ", " +
           std::to_string(worst_y) + ")";
  }
};

// Every pixel of `frame` against the reference at its grid vertex, in 1/255 steps.
inline GridError compare_grid(const Image& frame, const lighting::LightingState& state, const NormalField& normal,
                              bool front_facing = true,
                              const std::function<lighting::LightingState(const glm::dvec2&)>& state_at = nullptr) {
  GridError error;
  for (int py = 0; py < frame.height; ++py) {
    for (int px = 0; px < frame.width; ++px) {
      const glm::dvec2 p = pixel_centre(px, frame.height - 1 - py, frame.width, frame.height);
      const lighting::LightingState& s = state_at ? state_at(p) : state;
      const glm::dvec4 expected = lighting::evaluate(s, {glm::dvec3(p, kGridZ), normal(p), front_facing});
      for (int c = 0; c < 3; ++c) {
        if (std::isnan(expected[c])) error.any_nan_expected = true;
        // Against the 8-bit value the reference rounds to: quantization is no error.
        const int difference = std::abs(int(frame.pixel(px, py)[c]) - int(std::lround(expected[c] * 255)));
        if (difference > error.max_lsb) {
          error.max_lsb = difference;
          error.worst_x = px;
          error.worst_y = py;
        }
      }
    }
  }
  return error;
}

// A field of normals that tilt like a sphere's towards the edges (unit length).
inline glm::dvec3 domed_normal(const glm::dvec2& p) { return glm::normalize(glm::dvec3(0.7 * p, 1)); }

// The tests' starting point: GL_LIGHT0 alone at `position`, a coloured specular material, S = 24.
inline lighting::LightingState one_light(const glm::dvec4& position,
                                         lighting::SpecularTerm term = lighting::SpecularTerm::blinn) {
  lighting::LightingState s;
  s.specular_term = term;
  s.lights[0].enabled = true;
  s.lights[0].position = position;
  s.front.specular = {0.9, 0.8, 0.7, 1};
  s.front.shininess = 24;
  return s;
}

// All eight lights on, positional and directional in turn, of different colours: their sum.
inline void enable_eight_lights(lighting::LightingState& s) {
  for (int i = 0; i < 8; ++i) {
    lighting::Light& l = s.lights[i];
    l.enabled = true;
    const double a = i * 0.785;
    l.position = i % 2 ? glm::dvec4(std::cos(a), std::sin(a), 1.5, 0) : glm::dvec4(std::cos(a), std::sin(a), -1.5, 1);
    l.diffuse = {0.12 * (1 + i % 3), 0.1 * (1 + (i + 1) % 3), 0.08 * (1 + (i + 2) % 3), 1};
    l.specular = {0.2, 0.15, 0.1, 1};
    l.ambient = {0.02, 0.02, 0.03, 1};
  }
}

// GL_COLOR_MATERIAL with glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE): `render` draws the
// grid with a colour per vertex; each pixel against the reference whose front ambient and diffuse
// colour is that vertex's glColor.
inline GridError color_material_error(const lighting::LightingState& s,
                                      const std::function<Image(const ColourField&)>& render) {
  const ColourField colour = [](const glm::dvec2& p) { return glm::dvec4(0.5 + 0.5 * p.x, 0.5 - 0.5 * p.y, 0.3, 1); };
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  const Image frame = render(colour);
  glDisable(GL_COLOR_MATERIAL);
  return compare_grid(frame, s, domed_normal, true, [&](const glm::dvec2& p) {
    lighting::LightingState tracked = s;
    tracked.front.ambient = tracked.front.diffuse = colour(p);
    return tracked;
  });
}

}  // namespace cglab::testing
