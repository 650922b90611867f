// motion_blur — lecture 6.4 "Accumulation Buffer": "Bewegungsunschärfe (Motion Blur):
// unterschiedliche Zeitpunkte", and "Zeitliches Anti-Aliasing": several images of an animation
// accumulated give the impression of motion, e.g. of a rotating object. The exercise "Beschreiben
// Sie die Verarbeitungsschritte zur Erzeugung einer Bewegungsunschärfe mit dem Accumulation
// Buffer", step by step as draw() does it:
//
//   1. glClearAccum(0, 0, 0, 0); glClear(GL_ACCUM_BUFFER_BIT)   reset the accumulation buffer
//   2. for each of n instants t_i = t0 + shutter·(i + 0.5)/n within the shutter interval
//      [t0, t0 + shutter]: clear the colour and depth buffer, put the scene in its state at t_i
//      (the fan turned to speed·t_i), draw it, glAccum(GL_ACCUM, 1.0/n)
//   3. glAccum(GL_RETURN, 1.0)                                   the average into the colour buffer
//
// A pixel the blades pass over for k of the n instants gets ((n - k)·background + k·blade)/n:
// the moving blades smear over the angle speed·shutter, the static stand and scale stay sharp.
// A static scene (speed 0 or shutter 0) is one image and asks for no accumulation buffer.
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <numbers>
#include <string>

#include "accum/scene_kit.h"
#include "app/demo.h"
#include "toolkit/shapes.h"
#include "toolkit/view.h"

