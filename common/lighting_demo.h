// What the chapter 7 lighting demos share: the shading switch (fixed-function Gouraud or the
// per-pixel Phong shader, both reading the same glLight/glMaterial state), the specular term,
// the tessellation knob and its --bench sweep, spheres drawn with GL_RESCALE_NORMAL, and the
// --json metrics that compare the frame's spheres with the CPU reference.
#pragma once
#include <memory>
#include <vector>

#include "demo.h"
#include "lighting_check.h"
#include "lit_geometry.h"
#include "phong_shader.h"

namespace cglab {

// shading: gouraud (glLight per vertex, fixed function) | per_pixel (shaders/phong.*).
ParamSpec shading_param(const std::string& default_value);
// reflection: blinn ((h.N)^S, what GL computes) | phong (the lecture's (r.a)^S, per_pixel only).
ParamSpec reflection_param(const std::string& default_value);
// slices: the sphere's slices around (stacks = slices / 2), the wall's quads per side.
ParamSpec slices_param(int default_value);

lighting::SpecularTerm specular_term(const ParamValues& params);
// reflection=phong needs shading=per_pixel: fixed-function GL has only Blinn's term.
void validate_shading(const ParamValues& params);
// A depth buffer for the spheres, and GLSL (GL 2.0) for the per-pixel shader.
FramebufferNeeds lit_scene_needs(const ParamValues& params);

class Shading {
 public:
  // After the lights are set: the Phong shader for shading=per_pixel (loaded on first use; a
  // broken shader throws RuntimeError), fixed-function lighting otherwise.
  void begin(const ParamValues& params);
  void end();  // glUseProgram(0)

 private:
  std::unique_ptr<PhongShader> shader_;
};

// The meshes at the current tessellation, rebuilt only when the knob changes.
class MeshCache {
 public:
  const Mesh& sphere(int slices, double open_degrees = 0);  // stacks = slices / 2
  const Mesh& square(int cells);

 private:
  int sphere_slices_ = 0, square_cells_ = 0;
  double open_degrees_ = -1;
  Mesh sphere_, square_;
};

// A sphere at `centre` (eye coordinates, the modelview at identity) with `radius`. glScale shrinks
// the normals by the radius; GL_RESCALE_NORMAL makes them unit again for fixed-function lighting.
void draw_sphere(const Mesh& unit_sphere, const glm::dvec3& centre, double radius);

// The back wall: the view's rectangle at depth z, facing the eye, from a square_mesh.
void draw_wall(const Mesh& square, const OrthoView& view, double z);

// A small unlit disc where a positional light is: the light itself is invisible.
void draw_light_marker(const glm::dvec3& position);

// The sphere as the reference will check it: the GL lighting state right now.
SphereProbe probe_sphere(const glm::dvec3& centre, double radius, const ParamValues& params);

// reference_max_error_lsb and reference_rms_error_lsb of the frame's spheres (inner 90%).
Metrics reference_metrics(const Frame& frame, const OrthoView& view, const std::vector<SphereProbe>& spheres);

// --bench over slices 8..128: Gouraud against per-pixel shading of the same mesh (the same
// silhouette: the error is Gouraud's alone), and per-pixel shading with Blinn's and with Phong's
// term against its render at 256 slices (the silhouette's facets included).
void bench_tessellation(BenchRunner& runner);

}  // namespace cglab
