#include "aa/flat_scene.h"

#include "backends/gl.h"

namespace cglab::aa {

void draw_flat_scene(const FlatScene& scene, double dx, double dy) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, scene.width, 0, scene.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(dx, dy, 0);
  glClearColor(scene.background[0] / 255.0f, scene.background[1] / 255.0f, scene.background[2] / 255.0f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  for (const FlatPolygon& polygon : scene.polygons) {
    glColor3ub(polygon.colour[0], polygon.colour[1], polygon.colour[2]);
    glBegin(GL_TRIANGLE_FAN);
    for (const Point& v : polygon.vertices) glVertex2d(v.x, v.y);
    glEnd();
  }
}

}  // namespace cglab::aa
