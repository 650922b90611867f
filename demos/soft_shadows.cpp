// soft_shadows — lecture 6.4 "Accumulation Buffer": "Weiche Schatten: durch unterschiedliche
// Interpretation der Position der Lichtquelle". Each of n images casts hard shadows from one point
// of a square area light (the jitter table scaled to the light's size); the n images are averaged
// with glAccum(GL_ACCUM, 1/n) and glAccum(GL_RETURN, 1.0). Where every point of the light is
// hidden the floor stays fully dark (umbra, Kernschatten); where only some are, it is darkened in
// proportion (penumbra, Halbschatten): ((n - k)·lit + k·shadowed)/n with k of n points hidden.
//
// One hard shadow is the planar projected shadow: the boxes flattened onto the floor y = 0 by the
// projection from the light point (shadow_matrix), drawn black with alpha kDarkness over the
// floor. The stencil buffer keeps each floor pixel from being darkened twice: the floor writes 1,
// each shadow polygon draws only where it is 1 and sets it to 0 (glStencilOp(GL_KEEP, GL_KEEP,
// GL_ZERO)). Without it ("stencil=off") a pixel is blended once per shadow polygon over it: twice
// under a box (its front and back faces), more where the shadows of both boxes overlap.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "accum/jitter.h"
#include "accum/jitter_view.h"
#include "accum/scene_kit.h"
#include "app/demo.h"
#include "toolkit/shapes.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

constexpr double kFovY = 40, kNear = 1, kFar = 30, kFloorHalf = 6;
constexpr float kDarkness = 0.6f;  // the alpha of a shadow: the floor keeps 1 - 0.6 of its colour
constexpr float kFloor[3] = {0.82f, 0.80f, 0.72f};
constexpr int kReferencePasses = 1024;  // a 32 x 32 grid over the light
const glm::dvec3 kLightCentre{-2.0, 5.0, -2.0}, kEye{0.6, 4.2, 6.5}, kLookAt{0.5, 0.2, 0.4};

// An axis-aligned box turned by `yaw` degrees about the vertical through its centre.
struct Box {
  glm::dvec3 centre, half;
  double yaw;
  float r, g, b;
};
const Box kBoxes[] = {{{0, 1.1, 0}, {0.5, 0.5, 0.5}, 30, 0.35f, 0.55f, 0.9f},
                      {{1.6, 0.6, -0.6}, {0.08, 0.6, 0.08}, 0, 0.85f, 0.4f, 0.25f}};

std::array<glm::dvec3, 8> corners(const Box& box) {
  std::array<glm::dvec3, 8> c;
  const double a = box.yaw * std::numbers::pi / 180;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 l{(i & 1 ? 1 : -1) * box.half.x, (i & 2 ? 1 : -1) * box.half.y, (i & 4 ? 1 : -1) * box.half.z};
    c[i] = box.centre + glm::dvec3{l.x * std::cos(a) + l.z * std::sin(a), l.y, -l.x * std::sin(a) + l.z * std::cos(a)};
  }
  return c;
}

// The light's points for n images: the jitter offsets scaled to the light's side, in its plane.
std::vector<glm::dvec3> light_points(int n, double size) {
  std::vector<glm::dvec3> points;
  for (const cglab::accum::JitterPoint& j : cglab::accum::jitter_offsets(n)) {
    points.push_back(kLightCentre + glm::dvec3{size * j.x, 0, size * j.y});
  }
  return points;
}

// Where the line from `light` through p meets the floor y = 0 (p below the light).
glm::dvec2 on_floor(const glm::dvec3& light, const glm::dvec3& p) {
  const double t = light.y / (light.y - p.y);
  return {light.x + (p.x - light.x) * t, light.z + (p.z - light.z) * t};
}

