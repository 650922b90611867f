// A CPU evaluation of the lighting equation, independent of GL, to check real GL pixels against:
// lecture 7.2 "Beleuchtungsmodelle", 7.3 "Lichtquellen" and "Beleuchtung in OpenGL".
//
// evaluate() is the fixed-function equation of the GL 2.1 specification (section 2.14.1):
//
//   colour = e_cm + a_cm * a_cs
//          + sum over enabled lights i of  att_i * spot_i * ( a_cm * a_cli
//                                                           + max(n.l, 0) * d_cm * d_cli
//                                                           + f_i * max(n.h, 0)^S * s_cm * s_cli )
//
// with l the unit vector from the point to the light, h = (l + e) / |l + e| (Blinn's halfway
// vector; e = (0,0,1), or the unit vector to the eye at the origin with a local viewer),
// f_i = 1 where n.l > 0 and 0 elsewhere, and the result clamped to [0,1] per channel; alpha is the
// material's diffuse alpha. SpecularTerm::phong swaps in the lecture's (r.a)^S, r = 2(l.N)N - l:
// the per-pixel shader offers both, fixed-function GL only Blinn's.
//
// Everything is in eye coordinates, as GL stores light positions (transformed by the modelview
// matrix at the time of glLight). The arithmetic is double precision.
//
// Degenerate input, defined so that no result is ever NaN (GL leaves several of these undefined):
// - A zero vector normalizes to the zero vector (a zero normal gives no diffuse and no specular
//   light; a light exactly on the surface, |VP| = 0, likewise). Vectors are scaled by their largest
//   component before normalizing, so huge (1e30) and tiny (1e-30) coordinates keep their direction.
// - 0^0 = 1 (spot exponent 0 at the cone's edge, shininess 0 where n.h = 0), as Mesa computes it.
// - Attenuation 1 / (kc + kl d + kq d^2) for positional lights only (w != 0); a zero denominator
//   (kc = 0 and the light on the surface, or all three 0) counts as 1e-30, so the light saturates.
// - Spot: (-l.s)^t where -l.s >= cos(cutoff), 0 outside the cone, 1 for cutoff 180 (no spot);
//   cutoff 0 lights the axis only, cutoff 90 the hemisphere including its rim (cos 90 = 0
//   exactly). It applies to directional lights too (the specification does not exclude them;
//   Mesa agrees). A positional light is at P/w.
// - Shininess and spot exponent are used as given; GL itself accepts only 0..128 (the demos
//   reject other values as usage errors), cutoff only 0..90 or 180.
// docs/lighting.md tables these cases against what fixed-function GL on llvmpipe does.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace cglab::lighting {

// One GL_LIGHTi, as glGetLightfv returns it.
struct Light {
  bool enabled = false;
  glm::dvec4 ambient{0, 0, 0, 1};
  glm::dvec4 diffuse{0, 0, 0, 1};
  glm::dvec4 specular{0, 0, 0, 1};
  glm::dvec4 position{0, 0, 1, 0};  // eye coordinates; w = 0: the direction towards the light
  glm::dvec3 spot_direction{0, 0, -1};
  double spot_exponent = 0;  // the lecture's t
  double spot_cutoff = 180;  // degrees
  double constant_attenuation = 1;
  double linear_attenuation = 0;
  double quadratic_attenuation = 0;
};

// GL's defaults: GL_LIGHT0 has white diffuse and specular light, the others black.
Light default_light(int index);

// glMaterial of one face, with GL's defaults.
struct Material {
  glm::dvec4 ambient{0.2, 0.2, 0.2, 1};
  glm::dvec4 diffuse{0.8, 0.8, 0.8, 1};
  glm::dvec4 specular{0, 0, 0, 1};
  glm::dvec4 emission{0, 0, 0, 1};
  double shininess = 0;  // the lecture's S
};

// glLightModel: the grey scene ambient that GL sets by default, GL_LIGHT_MODEL_LOCAL_VIEWER,
// GL_LIGHT_MODEL_TWO_SIDE.
struct LightModel {
  glm::dvec4 ambient{0.2, 0.2, 0.2, 1};
  bool local_viewer = false;
  bool two_side = false;
};

