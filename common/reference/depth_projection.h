// What the depth buffer stores under glFrustum(l, r, b, t, n, f) with glDepthRange(0, 1), and the
// way back: lecture 6 "Depth- bzw. Z-Buffer". A point at eye-space z_e (negative: the eye looks
// down -z) lands at normalised device depth z_ndc = (f+n)/(f-n) + 2fn/((f-n) z_e), and the
// depth buffer holds the window depth
//
//   z_w = (z_ndc + 1) / 2 = (f+n)/(2(f-n)) + fn/((f-n) z_e) + 1/2.
//
// z_w is affine in 1/z_e, not in z_e: half of the range [0, 1] is spent between n and 2fn/(f+n)
// (about 2n), which is why a far-away scene is grey-white in the raw depth buffer.
#pragma once

namespace cglab::depth {

// The window depth of eye-space z_e (z_e < 0) under glFrustum with near n and far f.
inline double window_depth(double z_e, double n, double f) {
  return (f + n) / (2 * (f - n)) + f * n / ((f - n) * z_e) + 0.5;
}

// The inverse: the eye distance -z_e (between n and f) that window depth z_w came from.
inline double eye_distance(double z_w, double n, double f) { return f * n / (f - z_w * (f - n)); }

}  // namespace cglab::depth
