// Depth precision: what the depth buffer stores under glFrustum(l, r, b, t, n, f) with
// glDepthRange(0, 1), the way back, and how far apart in eye distance two stored values are.
// Lecture 6 "Depth- bzw. Z-Buffer" says that the z buffer holds a depth per pixel, interpolated
// from the vertices; the formulas here are the GL specification's projection (2.12, glFrustum),
// not the lecture's.
//
// Contract: 0 < n < f; an eye-space z_e is negative (the eye looks down -z) and its eye distance
// d = -z_e lies in [n, f]; a depth buffer of `bits` bits holds the window depth z_w in
// N = 2^bits - 1 equal steps over [0, 1] (GL stores z_w N rounded to a whole step). All results are in eye-space
// units; nothing here calls GL.
//
// A point at z_e lands at normalised device depth z_ndc = (f+n)/(f-n) + 2fn/((f-n) z_e), and the
// depth buffer holds
//
//   z_w = (z_ndc + 1) / 2 = (f+n)/(2(f-n)) + fn/((f-n) z_e) + 1/2   = f/(f-n) (1 - n/d).
//
// z_w is affine in 1/d, not in d: half of [0, 1] is spent between n and 2fn/(f+n) (about 2n),
// which is why a far-away scene is grey-white in the raw depth buffer, and one step of the buffer
// spans an eye distance that grows with d².
#pragma once
#include <cmath>

namespace cglab::depth {

// The window depth of eye-space z_e (z_e < 0) under glFrustum with near n and far f.
inline double window_depth(double z_e, double n, double f) {
  return (f + n) / (2 * (f - n)) + f * n / ((f - n) * z_e) + 0.5;
}

// The inverse: the eye distance -z_e (between n and f) that window depth z_w came from, written
// so that it stays finite where f - z_w (f - n) would cancel to 0 (z_w = 1 at n far below f).
inline double eye_distance(double z_w, double n, double f) { return f * n / (f * (1 - z_w) + z_w * n); }

// N: the number of steps of a `bits`-bit depth buffer.
inline double steps(int bits) { return std::ldexp(1.0, bits) - 1; }

// The first-order estimate of the eye distance one step spans at eye distance d, from the
// derivative dd/dz_w = d²(f-n)/(f n) times 2^-bits:   Δd ≈ d²(f-n) / (f·n·2^bits).
// It overestimates the exact step_towards_eye() by the factor about 1 + Δd/d, so it is good only
// where one step is small against d.
inline double first_order_step(double d, double n, double f, int bits) {
  return d * d * (f - n) / (f * n * std::ldexp(1.0, bits));
}

// The exact eye distance between d and the point whose window depth is dz_w smaller:
// d - eye_distance(z_w(d) - dz_w, n, f) = c d² / (1 + c d) with c = (f-n) dz_w / (f n).
inline double nearer_by(double d, double n, double f, double dz_w) {
  const double c = (f - n) * dz_w / (f * n);
  return c * d * d / (1 + c * d);
}

// ... for one step of the buffer, dz_w = 1/N: a surface at d and one nearer by at least this much
// always get different stored values, however the buffer rounds.
inline double step_towards_eye(double d, double n, double f, int bits) { return nearer_by(d, n, f, 1 / steps(bits)); }

// One float ulp below 1 (2^-24): how far a window depth computed in 32-bit floats (llvmpipe
// interpolates depth in floats) may be off before it is stored: as large as a 24-bit step, far
// larger than a 32-bit one. Two fragments whose window depths differ by at least one step plus
// this always get different stored values.
constexpr double kFloatDepthUlp = 1.0 / (1 << 24);
inline double resolvable_window_depth(int bits) { return 1 / steps(bits) + kFloatDepthUlp; }

// The largest eye distance d at which a gap proportional to d, gap = g·d, is still at least
// nearer_by(d, n, f, dz_w):  c d²/(1 + c d) <= g d  <=>  d <= g / (c (1 - g)), 0 < g < 1.
inline double farthest_resolved(double g, double n, double f, double dz_w) {
  const double c = (f - n) * dz_w / (f * n);
  return g / (c * (1 - g));
}

// Two planes z = -D - y·tan(tilt) (tilted back about the horizontal axis through the view axis at
// eye distance D), the second moved s nearer along the view axis: along the ray through normalised
// device row y_ndc of a frustum with half angle a, the first lies at eye distance
//   d = D / (1 - tan(a)·y_ndc·tan(tilt)),
// and the second is nearer by the ray gap s·d/D — more than s where the planes recede.
inline double tilted_plane_distance(double D, double tilt, double tan_half_fov, double y_ndc) {
  return D / (1 - tan_half_fov * y_ndc * std::tan(tilt));
}
inline double ray_gap(double s, double d, double D) { return s * d / D; }

}  // namespace cglab::depth
