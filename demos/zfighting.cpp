// zfighting — lecture 6 "Buffer-Konzepte", exercise "Was ist z-Fighting? Wann kann es auftreten?
// Was ist der Grund dafür?": two overlapping planes of different colour; the red one is drawn
// first, the green one `separation` nearer along the view axis. The depth buffer keeps the window
// depth z_w = f/(f-n)·(1 - n/d) of eye distance d in N = 2^bits - 1 steps
// (reference/depth_precision.h). Where both planes round to the same step, GL_LESS keeps the red
// plane and it shows through in stripes: z-fighting.
//
// The planes lean back by `tilt`, so the green one is nearer along a pixel's ray by s·d/D, and
// where that gap is below one depth step a pixel fights or not by where its two depths fall between
// two steps; each screen row is one such sample (common/depth/plane_pair.h: the model, the
// prediction and why the measurement depends on --size). coplanar: the green plane's corners are
// computed in float arithmetic, a hair off the red plane. view=plot measures the smallest clean
// separation by rendering and bisection against the prediction; --bench does it through fresh
// contexts for each depth bit count (32 bits need EGL: --backend egl --set depth_bits=32).
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <vector>

#include "app/demo.h"
#include "core/errors.h"
#include "depth/plane_pair.h"
#include "reference/depth_precision.h"
#include "toolkit/plot.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

using cglab::zfighting::number;
using cglab::zfighting::PlanePair;
namespace zf = cglab::zfighting;
constexpr int kDepthBits[] = {16, 24, 32};

// The scene of the lesson: a perspective with near and far, the depth test, two planes.
void draw_planes(const PlanePair& s, double aspect) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double top = s.near * std::tan(zf::kFovY / 2);
  glFrustum(-top * aspect, top * aspect, -top, top, s.near, s.far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);  // a tie keeps what was drawn first: the red plane
  glBegin(GL_QUADS);
  glColor3f(0.85f, 0.22f, 0.18f);  // red, farther, drawn first
  for (const auto& [u, v] : {std::pair{-1.0, -1.0}, {zf::kOverlap, -1.0}, {zf::kOverlap, 1.0}, {-1.0, 1.0}}) {
    const glm::dvec3 e = s.point(u, v, 0);
    glVertex3d(e.x, e.y, e.z);
  }
  glColor3f(0.25f, 0.78f, 0.32f);  // green, `separation` nearer
  for (const auto& [u, v] : {std::pair{-zf::kOverlap, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-zf::kOverlap, 1.0}}) {
    const glm::dvec3 e = s.point(u, v, s.separation, s.single_precision);
    glVertex3d(e.x, e.y, e.z);
  }
  glEnd();
  glDisable(GL_DEPTH_TEST);
}

// What is what: the planes' colours and, where the separation stops spanning one depth step, white
// marks at both edges of that row.
void draw_labels(const PlanePair& s, int bits, int width, int height) {
  const int font = std::max(10, height / 24), line = cglab::text::ascent(font) + cglab::text::descent(font);
  const double d = s.resolved_up_to(bits), y = std::floor(s.row_at_depth(d, height));
  const bool marked = s.tilt > 0 && d > s.nearest() && d < s.farthest();
  const std::string green = s.separation > 0     ? number(s.separation) + " nearer"
                            : s.single_precision ? "same plane, float corners"
                                                 : "the same plane";
  const std::string lines[] = {s.separation > 0 ? "red: farther, drawn first" : "red: drawn first", "green: " + green,
                               marked ? "above the white marks: gap < 1 depth step" : ""};
  const glm::vec3 colours[] = {{0.95f, 0.4f, 0.35f}, {0.4f, 0.9f, 0.45f}, {1, 1, 1}};
  for (int i = 0; i < 3; ++i) {
    cglab::text::draw(lines[i], 4, height - 4 - cglab::text::ascent(font) - i * line,
                      {.pixels = font, .r = colours[i].r, .g = colours[i].g, .b = colours[i].b});
  }
  if (!marked) return;
  cglab::use_pixel_ortho(width, height);
  glColor3f(1, 1, 1);
  glRectd(0, y, 8, y + 2);
  glRectd(width - 8, y, width, y + 2);
}