namespace {

constexpr int kBlades = 3, kReferencePasses = 1024;
constexpr double kHubRadius = 0.08, kBladeInner = 0.06, kBladeOuter = 0.6, kBladeHalfWidth = 0.055;
constexpr double kScaleRadius = 0.67;  // the static angle scale around the fan
const glm::dvec2 kHub{0, 0.12};
constexpr float kBackground[3] = {0.10f, 0.11f, 0.16f}, kBlade[3] = {1.0f, 0.55f, 0.12f};

// The instants of step 2: n midpoints of equal parts of the shutter interval (one image at t0).
double instant(double t0, double shutter, int i, int n) { return n == 1 ? t0 : t0 + shutter * (i + 0.5) / n; }

// The fan's angle in degrees at time t: blade 0 points up at t = 0 and turns counter-clockwise.
double fan_angle(double speed, double t) { return speed * t; }

// The static parts: a stand below the hub and an angle scale (a tick every 30 degrees).
void draw_static() {
  glColor3f(0.55f, 0.57f, 0.62f);
  cglab::shapes::rect(kHub.x - 0.04, -1, kHub.x + 0.04, kHub.y, -0.5);
  glBegin(GL_LINES);
  glColor3f(0.85f, 0.87f, 0.9f);
  for (int deg = 0; deg < 360; deg += 30) {
    const double a = (deg + 90) * std::numbers::pi / 180, inner = deg == 0 ? kScaleRadius - 0.03 : kScaleRadius;
    glVertex3d(kHub.x + inner * std::cos(a), kHub.y + inner * std::sin(a), -0.5);
    glVertex3d(kHub.x + (kScaleRadius + 0.05) * std::cos(a), kHub.y + (kScaleRadius + 0.05) * std::sin(a), -0.5);
  }
  glEnd();
}

// The fan turned by `angle` degrees: kBlades rectangles and the hub, nearer than the stand.
void draw_fan(double angle) {
  glPushMatrix();
  glTranslated(kHub.x, kHub.y, 0);
  glRotated(angle, 0, 0, 1);
  glColor3fv(kBlade);
  for (int b = 0; b < kBlades; ++b) {
    glPushMatrix();
    glRotated(360.0 * b / kBlades, 0, 0, 1);
    cglab::shapes::rect(-kBladeHalfWidth, kBladeInner, kBladeHalfWidth, kBladeOuter);
    glPopMatrix();
  }
  glColor3f(0.3f, 0.3f, 0.34f);
  cglab::shapes::disc({0, 0, 0.1}, kHubRadius, 32);
  glPopMatrix();
}

class MotionBlur final : public cglab::accum::AccumScene {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "motion_blur",
            .section = "6.4 Accumulation Buffer: Bewegungsunschärfe, zeitliches Anti-Aliasing",
            .summary = "a rotating fan drawn at n instants within the shutter interval, averaged with glAccum",
            .variants = {{"stillstand", "speed 0: the fan stands still, one image, no glAccum", {{"speed", "0"}}},
                         {"ein_zeitpunkt",
                          "1 image at 120 degrees/s: a sharp snapshot, nothing shows that the fan turns",
                          {{"passes", "1"}}},
                         {"bewegungsunschaerfe",
                          "16 images over a shutter of 0.25 s at 120 degrees/s: the blades smear over 30 degrees, the "
                          "stand and the scale stay sharp",
                          {}},
                         {"wenige_zeitpunkte",
                          "4 images over the same 30 degrees: four separate copies of each blade",
                          {{"passes", "4"}}},
                         {"lange_belichtung",
                          "shutter 0.75 s: the blades smear over 90 degrees",
                          {{"shutter", "0.75"}, {"passes", "48"}}},
                         {"schnell",
                          "360 degrees/s: one third of a turn, the three blades blur into a disc",
                          {{"speed", "360"}, {"shutter", "0.3333"}, {"passes", "64"}}}},
            .params = {ParamSpec::number("speed", 120, -720, 720, "turning speed in degrees per second"),
                       ParamSpec::number("shutter", 0.25, 0, 2, "seconds the shutter is open, from --time on"),
                       ParamSpec::integral("passes", 16, 1, 1024, "instants (images) within the shutter interval"),
                       ParamSpec::toggle("labels", true, "the caption and the swept angle; off: the bare picture"),
                       cglab::accum::path_param()}};
  }

  // One image where nothing moves while the shutter is open.
  static int passes(const cglab::ParamValues& p) {
    return p.num("speed") != 0 && p.num("shutter") > 0 ? p.integer("passes") : 1;
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n{.depth_bits = 24};
    cglab::accum::add_needs(n, p, passes(p) > 1);
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const int n = passes(p);
    const double speed = p.num("speed"), shutter = p.num("shutter");
    glClearColor(kBackground[0], kBackground[1], kBackground[2], 1);
    cglab::use_aspect_ortho(f.width, f.height);
    glEnable(GL_DEPTH_TEST);
    if (n == 1) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      draw_static();
      draw_fan(fan_angle(speed, f.time));
    } else {
      accum_.use(f);
      glClearAccum(0, 0, 0, 0);  // 1. reset
      glClear(GL_ACCUM_BUFFER_BIT);
      for (int i = 0; i < n; ++i) {  // 2. the scene at n instants
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_static();
        draw_fan(fan_angle(speed, instant(f.time, shutter, i, n)));
        glAccum(GL_ACCUM, 1.0f / float(n));
      }
      glAccum(GL_RETURN, 1.0f);  // 3. the average into the colour buffer
    }
    glDisable(GL_DEPTH_TEST);
    passes_rendered_ = n;
    if (p.on("labels")) draw_labels(f, n, speed, n == 1 ? 0.0 : shutter);
  }

  // Error against 1024 instants (emulated) at 120 degrees/s and a 0.25 s shutter.
  void bench(cglab::BenchRunner& runner) override {
    cglab::accum::bench_passes(runner, {.depth_bits = 24, .accum_bits = 16},
                               {.reference_passes = kReferencePasses,
                                .settings = {{"labels", "off"}, {"speed", "120"}, {"shutter", "0.25"}},
                                .counts = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 64, 128, 256},
                                .series = "power_of_two",
                                .series_of = [](int n) { return (n & (n - 1)) == 0 ? 1.0 : 0.0; }});
  }

 private:
  // The angle swept while the shutter is open, as an arc just outside the scale, and the caption.
  static void draw_labels(const cglab::Frame& f, int n, double speed, double shutter) {
    const double from = fan_angle(speed, f.time), to = fan_angle(speed, f.time + shutter);
    if (from != to) {
      glColor3f(1, 0.9f, 0.3f);
      glLineWidth(2);
      glBegin(GL_LINE_STRIP);
      for (int s = 0; s <= 32; ++s) {
        const double a = (from + (to - from) * s / 32 + 90) * std::numbers::pi / 180, r = kScaleRadius + 0.08;
        glVertex2d(kHub.x + r * std::cos(a), kHub.y + r * std::sin(a));
      }
      glEnd();
      glLineWidth(1);
    }
    char title[96], detail[128];
    if (n == 1) {
      std::snprintf(title, sizeof title, "Motion Blur: %g°/s, ein Zeitpunkt, 1 Bild", speed);
      std::snprintf(detail, sizeof detail, "one instant, no glAccum");
    } else {
      std::snprintf(title, sizeof title, "Motion Blur: %g°/s, Verschluss %.3g s, %d Bilder", speed, shutter, n);
      std::snprintf(detail, sizeof detail, "yellow arc: %.3g° swept, glAccum(GL_ACCUM, 1/%d) each", to - from, n);
    }
    cglab::accum::draw_caption(f, title, detail);
  }
};

}  // namespace

CGLAB_DEMO(MotionBlur)
