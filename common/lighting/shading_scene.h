// The scene of demos/shading.cpp (lecture 7.4 "Schattierung") as data: where the object, the
// light and the panels are, the material, and the meshes and exact pictures the demo draws and
// measures against. The demo keeps the lesson: glShadeModel, glLight, glMaterial and the mesh.
//
// Contract:
// - The object's centre is at (0, 0, kObjectZ) in eye coordinates, in front of the eye at the
//   origin; each panel is a glOrtho of depths 1..20 whose unit square around the object fits the
//   shorter side (projection_matrix), the object placed by model_matrix: what draw() builds with
//   glTranslate/glRotate/glScale from pose() and the parameters rot_x, rot_y.
// - scene_light() is the light as draw() passes it to glLight with the modelview at identity;
//   lighting_state() is the GL lighting state draw() sets up (light, scene ambient kSceneAmbient,
//   the front material kDiffuse, kSpecular, shininess), built without GL.
// - Every lit pixel gets some ambient light, so a pixel that differs from kBackground (the base's
//   glClearColor) shows the mesh.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "backends/gl.h"
#include "core/params.h"
#include "geometry/exact_render.h"
#include "geometry/mesh.h"
#include "geometry/surface.h"
#include "reference/lighting_model.h"

namespace cglab::shading {

constexpr double kObjectZ = -5;
inline constexpr GLfloat kDiffuse[4] = {0.25f, 0.45f, 0.9f, 1};  // also ambient: every lit pixel >= 6 LSB per channel
inline constexpr GLfloat kSpecular[4] = {0.7f, 0.7f, 0.7f, 1};
inline constexpr GLfloat kSceneAmbient[4] = {0.1f, 0.1f, 0.1f, 1};
inline constexpr std::array<std::uint8_t, 3> kBackground{0, 0, 0};

// The parameters every function here reads: method, layout, view, surface, tessellation, crease,
// provoking, overlay, the light (light, light_x/y/z, light_angle, light_speed, spot_cutoff,
// spot_exponent), shininess, rot_x, rot_y and error_scale.
std::vector<ParamSpec> scene_params();

inline const std::vector<std::string> kMethods{"flat", "gouraud", "phong"};
inline const char* const kTitles[3] = {"Flat", "Gouraud", "Phong"};  // of kMethods
int method_index(const std::string& method);                         // in kMethods

// How each surface is placed: scale and the rotation that shows its shape.
struct Pose {
  double scale, rot_x, rot_y;
};
Pose pose(const std::string& surface);

// The object's modelview, for the reference.
glm::dmat4 model_matrix(const ParamValues& p);

// glOrtho of a panel: the unit square around the object fits the shorter side.
struct Ortho {
  double half_width, half_height;
};
Ortho panel_ortho(const Viewport& v);
glm::dmat4 projection_matrix(const Viewport& v);

// The light in eye coordinates: the offset (light_x, light_y, light_z) from the object's centre,
// turned about the vertical axis through it by light_angle + light_speed · time (the light orbits
// in front of the object); a spot is aimed at the centre.
struct SceneLight {
  glm::vec4 position;
  glm::vec3 spot_direction{0, 0, -1};
  float spot_cutoff = 180, spot_exponent = 0;
};
SceneLight scene_light(const ParamValues& p, double time);
lighting::LightingState lighting_state(const ParamValues& p, double time);

// One picture of the frame: a method at a tessellation in a viewport (method "exact": the reference).
struct Panel {
  Viewport viewport;
  std::string method;
  int tessellation;
  std::string overlay;  // the overlay parameter's choices
  std::string title;    // drawn in the band above it; empty for none
};

// The text size of a frame `height` pixels tall, and a line of it with its margins.
int font_pixels(int height);
int text_band(int height);

// The panels of the parameter `layout` in a width x height frame; titles sit in a band above each
// panel, outside its viewport. single: one picture above a band for its caption; methods: 2 x 2
// flat, gouraud / phong, exact; grid: rows of methods, columns of tessellation x 1, 2, 4; table:
// columns of methods, the mesh with its normals above the shaded mesh, the slide's text below.
std::vector<Panel> layout_panels(const ParamValues& p, int width, int height);
constexpr int kTableRows = 3;  // of the slide's table, each a heading and a line of entries

// What the demo draws and compares, built on first use and kept while the parameters stay.
class SceneCache {
 public:
  // The vertex arrays of a method: flat's unshared triangles with face normals, or the shared
  // vertices with normals averaged within the crease angle.
  const Mesh& arrays(const ParamValues& p, const std::string& method, int tessellation);
  // The analytic surface of the parameter `surface`, made again only when it changes.
  const Surface& surface(const ParamValues& p);
  // The frame being drawn: its size and animation time, for exact_frame.
  void set_frame(int width, int height, double time);
  // The exact picture of the frame, rendered into viewport v only, for these parameters.
  const ExactFrame& exact_frame(const ParamValues& p, const Viewport& v);

 private:
  int frame_width_ = 0, frame_height_ = 0;
  double time_ = 0;
  std::map<std::string, Mesh> meshes_;
  std::map<std::string, ExactFrame> exact_;
  std::unique_ptr<Surface> surface_;
};

}  // namespace cglab::shading
