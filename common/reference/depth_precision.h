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

// The inverse: the eye distance -z_e (between n and f) that window depth z_w came from.
inline double eye_distance(double z_w, double n, double f) { return f * n / (f - z_w * (f - n)); }

// N: the number of steps of a `bits`-bit depth buffer.
inline double steps(int bits) { return std::ldexp(1.0, bits) - 1; }

// The first-order estimate of the eye distance one step spans at eye distance d, from the
// derivative dd/dz_w = d²(f-n)/(f n) times 2^-bits:   Δd ≈ d²(f-n) / (f·n·2^bits).
// It overestimates the exact step_towards_eye() by the factor about 1 + Δd/d, so it is good only
// where one step is small against d.
inline double first_order_step(double d, double n, double f, int bits) {
  return d * d * (f - n) / (f * n * std::ldexp(1.0, bits));
}

// The exact eye distance between d and the point one step of the buffer nearer to the eye,
// d - eye_distance(z_w(d) - 1/N, n, f) = c d² / (1 + c d) with c = (f-n)/(f n N): a surface at d
// and one nearer by at least this much always get different stored values, whatever the rounding.
inline double step_towards_eye(double d, double n, double f, int bits) {
  const double c = (f - n) / (f * n * steps(bits));
  return c * d * d / (1 + c * d);
}

}  // namespace cglab::depth
