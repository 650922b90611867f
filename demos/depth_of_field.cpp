// depth_of_field — lecture 6.4 "Accumulation Buffer": "Tiefenunschärfe: Änderung des Fokus der
// virtuellen Kamera". As in the Red Book's dof.c, each of n images sees the scene from an eye moved
// across the lens (the jitter table scaled to the aperture: eye offsets 2·aperture·(jx, jy)) through
// a frustum that keeps the focal plane at distance `focus` where it is (accFrustum,
// accum/jitter_view.h). A point at distance z then moves by e·(1 - focus/z) on the focal plane for
// an eye offset e: not at all on the focal plane, more the farther before or behind it. The n
// images are averaged with glAccum(GL_ACCUM, 1/n) and glAccum(GL_RETURN, 1.0).
//
// The scene: five lit spheres at 3 to 14 units, thin white poles at 3, 7 and 14 units, a
// checkerboard floor and a red line on the floor at the focus distance. Aperture 0 is a pinhole:
// one image, no accumulation buffer.
#include <cmath>
#include <cstdio>
#include <string>

#include "accum/jitter.h"
#include "accum/jitter_view.h"
#include "accum/scene_kit.h"
#include "app/demo.h"
#include "geometry/mesh.h"

namespace {

constexpr double kFovY = 45, kNear = 1, kFar = 40;
constexpr int kReferencePasses = 1024;  // a 32 x 32 grid over the lens

struct Ball {
  double x, z;
  float r, g, b;
};
constexpr Ball kBalls[] = {{-0.6, 3, 0.9f, 0.2f, 0.15f},
                           {-0.1, 5, 0.95f, 0.6f, 0.1f},
                           {0.35, 7, 0.9f, 0.85f, 0.2f},
                           {0.9, 10, 0.25f, 0.75f, 0.3f},
                           {1.5, 14, 0.25f, 0.45f, 0.95f}};
constexpr double kBallRadius = 0.35;
struct Pole {
  double x, z;
};
constexpr Pole kPoles[] = {{-0.8, 3}, {0.9, 7}, {-0.3, 14}};
constexpr double kPoleHalfWidth = 0.012, kFloorY = -1, kPoleTop = 2.2;

class DepthOfField final : public cglab::accum::AccumScene {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "depth_of_field",
        .section = "6.4 Accumulation Buffer: Tiefenunschärfe",
        .summary = "the eye moved across the lens, the focal plane fixed, n images averaged with glAccum",
        .variants =
            {{"pinhole", "aperture 0: a pinhole camera, everything sharp (one image, no glAccum)", {{"aperture", "0"}}},
             {"focus_near", "focus 3: the nearest sphere and pole sharp, the rest blurred", {{"focus", "3"}}},
             {"focus_middle", "focus 7: the yellow sphere and the middle pole sharp", {}},
             {"focus_far",
              "focus 14: the farthest sphere and pole sharp, the near ones blurred most",
              {{"focus", "14"}}},
             {"wide_aperture", "aperture 0.4 at focus 7: the blur grows with the aperture", {{"aperture", "0.4"}}},
             {"few_passes",
              "8 images (j8) of a wide lens: the single images show as copies",
              {{"aperture", "0.4"}, {"passes", "8"}}}},
        .params = {ParamSpec::number("focus", 7, 1, 30, "distance of the plane that stays sharp"),
                   ParamSpec::number("aperture", 0.15, 0, 1, "half the lens width: eye offsets 2*aperture*jitter"),
                   ParamSpec::integral("passes", 24, 1, 1024,
                                       "images: 1, 2, 3, 4, 8, 15, 24, 66 (Red Book tables) or a square k*k"),
                   ParamSpec::toggle("labels", true, "the caption; off: the bare picture"),
                   cglab::accum::path_param()}};
  }

  // One image where the lens is a pinhole or there is one pass.
  static int passes(const cglab::ParamValues& p) { return p.num("aperture") > 0 ? p.integer("passes") : 1; }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n{.depth_bits = 24};
    cglab::accum::add_needs(n, p, passes(p) > 1);
    return n;
  }

  void validate(const cglab::ParamValues& p) const override { cglab::accum::check_jitter_offsets(p.integer("passes")); }

  void init(const cglab::Frame&) override { ball_ = cglab::sphere_mesh(32, 16); }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const int n = passes(p);
    const double focus = p.num("focus"), lens = 2 * p.num("aperture");
    glClearColor(0.08f, 0.10f, 0.18f, 1);
    if (n == 1) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      draw_view(f, {.focus = focus});
    } else {
      accum_.use(f);
      glClearAccum(0, 0, 0, 0);
      glClear(GL_ACCUM_BUFFER_BIT);
      for (const cglab::accum::JitterPoint& j : cglab::accum::jitter_offsets(n)) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_view(f, {.eye_dx = lens * j.x, .eye_dy = lens * j.y, .focus = focus});  // the eye on the lens
        glAccum(GL_ACCUM, 1.0f / float(n));
      }
      glAccum(GL_RETURN, 1.0f);
    }
    passes_rendered_ = n;
    if (p.on("labels")) {
      char title[96];
      std::snprintf(title, sizeof title, "Tiefenunschärfe: focus %.3g, aperture %.3g, %d %s", focus, p.num("aperture"),
                    n, n == 1 ? "Bild" : "Bilder");
      cglab::accum::draw_caption(
          f, title,
          n == 1 ? "a pinhole: one image, no glAccum"
                 : "eye moved on the lens, focal plane fixed; glAccum(GL_ACCUM, 1/" + std::to_string(n) + ") each");
    }
  }

  // Error against 1024 passes (a 32x32 grid over the lens, emulated) at aperture 0.3 and focus 7.
  void bench(cglab::BenchRunner& runner) override {
    cglab::accum::bench_passes(
        runner, {.depth_bits = 24, .accum_bits = 16},
        {.reference_passes = kReferencePasses, .settings = {{"labels", "off"}, {"aperture", "0.3"}, {"focus", "7"}}});
  }

 private:
  void draw_view(const cglab::Frame& f, const cglab::accum::Jitter& jitter) const {
    cglab::accum::jittered_perspective(kFovY, kNear, kFar, f.width, f.height, jitter);
    glEnable(GL_DEPTH_TEST);
    cglab::accum::draw_checker_floor(kFloorY, -12, 12, 1, 30);
    glColor3f(0.9f, 0.15f, 0.1f);  // where the focal plane meets the floor, just above it
    glBegin(GL_QUADS);
    glVertex3d(-12, kFloorY + 0.01, -jitter.focus + 0.04);
    glVertex3d(12, kFloorY + 0.01, -jitter.focus + 0.04);
    glVertex3d(12, kFloorY + 0.01, -jitter.focus - 0.04);
    glVertex3d(-12, kFloorY + 0.01, -jitter.focus - 0.04);
    glEnd();
    glColor3f(1, 1, 1);
    for (const Pole& pole : kPoles) {
      glBegin(GL_QUADS);
      glVertex3d(pole.x - kPoleHalfWidth, kFloorY, -pole.z);
      glVertex3d(pole.x + kPoleHalfWidth, kFloorY, -pole.z);
      glVertex3d(pole.x + kPoleHalfWidth, kPoleTop, -pole.z);
      glVertex3d(pole.x - kPoleHalfWidth, kPoleTop, -pole.z);
      glEnd();
    }
    const GLfloat light[4] = {-0.4f, 0.8f, 0.6f, 0};  // a directional light from the upper left, fixed to the scene
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    for (const Ball& b : kBalls) {
      glPushMatrix();
      glTranslated(b.x, kFloorY + kBallRadius, -b.z);
      glScaled(kBallRadius, kBallRadius, kBallRadius);
      glColor3f(b.r, b.g, b.b);
      cglab::draw_mesh(ball_);
      glPopMatrix();
    }
    glDisable(GL_LIGHTING);    // the next image's floor is unlit
    glDisable(GL_DEPTH_TEST);  // and the caption lies over the scene
  }

  cglab::Mesh ball_;
};

}  // namespace

CGLAB_DEMO(DepthOfField)
