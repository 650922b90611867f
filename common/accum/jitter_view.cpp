#include "accum/jitter_view.h"

#include <cmath>
#include <numbers>

#include "backends/gl.h"

namespace cglab::accum {

void jittered_frustum(double left, double right, double bottom, double top, double near, double far, int width,
                      int height, const Jitter& j) {
  const double sx = -(j.pixel_dx * (right - left) / width + j.eye_dx * near / j.focus);
  const double sy = -(j.pixel_dy * (top - bottom) / height + j.eye_dy * near / j.focus);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(left + sx, right + sx, bottom + sy, top + sy, near, far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(-j.eye_dx, -j.eye_dy, 0);
}

void jittered_perspective(double fovy_degrees, double near, double far, int width, int height, const Jitter& j) {
  const double top = near * std::tan(fovy_degrees * std::numbers::pi / 360);
  const double right = top * width / height;
  jittered_frustum(-right, right, -top, top, near, far, width, height, j);
}

}  // namespace cglab::accum
