// What a chapter 7 lighting frame needs besides its lesson: the parameters, the view, the shading
// switch (fixed-function Gouraud or the per-pixel Phong shader, both reading the same
// glLight/glMaterial state), the tessellation knob, spheres drawn with GL_RESCALE_NORMAL, the matte
// back wall, the light marker, and the --json metrics that compare the frame's spheres with the CPU
// reference. The lights and materials of each lesson stay in the demo's draw(); LitDemo
// (lit_demo.h) is the base the demos derive from.
#pragma once
#include <memory>
#include <string_view>
#include <vector>

#include "app/demo.h"
#include "geometry/mesh.h"
#include "lighting/phong_shader.h"
#include "lighting/probe.h"

namespace cglab {

// slices: the sphere's slices around (stacks = slices / 2), the wall's quads per side.
ParamSpec slices_param(int default_value);
// `own`, then shading: gouraud (glLight per vertex, fixed function) | per_pixel (shaders/phong.*),
// reflection: blinn ((h.N)^S, what GL computes; the default) | phong (the lecture's (r.a)^S,
// per_pixel only), and slices.
std::vector<ParamSpec> with_lit_scene_params(std::vector<ParamSpec> own, const std::string& default_shading,
                                             int default_slices);

class Shading {
 public:
  // After the lights are set: the Phong shader for shading=per_pixel, fixed-function lighting
  // otherwise.
  void begin(const ParamValues& params);
  // The Phong shader with `term` (loaded on first use; a broken shader throws RuntimeError).
  void use(lighting::SpecularTerm term);
  void end();  // glUseProgram(0)
  // The specular term of what draws now: the shader's, or Blinn's for fixed-function GL.
  lighting::SpecularTerm term() const { return term_; }

 private:
  std::unique_ptr<PhongShader> shader_;
  lighting::SpecularTerm term_ = lighting::SpecularTerm::blinn;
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

// Where the demos place things in eye coordinates: the spheres' centres and the back wall.
constexpr double kSphereZ = -5, kWallZ = -6;

// What a lighting demo's frame needs besides its lesson: the view, the shading switch, the meshes,
// and the spheres drawn, which the --json metrics compare with the CPU reference.
class LitScene {
 public:
  // glOrtho over x in [-aspect, aspect], y in [-1, 1], depths 1 to 20; the modelview at identity,
  // so glLight positions are eye coordinates; the depth test on. Forgets the last frame's spheres.
  void begin(const Frame& frame);
  void end();  // lighting and the depth test off

  // A sphere at `centre` (eye coordinates, the modelview at identity) with `radius`, remembered
  // with the GL lighting state now and shading.term() for the metrics. glScale shrinks the normals
  // by the radius; GL_RESCALE_NORMAL makes them unit again for fixed-function lighting.
  void draw_sphere(const Mesh& unit_sphere, const glm::dvec3& centre, double radius);
  // The same, cut open (MeshCache::sphere with `open_degrees`: no cap within that angle of the +y
  // pole) and turned by `tilt_degrees` about the x axis (positive: the opening towards the eye).
  // Through the opening the inside shows its back faces; the metrics check them too.
  void draw_open_sphere(int slices, double open_degrees, double tilt_degrees, const glm::dvec3& centre, double radius);

  // The back wall: the view's rectangle at kWallZ, facing the eye, `cells` x `cells` quads; matte
  // (`colour` for GL_AMBIENT_AND_DIFFUSE, black GL_SPECULAR) so only the light's diffuse term shows.
  void draw_wall(int cells, const GLfloat (&colour)[4]);

  // A label in the picture (toolkit/text.h, whole pixels), centred on view x, the top of its
  // first line at view y; lines split at '\n'. The em size is 1/20 of the frame's shorter side (at least
  // 10 pixels). Place labels where no sphere is: the metrics read the pixels. `box_alpha` > 0
  // puts a black box of that opacity behind the text (readable on a lit wall).
  void label(std::string_view utf8, double x, double y, float box_alpha = 0) const;

  // Of the spheres drawn (inner 90%): reference_max_error_lsb, reference_rms_error_lsb and
  // reference_pixels (probe.h), and saturated_pixels, those with a channel at 255 (clipped to
  // white or to a full primary).
  Metrics reference_metrics(const Frame& frame) const;

  const OrthoView& view() const { return view_; }
  double aspect() const { return view_.right; }
  const std::vector<SphereProbe>& spheres() const { return spheres_; }

  Shading shading;
  MeshCache meshes;

 private:
  void remember(const glm::dvec3& centre, double radius, double open_degrees, const glm::dvec3& pole);

  OrthoView view_{-1, 1, -1, 1};
  int width_ = 1, height_ = 1;  // the frame's pixels
  std::vector<SphereProbe> spheres_;
};

// A small unlit disc where a positional light is: the light itself is invisible.
void draw_light_marker(const glm::dvec3& position);

}  // namespace cglab