// Whether q lies in the convex hull of `points` (the shadow of a convex box is the hull of its
// projected corners).
bool in_hull(std::vector<glm::dvec2> points, glm::dvec2 q) {
  std::sort(points.begin(), points.end(),
            [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // Andrew's monotone chain, counter-clockwise
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = 0; i + 1 < k; ++i) {
    if (cross(hull[i], hull[i + 1], q) < 0) return false;
  }
  return true;
}

// How many of the light points a box hides from the floor point (x, 0, z): the lecture's k.
int hidden_points(const std::vector<glm::dvec3>& lights, glm::dvec2 floor_point) {
  int k = 0;
  for (const glm::dvec3& light : lights) {
    bool hidden = false;
    for (const Box& box : kBoxes) {
      std::vector<glm::dvec2> shadow;
      for (const glm::dvec3& c : corners(box)) shadow.push_back(on_floor(light, c));
      hidden = hidden || in_hull(shadow, floor_point);
    }
    k += hidden;
  }
  return k;
}

// The camera (unjittered: the soft shadow comes from the light alone).
void use_camera(int width, int height) {
  cglab::accum::jittered_perspective(kFovY, kNear, kFar, width, height, {});
  glMultMatrixd(glm::value_ptr(glm::lookAt(kEye, kLookAt, glm::dvec3{0, 1, 0})));
}

// Window coordinates (pixels, y up) of a scene point.
glm::dvec2 window_of(const glm::dvec3& p, int width, int height) {
  const glm::dmat4 projection = glm::perspective(kFovY * std::numbers::pi / 180, double(width) / height, kNear, kFar);
  const glm::dvec4 clip = projection * glm::lookAt(kEye, kLookAt, glm::dvec3{0, 1, 0}) * glm::dvec4(p, 1);
  return {(clip.x / clip.w + 1) / 2 * width, (clip.y / clip.w + 1) / 2 * height};
}

// GL's planar projection onto the plane y = 0 from the point light L: M = (P·L)·I - L·Pᵀ with
// P = (0, 1, 0, 0), so a point p goes to where the line from L through p meets the floor.
glm::dmat4 shadow_matrix(const glm::dvec3& light) {
  const glm::dvec4 plane{0, 1, 0, 0}, l{light, 1};
  glm::dmat4 m(0.0);
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) m[col][row] = (row == col ? glm::dot(plane, l) : 0.0) - l[row] * plane[col];
  }
  return m;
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