enum class SpecularTerm {
  blinn,  // (n.h)^S: fixed-function GL
  phong,  // (r.a)^S: the lecture's Phong reflection model (per-pixel shader only)
};

struct LightingState {
  LightModel model;
  Material front, back;
  std::array<Light, 8> lights{default_light(0), default_light(1), default_light(2), default_light(3),
                              default_light(4), default_light(5), default_light(6), default_light(7)};
  SpecularTerm specular_term = SpecularTerm::blinn;
};

// A point to light, in eye coordinates. `normal` is used as given (see eye_normal for GL's
// transformation); back faces of two-sided lighting use the back material and -normal.
struct SurfacePoint {
  glm::dvec3 position;
  glm::dvec3 normal;
  bool front_facing = true;
};

// The lit colour, RGBA clamped to [0,1].
glm::dvec4 evaluate(const LightingState& state, const SurfacePoint& point);

// How close the point lies to a step of the equation: the smallest |n.l| (the terminator, where
// f_i switches the highlight off: a visible step for Blinn's term with a small S) and, for spot
// lights, the angle in radians to the cone's edge, over the enabled lights.
double discontinuity_distance(const LightingState& state, const SurfacePoint& point);

// What GL does to glNormal before lighting (GL 2.1, section 2.11.3): multiply by the inverse of the
// modelview's upper 3x3, then GL_NORMALIZE (to unit length), GL_RESCALE_NORMAL (by the factor that
// makes unit normals unit under a uniform scale) or nothing.
enum class NormalMode { as_given, rescale, normalize };
glm::dvec3 eye_normal(const glm::dmat4& modelview, const glm::dvec3& object_normal, NormalMode mode);

// v / |v|, the zero vector for a zero (or non-finite) v; exact for huge and tiny components.
glm::dvec3 safe_normalize(const glm::dvec3& v);

// The lecture's notation, per colour channel, for one point:
//   I = I_a k_a + sum_j I_in,j (l_N,j . -l_j)^t_j (k_d max(l_j.N, 0) + k_s (r_j.a)^S) / (c_j + eps)
// with r_j = 2(l_j.N)N - l_j. As in GL, the highlight needs l.N > 0 ("nur Oberflaechen, die der
// Lichtquelle zugewandt sind"); otherwise (r.a)^S would light the dark side.
struct LectureLight {
  glm::dvec3 intensity;      // I_in per channel
  glm::dvec3 l;              // unit vector from the point to the light
  bool attenuated = false;   // divide by c + eps
  double c = 0;              // distance the lecture attenuates by
  bool spot = false;         // weight by (l_N . -l)^t
  glm::dvec3 l_N{0, 0, -1};  // unit spot direction
  double t = 0;              // spot focus exponent
};
struct LectureMaterial {
  glm::dvec3 k_a, k_d, k_s;
  double S = 1;
};
// Unclamped intensity; `a` is the unit vector to the eye, N the unit normal.
glm::dvec3 lecture_phong(const glm::dvec3& I_a, const LectureMaterial& material,
                         const std::vector<LectureLight>& lights, const glm::dvec3& N, const glm::dvec3& a,
                         double epsilon);

// The lecture's Blinn remark, measured: how far (h.N)^S' lies from (r.a)^S over the visible
// hemisphere of a sphere (orthographic view along -z, eye direction a = (0,0,1), unit light
// direction l, highlights only where l.N > 0), and the S' that matches best (least squares).
// Errors are in units of the full specular intensity (1 = the light's specular colour).
struct SpecularDifference {
  double rms = 0;
  double max = 0;
};
SpecularDifference phong_blinn_difference(double phong_exponent, double blinn_exponent,
                                          const glm::dvec3& light_direction, int samples_per_axis);
struct ExponentFit {
  double blinn_exponent = 0;
  SpecularDifference error;  // left at the best exponent
};
ExponentFit fit_blinn_exponent(double phong_exponent, const glm::dvec3& light_direction, int samples_per_axis);

}  // namespace cglab::lighting
