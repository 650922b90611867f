// Projections the demos share. The two orthographic ones also reset the modelview matrix.
#pragma once
#include <string>

namespace cglab {

// x in [-aspect, aspect], y in [-1, 1], z in [-1, 1]; glOrtho looks down -z, so a larger z is nearer.
void use_aspect_ortho(int width, int height);
// One unit per pixel, origin at the bottom left.
void use_pixel_ortho(int width, int height);

// Why glFrustum(l, r, b, t, n, f) would go wrong with these values once GL holds them as floats
// (Mesa converts the doubles), in words for a usage error; empty when GL takes them. GL refuses
// n <= 0, f <= 0, n == f, l == r and b == t (GL_INVALID_VALUE); a value that underflows to 0 or
// overflows to infinity as a float, or a matrix entry that does, makes the picture meaningless.
std::string frustum_error(double l, double r, double b, double t, double n, double f);
// frustum_error for a symmetric perspective with near n, far f and tan(fov_y / 2), at every aspect
// a --size can give (1/8192 .. 8192).
std::string perspective_error(double n, double f, double tan_half_fov_y);

}  // namespace cglab