// Measured clean separations (white dots) over the predicted ones for 16, 24 and 32 bits, log-log.
void draw_plot(const PlanePair& scene, int bits, const std::vector<glm::dvec2>& measured, int width, int height) {
  cglab::plot::Plot chart({0, 0, width, height}, {.title = "far / near", .min = 10, .max = 1e6, .log10 = true},
                          {.title = "smallest clean separation / distance", .min = 1e-8, .max = 1, .log10 = true},
                          std::max(10, height / 24));
  chart.draw_axes();
  const glm::vec3 colours[] = {{1.0f, 0.6f, 0.1f}, {0.2f, 0.85f, 1.0f}, {1.0f, 0.3f, 0.9f}};
  for (int i = 0; i < 3; ++i) {
    chart.line(zf::predicted_curve(scene, kDepthBits[i], height), colours[i], kDepthBits[i] == bits ? 3.0f : 1.0f,
               "predicted, " + std::to_string(kDepthBits[i]) + " bits");
  }
  chart.points(measured, {1, 1, 1}, std::max(5.0f, height / 50.0f), "measured, " + std::to_string(bits) + " bits");
  chart.draw_legend(cglab::plot::Corner::top_left);
}

class ZFighting final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    // near_coplanar (separation 0.001, 16 bits, near 1, far 100, distance 10, tilt 60): up to which eye
    // distance the gap spans one step, and where the first red row lies at the goldens' size and at
    // the window's default size.
    const PlanePair near_coplanar{.near = 1,
                                  .far = 100,
                                  .distance = 10,
                                  .separation = 0.001,
                                  .tilt = std::numbers::pi / 3,
                                  .single_precision = false};
    const std::string resolved = number(near_coplanar.resolved_up_to(16));
    const std::string first_red = number(near_coplanar.nearest_tie(16, 256)) + " at 256x256, " +
                                  number(near_coplanar.nearest_tie(16, 512)) + " at 512x512";
    return {
        .name = "zfighting",
        .section = "6 Buffer-Konzepte: Depth Buffer, z-Fighting",
        .summary =
            "two (nearly) coplanar planes of different colour fight where the depth buffer cannot tell them apart",
        .variants =
            {{"coplanar",
              "the same plane twice, the green one's corners computed in float arithmetic (24 bits): a hair off, "
              "less than a depth step; each row ties (red, drawn first, stays) or not: stripes of both colours",
              {{"corners", "float"}, {"depth_bits", "24"}}},
             {"near_coplanar",
              "separation 0.001 (16 bits, near 1, far 100): at least one depth step nearer up to eye distance " +
                  resolved + "; beyond, rows whose depths round to one step show red, the first at " + first_red +
                  " (each row is one sample)",
              {{"separation", "0.001"}}},
             {"separated",
              "separation 0.02: more than one depth step in every row, the green plane wins",
              {{"separation", "0.02"}}},
             {"small_near",
              "the same separation with near 0.05: f/n = 2000 makes the steps 20 times larger, it fights again",
              {{"separation", "0.02"}, {"near", "0.05"}}},
             {"small_near_24bit",
              "near 0.05 with a 24-bit depth buffer: 256 times finer steps, clean again",
              {{"separation", "0.02"}, {"near", "0.05"}, {"depth_bits", "24"}}},
             {"plot",
              "16 bits: the measured smallest clean separation (white dots) against the prediction (lines), log-log",
              {{"view", "plot"}}},
             {"plot_24bit", "the plot for a 24-bit depth buffer", {{"view", "plot"}, {"depth_bits", "24"}}}},
        .params = {ParamSpec::number("near", 1, 0, 1000, "glFrustum near plane distance (> 0)"),
                   ParamSpec::number("far", 100, 0, 1e6, "glFrustum far plane distance (> near)"),
                   ParamSpec::number("distance", 10, 0.01, 1e5, "eye distance of the planes' centre"),
                   ParamSpec::number("separation", 0, 0, 1e4, "how much nearer to the eye the green plane is"),
                   ParamSpec::number("tilt", 60, 0, 80, "degrees the planes lean back (0: facing the eye)"),
                   ParamSpec::choice("corners", "double", {{"double", 0}, {"float", 1}},
                                     "the green plane's corners computed in double or in float arithmetic"),
                   ParamSpec::choice("depth_bits", "16", {{"16", 16}, {"24", 24}, {"32", 32}},
                                     "bits of the depth buffer (32: EGL only; OSMesa offers 16 and 24)"),
                   ParamSpec::choice("view", "scene", {{"scene", 0}, {"plot", 1}},
                                     "the planes, or the measured-versus-predicted plot")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    return {.depth_bits = p.choice_value("depth_bits")};
  }

  void validate(const cglab::ParamValues& p) const override {
    const std::string error = PlanePair::from(p).error(p.choice_value("depth_bits"));
    if (!error.empty()) throw cglab::UsageError(error);
  }
  // The lesson is the bit count, so a context with more bits than asked is no substitute. (A window
  // refuses a live change of depth_bits: it keeps the buffers it was created with.)
  void init(const cglab::Frame& f) override {
    const int bits = f.params.choice_value("depth_bits");
    if (f.framebuffer.depth_bits != bits) {
      throw cglab::RuntimeError("depth_bits=" + std::to_string(bits) + " asked, but this context has " +
                                std::to_string(f.framebuffer.depth_bits) +
                                " depth bits (OSMesa offers 16 and 24, EGL 16, 24 and 32)");
    }
  }

  void draw(const cglab::Frame& f) override {
    const PlanePair scene = PlanePair::from(f.params);
    if (f.params.text("view") == "scene") {
      draw_planes(scene, double(f.width) / f.height);
      draw_labels(scene, f.params.choice_value("depth_bits"), f.width, f.height);
      return;
    }
    const std::vector<glm::dvec2>& measured = measured_points(f);  // rendered once per parameter set
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_plot(scene, f.params.choice_value("depth_bits"), measured, f.width, f.height);
  }

  // The scene: which share of the visible overlap shows red, the prediction at this frame size, up to
  // which eye distance the separation spans one step, where the nearest red row is and where the
  // model predicts it (each left out where there is none: --json has numbers only).
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const PlanePair s = PlanePair::from(f.params);
    const int bits = f.framebuffer.depth_bits;
    cglab::Metrics m{{"depth_bits", bits}, {"predicted_separation", s.predicted_separation(bits, f.height)}};
    if (f.params.text("view") != "scene") return m;
    const zf::Overlap o = zf::look_at(cglab::read_frame(f.width, f.height), s);
    m.insert(m.end(), {{"fighting_fraction", o.fighting_fraction()},
                       {"visible_fraction", o.visible_fraction()},
                       {"resolved_up_to_eye_distance", s.resolved_up_to(bits)}});
    if (!std::isnan(o.nearest_red_depth)) m.emplace_back("nearest_red_eye_distance", o.nearest_red_depth);
    if (const double tie = s.nearest_tie(bits, f.height); !std::isnan(tie) && !s.single_precision) {
      m.emplace_back("predicted_nearest_red_eye_distance", tie);
    }
    return m;
  }

  // The numerical stress test: for far = 100 and near = 1 .. 0.001, for every depth bit count the
  // backend gives, the measured smallest clean separation against the prediction and the
  // first-order Δz at the far edge. Each row times the render at the prediction and counts the red
  // pixels left in its overlap (0: the prediction holds); the error column is against itself.
  void bench(cglab::BenchRunner& runner) override {
    for (int bits : kDepthBits) {
      if (!runner.backend_offers({.depth_bits = bits})) {
        std::cerr << "zfighting: this backend has no " << bits << "-bit depth buffer, skipped\n";
        continue;
      }
      for (double near : {1.0, 0.1, 0.01, 0.001}) {
        const cglab::Settings base{{"corners", "double"}, {"depth_bits", std::to_string(bits)}, {"near", number(near)}};
        const auto render = [&](const PlanePair& s) {
          cglab::Settings with = base;
          with.emplace_back("separation", number(s.separation));
          return runner.measure(with);
        };
        PlanePair scene{near, 100, 10, 0, 60 * std::numbers::pi / 180, false};
        const int height = render(scene).image.height;
        scene.separation = scene.predicted_separation(bits, height);
        const cglab::BenchSample at = render(scene);
        const double measured = zf::measured_separation(scene, bits, height, [&](auto& s) { return render(s).image; });
        runner.row("near", number(near), at, at.image,
                   {{"depth_bits", bits},
                    {"measured_separation", measured},
                    {"predicted_separation", scene.separation},
                    {"first_order_step", cglab::depth::first_order_step(scene.farthest(), near, 100, bits)},
                    {"red_pixels_at_predicted", double(zf::look_at(at.image, scene).red)}});
      }
    }
  }

 private:
  // The plot's measured points (far/near, smallest clean separation / distance) for far/near from
  // 10^1.5 to 10^6, rendered in this context for the first frame of a parameter set and frame
  // size, then kept (a window redraws 60 times a second).
  const std::vector<glm::dvec2>& measured_points(const cglab::Frame& f) {
    std::map<std::string, std::string> key = f.params.all();
    key["size"] = std::to_string(f.width) + "x" + std::to_string(f.height);
    if (key == measured_for_) return measured_;
    measured_for_ = key;
    measured_ = zf::measured_curve(PlanePair::from(f.params), f.params.choice_value("depth_bits"), f.height,
                                   [&](const PlanePair& p) {
                                     glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                                     draw_planes(p, double(f.width) / f.height);
                                     return cglab::read_frame(f.width, f.height);
                                   });
    return measured_;
  }

  std::map<std::string, std::string> measured_for_;  // the parameters and size of measured_
  std::vector<glm::dvec2> measured_;
};

}  // namespace

CGLAB_DEMO(ZFighting)
