// Geometric optics of lecture 7.1: the reflection law (α = β), refraction (sin α / sin γ = n2/n1),
// total internal reflection, dispersion (one refractive index per colour channel) and the Fresnel
// reflectance. Angles are in degrees from the surface normal, 0 .. 90; indices n > 0.
//
// The lecture writes the unpolarised reflectance as
//   R = ½ (sin²(γ−α)/sin²(γ+α) + tan²(γ−α)/tan²(γ+α)),
// which is 0/0 at normal incidence (α = γ = 0) and for n1 = n2 (γ = α). fresnel() uses the
// equivalent cosine form of the amplitude ratios instead,
//   r_s = (n1 cos α − n2 cos γ)/(n1 cos α + n2 cos γ),  r_p = (n2 cos α − n1 cos γ)/(n2 cos α + n1 cos γ),
// with n2 cos γ = sqrt((n2 − n1 sin α)(n2 + n1 sin α)) (no cancellation near the critical angle),
// and the transmittances T = 4 n1 cos α n2 cos γ / (denominator)² computed on their own, so that
// R + T = 1 is a check, not an identity. Defined cases: n1 = n2 gives R = 0, T = 1 at every angle
// (no interface); α = 90° with n1 ≠ n2 gives R = 1; beyond the critical angle R = 1, T = 0.
#pragma once
#include <optional>
#include <vector>

namespace cglab::optics {

// sin and cos of an angle in degrees, exact at 0° and 90°.
double sin_deg(double degrees);
double cos_deg(double degrees);

// The refraction angle γ for incidence α from index n1 into n2; none beyond the critical angle.
std::optional<double> refraction_angle(double n1, double n2, double alpha);
// The critical angle of total internal reflection, asin(n2/n1); none when n1 <= n2.
std::optional<double> critical_angle(double n1, double n2);
// Brewster's angle atan(n2/n1), where R_p = 0.
double brewster_angle(double n1, double n2);

struct Fresnel {
  double rs, rp;                              // reflectance (power) for s- and p-polarised light
  double ts, tp;                              // transmittance (power)
  double r() const { return (rs + rp) / 2; }  // unpolarised: the mean
  double t() const { return (ts + tp) / 2; }
};
Fresnel fresnel(double n1, double n2, double alpha);

// ((n1 − n2)/(n1 + n2))², the reflectance at normal incidence.
double normal_reflectance(double n1, double n2);
// The lecture's sin/tan form as written (NaN where it is 0/0); for comparison only.
double lecture_fresnel_form(double n1, double n2, double alpha);
// Schlick's approximation R0 + (1 − R0)(1 − cos θ)^5, θ the angle on the optically thinner side
// (γ when n1 > n2), 1 beyond the critical angle.
double schlick(double n1, double n2, double alpha);

struct LargestError {
  double error;  // max |schlick − fresnel().r()|
  double alpha;  // where it occurs, degrees
};
// Over `samples` equally spaced angles 0 .. 90 (both ends included), refined by golden-section
// search around the largest sample.
LargestError schlick_largest_error(double n1, double n2, int samples = 9001);

// Rays in a plane, for ray diagrams: a point and a unit direction.
struct Vec2 {
  double x, y;
};
// The direction after refraction at a surface with unit normal `normal` (pointing back into the
// medium the ray comes from), by refraction_angle(); the mirror direction (β = α) when the ray is
// totally reflected. `refracted` says which happened.
struct Bend {
  Vec2 direction;
  bool refracted;
};
Bend refract_or_reflect(Vec2 direction, Vec2 normal, double n1, double n2);

// A ray through a convex polygon of index n_inside in a medium of index n_outside (dispersion:
// call it once per colour channel). The path starts at `start` outside, heading `direction`,
// and bends at every face it meets (refracted, or reflected inside), at most `max_bends` times.
struct RayPath {
  std::vector<Vec2> points;  // the start, every hit point
  Vec2 exit_direction;       // the direction after the last bend (or the start's, if none)
  bool left_polygon;         // whether the last bend took the ray out again
  int internal_reflections;  // bends that were total internal reflections
};
RayPath trace_through_polygon(const std::vector<Vec2>& corners_ccw, double n_outside, double n_inside, Vec2 start,
                              Vec2 direction, int max_bends = 6);
// Signed angle in degrees from `from` to `to` (counter-clockwise positive).
double angle_between(Vec2 from, Vec2 to);

}  // namespace cglab::optics
