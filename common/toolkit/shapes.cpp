#include "toolkit/shapes.h"

#include <cmath>
#include <numbers>

#include "backends/gl.h"
#include "toolkit/saved_state.h"

namespace cglab::shapes {

void disc(const glm::dvec3& centre, double radius, int segments) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex3d(centre.x, centre.y, centre.z);
  for (int i = 0; i <= segments; ++i) {
    const double a = i * 2 * std::numbers::pi / segments;
    glVertex3d(centre.x + radius * std::cos(a), centre.y + radius * std::sin(a), centre.z);
  }
  glEnd();
}

void star(float radius, float inner_ratio) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(0, 0);
  for (int i = 0; i <= 10; ++i) {
    const double a = std::numbers::pi / 2 + i * std::numbers::pi / 5;
    const float r = (i % 2 == 0) ? radius : radius * inner_ratio;
    glVertex2f(float(r * std::cos(a)), float(r * std::sin(a)));
  }
  glEnd();
}

void rect(double x0, double y0, double x1, double y1, double z) {
  glBegin(GL_QUADS);
  glVertex3d(x0, y0, z);
  glVertex3d(x1, y0, z);
  glVertex3d(x1, y1, z);
  glVertex3d(x0, y1, z);
  glEnd();
}

void fill_viewport() {
  const SavedState saved(0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRectf(-1, -1, 1, 1);
}

}  // namespace cglab::shapes
