#include "toolkit/view.h"

#include "backends/gl.h"

namespace cglab {

namespace {

void use_ortho(double left, double right, double bottom, double top) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(left, right, bottom, top, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

}  // namespace

void use_aspect_ortho(int width, int height) {
  const double aspect = double(width) / double(height);
  use_ortho(-aspect, aspect, -1, 1);
}

void use_pixel_ortho(int width, int height) { use_ortho(0, width, 0, height); }

}  // namespace cglab
