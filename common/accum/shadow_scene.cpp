#include "accum/shadow_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>

#include "accum/jitter.h"
#include "accum/jitter_view.h"
#include "accum/scene_kit.h"
#include "reference/planar_shadow.h"
#include "toolkit/shapes.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace cglab::soft_shadows {

std::array<glm::dvec3, 8> corners(const Box& box) {
  std::array<glm::dvec3, 8> c;
  const double a = box.yaw * std::numbers::pi / 180;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 l{(i & 1 ? 1 : -1) * box.half.x, (i & 2 ? 1 : -1) * box.half.y, (i & 4 ? 1 : -1) * box.half.z};
    c[i] = box.centre + glm::dvec3{l.x * std::cos(a) + l.z * std::sin(a), l.y, -l.x * std::sin(a) + l.z * std::cos(a)};
  }
  return c;
}

std::vector<glm::dvec3> light_points(int n, double size) {
  std::vector<glm::dvec3> points;
  for (const accum::JitterPoint& j : accum::jitter_offsets(n)) {
    points.push_back(kLightCentre + glm::dvec3{size * j.x, 0, size * j.y});
  }
  return points;
}

int hidden_points(const std::vector<glm::dvec3>& lights, glm::dvec2 floor_point) {
  int k = 0;
  for (const glm::dvec3& light : lights) {
    bool hidden = false;
    for (const Box& box : kBoxes) {
      std::vector<glm::dvec2> shadow;
      for (const glm::dvec3& c : corners(box)) shadow.push_back(shadow::on_floor(light, c));
      hidden = hidden || shadow::in_convex_hull(shadow, floor_point);
    }
    k += hidden;
  }
  return k;
}

void use_camera(int width, int height) {
  accum::jittered_perspective(kFovY, kNear, kFar, width, height, {});
  glMultMatrixd(glm::value_ptr(glm::lookAt(kEye, kLookAt, glm::dvec3{0, 1, 0})));
}

glm::dvec2 window_of(const glm::dvec3& p, int width, int height) {
  const glm::dmat4 projection = glm::perspective(kFovY * std::numbers::pi / 180, double(width) / height, kNear, kFar);
  const glm::dvec4 clip = projection * glm::lookAt(kEye, kLookAt, glm::dvec3{0, 1, 0}) * glm::dvec4(p, 1);
  return {(clip.x / clip.w + 1) / 2 * width, (clip.y / clip.w + 1) / 2 * height};
}

void draw_box(const Box& box, bool with_normals) {
  static constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const std::array<glm::dvec3, 8> c = corners(box);
  glBegin(GL_QUADS);
  for (const auto& face : kFaces) {
    if (with_normals) {
      const glm::dvec3 n = glm::normalize(glm::cross(c[face[1]] - c[face[0]], c[face[3]] - c[face[0]]));
      glNormal3d(n.x, n.y, n.z);
    }
    for (const int i : face) glVertex3d(c[i].x, c[i].y, c[i].z);
  }
  glEnd();
}

void draw_labels(const Frame& f, const std::vector<glm::dvec3>& lights, double size) {
  const int n = int(lights.size());
  const glm::dvec2 centre = shadow::on_floor(kLightCentre, kBoxes[0].centre);
  const glm::dvec2 away = glm::normalize(centre - glm::dvec2{kLightCentre.x, kLightCentre.z});
  double umbra_end = 0, penumbra_end = 0;  // distances from the centre along `away`
  for (double s = 0; s < 4; s += 0.01) {
    const int k = hidden_points(lights, centre + s * away);
    if (k == n) umbra_end = s;
    if (k > 0) penumbra_end = s;
  }
  const int px = std::max(9, f.height / 40);
  auto label = [&](double s, const std::string& text) {  // a dot, a leader line and the text beside it
    const int k = hidden_points(lights, centre + s * away);
    const std::string line = text + ": " + std::to_string(k) + "/" + std::to_string(n) + " verdeckt";
    const glm::dvec3 p{centre.x + s * away.x, 0, centre.y + s * away.y};
    const glm::dvec2 w = window_of(p, f.width, f.height);
    use_pixel_ortho(f.width, f.height);
    glColor3f(1, 0.9f, 0.2f);
    shapes::disc({w.x, w.y, 0}, std::max(2, f.height / 128), 12);
    const int side = w.x + px + text::width(line, px) + 4 < f.width ? 1 : -1;  // right unless clipped
    const double end_x = w.x + side * px;
    glBegin(GL_LINES);
    glVertex2d(w.x, w.y);
    glVertex2d(end_x, w.y - 2 * px);
    glEnd();
    const int text_x = std::max(2, side > 0 ? int(end_x) + 2 : int(end_x) - 2 - text::width(line, px));
    text::draw(line, text_x, int(w.y) - 2 * px - px / 3,
               {.pixels = px, .r = 1, .g = 0.9f, .b = 0.2f, .box_alpha = 0.6f});
  };
  if (umbra_end > 0) label(umbra_end / 2, "Kernschatten (umbra)");
  if (penumbra_end > umbra_end + 0.02) label((umbra_end + penumbra_end) / 2, "Halbschatten (penumbra)");
  char title[96];
  if (n == 1) {
    std::snprintf(title, sizeof title, "Harter Schatten: Punktlicht, 1 Bild");
  } else {
    std::snprintf(title, sizeof title, "Weiche Schatten: Flächenlicht %.3g x %.3g, %d Bilder", size, size, n);
  }
  accum::draw_caption(f, title,
                      n == 1 ? "one light point: a hard shadow, no glAccum"
                             : "one light point per image, glAccum(GL_ACCUM, 1/" + std::to_string(n) + ")");
}

}  // namespace cglab::soft_shadows
