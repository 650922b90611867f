// The jittered camera of the Red Book's accpersp.c (accFrustum/accPerspective), written here:
// one pass of an accumulation sees the scene through a frustum whose picture is shifted by
// (pixel_dx, pixel_dy) pixels (scene anti-aliasing) and from an eye moved by (eye_dx, eye_dy) in
// its own plane while the plane at distance `focus` stays where it was (depth of field).
//
// Contract: sets GL_PROJECTION to glFrustum(left + sx, right + sx, bottom + sy, top + sy, near, far)
// with sx = -(pixel_dx·(right - left)/width + eye_dx·near/focus) (sy likewise with the heights),
// and GL_MODELVIEW to glTranslate(-eye_dx, -eye_dy, 0); the caller multiplies its view onto the
// modelview matrix afterwards. A point at eye distance z then moves by pixel_dx pixels plus
// eye_dx·(1 - focus/z) scene units on the plane at distance focus, 0 for z = focus.
// Leaves GL_MODELVIEW as the current matrix mode.
#pragma once

namespace cglab::accum {

struct Jitter {
  double pixel_dx = 0, pixel_dy = 0;  // in pixels of the viewport
  double eye_dx = 0, eye_dy = 0;      // in scene units, in the eye's plane
  double focus = 1;                   // eye distance of the plane that stays sharp (> 0)
};

void jittered_frustum(double left, double right, double bottom, double top, double near, double far, int width,
                      int height, const Jitter& jitter);
// gluPerspective's frustum (fovy in degrees, aspect = width/height) through jittered_frustum.
void jittered_perspective(double fovy_degrees, double near, double far, int width, int height, const Jitter& jitter);

}  // namespace cglab::accum