class SoftShadows final : public cglab::accum::AccumScene {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "soft_shadows",
        .section = "6.4 Accumulation Buffer: weiche Schatten",
        .summary = "hard planar shadows from n points of an area light, averaged with glAccum: umbra and penumbra",
        .variants = {{"harter_schatten",
                      "a point light (size 0): one image, a hard shadow without penumbra",
                      {{"light_size", "0"}}},
                     {"weicher_schatten",
                      "an area light of side 1.5, 24 images (j24): umbra (Kernschatten) and penumbra "
                      "(Halbschatten), wider at the top of the post than at its foot",
                      {}},
                     {"wenige_lichtpunkte", "4 light points (j4): four overlapping hard shadows", {{"passes", "4"}}},
                     {"grosse_lichtquelle",
                      "side 3: a wider penumbra, a smaller umbra",
                      {{"light_size", "3"}, {"passes", "66"}}},
                     {"ohne_stencil",
                      "a point light without the stencil test: each shadowed pixel is blended once per shadow "
                      "polygon over it, twice (the box's faces towards and away from the light): 0.16 of the floor "
                      "colour instead of 0.4",
                      {{"light_size", "0"}, {"stencil", "off"}}}},
        .params = {ParamSpec::number("light_size", 1.5, 0, 4, "side of the square area light (0: a point)"),
                   ParamSpec::integral("passes", 24, 1, 1024,
                                       "light points: 1, 2, 3, 4, 8, 15, 24, 66 (Red Book tables) or a square k*k"),
                   ParamSpec::toggle("stencil", true, "the stencil test that darkens each floor pixel once"),
                   ParamSpec::toggle("labels", true, "the caption and the umbra/penumbra labels"),
                   cglab::accum::path_param()}};
  }

  // One image for a point light.
  static int passes(const cglab::ParamValues& p) { return p.num("light_size") > 0 ? p.integer("passes") : 1; }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n{.depth_bits = 24, .stencil_bits = 8};
    cglab::accum::add_needs(n, p, passes(p) > 1);
    return n;
  }

  void validate(const cglab::ParamValues& p) const override { cglab::accum::check_jitter_offsets(p.integer("passes")); }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const int n = passes(p);
    glClearColor(0.12f, 0.13f, 0.18f, 1);
    const std::vector<glm::dvec3> lights = light_points(n, p.num("light_size"));
    if (n == 1) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      draw_view(f, lights[0], p.on("stencil"));
    } else {
      accum_.use(f);
      glClearAccum(0, 0, 0, 0);
      glClear(GL_ACCUM_BUFFER_BIT);
      for (const glm::dvec3& light : lights) {  // one point of the area light per image
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        draw_view(f, light, p.on("stencil"));
        glAccum(GL_ACCUM, 1.0f / float(n));
      }
      glAccum(GL_RETURN, 1.0f);
    }
    passes_rendered_ = n;
    if (p.on("labels")) draw_labels(f, lights, p.num("light_size"));
  }

  // Error against 1024 light points (a 32x32 grid, emulated) for the default light of side 1.5.
  void bench(cglab::BenchRunner& runner) override {
    cglab::accum::bench_passes(
        runner, {.depth_bits = 24, .stencil_bits = 8, .accum_bits = 16},
        {.reference_passes = kReferencePasses, .settings = {{"labels", "off"}, {"light_size", "1.5"}}});
  }

 private:
  // One image: the floor (stencil 1), the hard shadows of the light point, the lit boxes.
  static void draw_view(const cglab::Frame& f, const glm::dvec3& light, bool stencil) {
    use_camera(f.width, f.height);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3fv(kFloor);
    glBegin(GL_QUADS);
    glVertex3d(-kFloorHalf, 0, -kFloorHalf);
    glVertex3d(-kFloorHalf, 0, kFloorHalf);
    glVertex3d(kFloorHalf, 0, kFloorHalf);
    glVertex3d(kFloorHalf, 0, -kFloorHalf);
    glEnd();
    // The shadows: on the floor (no depth test: they lie in its plane), once per pixel.
    glDisable(GL_DEPTH_TEST);
    if (!stencil) glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0, 0, 0, kDarkness);
    glPushMatrix();
    glMultMatrixd(glm::value_ptr(shadow_matrix(light)));
    for (const Box& box : kBoxes) draw_box(box, false);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    // The boxes, lit by the light point.
    glEnable(GL_DEPTH_TEST);
    const GLfloat position[4] = {float(light.x), float(light.y), float(light.z), 1};
    const GLfloat ambient[4] = {0.45f, 0.45f, 0.45f, 1}, no_ambient[4] = {0, 0, 0, 1};  // the faces turned away
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    for (const Box& box : kBoxes) {
      glColor3f(box.r, box.g, box.b);
      draw_box(box, true);
    }
    glLightfv(GL_LIGHT0, GL_AMBIENT, no_ambient);  // GL's default
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
  }

  // Umbra and penumbra named where the model (hidden_points) finds them, on the line through the
  // big box's shadow away from the light, and the caption.
  static void draw_labels(const cglab::Frame& f, const std::vector<glm::dvec3>& lights, double size) {
    const int n = int(lights.size());
    const glm::dvec2 centre = on_floor(kLightCentre, kBoxes[0].centre);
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
      cglab::use_pixel_ortho(f.width, f.height);
      glColor3f(1, 0.9f, 0.2f);
      cglab::shapes::disc({w.x, w.y, 0}, std::max(2, f.height / 128), 12);
      const int side = w.x + px + cglab::text::width(line, px) + 4 < f.width ? 1 : -1;  // right unless clipped
      const double end_x = w.x + side * px;
      glBegin(GL_LINES);
      glVertex2d(w.x, w.y);
      glVertex2d(end_x, w.y - 2 * px);
      glEnd();
      const int text_x = std::max(2, side > 0 ? int(end_x) + 2 : int(end_x) - 2 - cglab::text::width(line, px));
      cglab::text::draw(line, text_x, int(w.y) - 2 * px - px / 3,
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
    cglab::accum::draw_caption(f, title,
                               n == 1 ? "one light point: a hard shadow, no glAccum"
                                      : "one light point per image, glAccum(GL_ACCUM, 1/" + std::to_string(n) + ")");
  }
};

}  // namespace

CGLAB_DEMO(SoftShadows)
