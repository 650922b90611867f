// zfighting — lecture 6 "Buffer-Konzepte", exercise "Was ist z-Fighting? Wann kann es auftreten?
// Was ist der Grund dafür?": two overlapping planes of different colour, the green one `separation`
// nearer to the eye than the red one. The depth buffer stores a window depth with depth_bits bits,
// and that depth is not linear in the eye distance z:
//     d(z) = f/(f-n) * (1 - n/z)        so one step of 2^-bits in d is   Δz ≈ z²·(f-n) / (f·n·2^bits).
// Where the separation is below Δz both planes land on the same stored depth and the depth test
// cannot tell them apart: the red plane shows through in stripes and speckles (z-fighting). Δz grows
// with z² and with f/n, so a small near plane, a far-away surface or few depth bits make it fight.
//
// The planes are tilted (a floor seen at an angle), so their depth sweeps many depth steps: the far
// part fights first. view=plot measures, by rendering and a bisection over the separation, the
// smallest separation at which no red pixel is left, for far/near from 10^1.5 to 10^6, and draws it
// (white dots) over the predicted Δz at the planes' far edge for 16, 24 and 32 bits (orange, cyan,
// magenta lines; the context's own bit depth thick). Axes: log10(far/near) 1..6 to the right,
// log10(separation/distance) -8..0 upwards, one grid line per decade. The 32-bit plot needs EGL:
//   zfighting --backend egl --variant plot --set depth_bits=32 --out plot32.png
// --bench runs the same sweep through fresh contexts for every depth bit count the backend gives.
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "app/demo.h"
#include "core/errors.h"
#include "reference/depth_precision.h"
#include "toolkit/readback.h"
#include "toolkit/view.h"

namespace {

constexpr double kFovY = 45 * std::numbers::pi / 180;
constexpr double kHalfWidth = 0.25;  // plane half-size, in units of the distance
constexpr double kHalfHeight = 0.45;
constexpr double kOverlap = 0.4;  // the planes overlap for u in [-kOverlap, kOverlap]

// The two planes as the parameters place them. Plane coordinates (u, v) run over [-1, 1]; v > 0 recedes.
struct PlanePair {
  double near, far, distance, separation, tilt;  // tilt in radians: 0 faces the eye
  double nearest() const { return distance - kHalfHeight * distance * std::sin(tilt); }
  double farthest() const { return distance + kHalfHeight * distance * std::sin(tilt); }
};

PlanePair plane_pair(const cglab::ParamValues& p) {
  return {p.num("near"), p.num("far"), p.num("distance"), p.num("separation"), p.num("tilt") * std::numbers::pi / 180};
}

// Where fighting shows first: at the planes' far edge, the first-order depth step there.
double predicted_separation(const PlanePair& s, int bits) {
  return cglab::depth::first_order_step(s.farthest(), s.near, s.far, bits);
}

struct Eye {
  double x, y, z;
};

// The eye-space point of plane coordinates (u, v), moved `toward_eye` along the view axis.
Eye plane_point(const PlanePair& s, double u, double v, double toward_eye) {
  const double w = kHalfWidth * s.distance, h = kHalfHeight * s.distance;
  return {u * w, v * h * std::cos(s.tilt), -(s.distance + v * h * std::sin(s.tilt)) + toward_eye};
}

void plane_quad(const PlanePair& s, double u0, double u1, double toward_eye) {
  for (const auto& [u, v] : {std::pair{u0, -1.0}, {u1, -1.0}, {u1, 1.0}, {u0, 1.0}}) {
    const Eye e = plane_point(s, u, v, toward_eye);
    glVertex3d(e.x, e.y, e.z);
  }
}

// The scene of the lesson: a perspective with near and far, the depth test, two planes.
void draw_planes(const PlanePair& s, double aspect) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double top = s.near * std::tan(kFovY / 2);
  glFrustum(-top * aspect, top * aspect, -top, top, s.near, s.far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);  // a tie keeps what was drawn first: the red plane
  glBegin(GL_QUADS);
  glColor3f(0.85f, 0.22f, 0.18f);  // red, farther, drawn first
  plane_quad(s, -1, kOverlap, 0);
  glColor3f(0.25f, 0.78f, 0.32f);  // green, `separation` nearer
  plane_quad(s, -kOverlap, 1, s.separation);
  glEnd();
  glDisable(GL_DEPTH_TEST);
}

struct Pixel {
  double x, y;  // window coordinates, y up
};

Pixel project(const Eye& e, double aspect, int width, int height) {
  const double t = std::tan(kFovY / 2);
  return {(e.x / (-e.z * t * aspect) + 1) / 2 * width, (e.y / (-e.z * t) + 1) / 2 * height};
}

// The share of the overlap where the red plane is seen although the green one lies in front.
// Counts pixel centres at least 1.5 px inside the overlap's projection, so edge pixels never count.
double fighting_fraction(const cglab::Image& image, const PlanePair& s) {
  const double aspect = double(image.width) / image.height;
  std::vector<Pixel> corner;
  for (const auto& [u, v] : {std::pair{-kOverlap, -1.0}, {kOverlap, -1.0}, {kOverlap, 1.0}, {-kOverlap, 1.0}}) {
    corner.push_back(project(plane_point(s, u, v, 0), aspect, image.width, image.height));
  }
  long inside = 0, red = 0;
  for (int row = 0; row < image.height; ++row) {
    for (int x = 0; x < image.width; ++x) {
      const Pixel c{x + 0.5, image.height - row - 0.5};
      bool deep_inside = true;
      for (size_t i = 0; i < corner.size() && deep_inside; ++i) {
        const Pixel a = corner[i], b = corner[(i + 1) % corner.size()];
        const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);  // > 0: left of a→b
        deep_inside = cross / std::hypot(b.x - a.x, b.y - a.y) >= 1.5;
      }
      if (!deep_inside) continue;
      ++inside;
      const std::uint8_t* rgb = image.pixel(x, row);
      if (rgb[0] > rgb[1]) ++red;
    }
  }
  return inside ? double(red) / double(inside) : 0;
}

// The smallest separation whose render `fights` no more: from the prediction, double (or halve)
// until the answer changes, then bisect on a log scale. NaN when even `max_separation` fights.
double minimal_separation(double predicted, double max_separation, const std::function<bool(double)>& fights) {
  double lo = std::min(predicted, max_separation), hi = lo;
  if (fights(lo)) {
    do {
      lo = hi;
      hi = std::min(2 * hi, max_separation);
      if (lo == max_separation) return NAN;
    } while (fights(hi));
  } else {
    do {
      hi = lo;
      lo /= 2;
    } while (lo > predicted / 1024 && !fights(lo));
  }
  for (int i = 0; i < 10; ++i) {
    const double mid = std::sqrt(lo * hi);
    (fights(mid) ? lo : hi) = mid;
  }
  return hi;
}

// The largest separation the scene has room for: the green plane stays behind the near plane.
double room_for_separation(const PlanePair& s) { return (s.nearest() - s.near) * 0.999; }

// Renders the planes in the current context and tells whether any red pixel is left in the overlap.
bool fights_here(const PlanePair& s, int width, int height) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_planes(s, double(width) / height);
  return fighting_fraction(cglab::read_frame(width, height), s) > 0;
}

constexpr int kDepthBits[] = {16, 24, 32};

// log10(far/near) of the measured points: 1.5 to 6 in half decades.
std::vector<double> plot_ratios() {
  std::vector<double> r;
  for (double l = 1.5; l <= 6.0; l += 0.5) r.push_back(l);
  return r;
}

// Where the plot puts a point: log10(far/near) 1..6 across, log10(separation/distance) -8..0 up.
struct PlotArea {
  double left, bottom, width, height;  // pixels
  double x(double log_ratio) const { return left + (log_ratio - 1) / 5 * width; }
  double y(double separation, double distance) const {
    return bottom + (std::log10(separation / distance) + 8) / 8 * height;
  }
};

// Decade labels in seven segments (bit 0 = top, then clockwise, bit 6 = middle): no font needed.
void draw_label(const std::string& text, double right, double bottom, double size) {
  static const int kDigits[] = {0x3F, 0x06, 0x5B, 0x4F, 0x66, 0x6D, 0x7D, 0x07, 0x7F, 0x6F};
  static const double kSegments[7][4] = {{0, 2, 1, 2}, {1, 2, 1, 1}, {1, 1, 1, 0}, {0, 0, 1, 0},
                                         {0, 0, 0, 1}, {0, 1, 0, 2}, {0, 1, 1, 1}};
  const double w = size / 2, advance = size * 0.8;
  double x = right - advance * text.size();
  glBegin(GL_LINES);
  for (char c : text) {
    const int mask = c == '-' ? 0x40 : kDigits[c - '0'];
    for (int i = 0; i < 7; ++i) {
      if (!(mask & (1 << i))) continue;
      glVertex2d(x + kSegments[i][0] * w, bottom + kSegments[i][1] * w);
      glVertex2d(x + kSegments[i][2] * w, bottom + kSegments[i][3] * w);
    }
    x += advance;
  }
  glEnd();
}

// A log-log plot: measured minimal separations (white) over the predicted Δz for 16/24/32 bits.
void draw_plot(const PlanePair& scene, int bits, const std::vector<std::pair<double, double>>& measured, int width,
               int height) {
  cglab::use_pixel_ortho(width, height);
  const double label = std::max(6.0, height / 28.0);
  const PlotArea area{label * 3, label * 2, width - label * 3.6, height - label * 2.6};
  glLineWidth(1);
  glColor3f(0.3f, 0.3f, 0.3f);  // one grid line per decade
  glBegin(GL_LINES);
  for (int x = 1; x <= 6; ++x) {
    glVertex2d(area.x(x), area.bottom);
    glVertex2d(area.x(x), area.bottom + area.height);
  }
  for (int y = -8; y <= 0; ++y) {
    glVertex2d(area.left, area.y(std::pow(10.0, y), 1));
    glVertex2d(area.left + area.width, area.y(std::pow(10.0, y), 1));
  }
  glEnd();
  glColor3f(0.8f, 0.8f, 0.8f);
  for (int x = 1; x <= 6; ++x) draw_label(std::to_string(x), area.x(x) + label * 0.4, label * 0.5, label);
  for (int y = -8; y <= 0; ++y) {
    draw_label(std::to_string(y), area.left - label * 0.5, area.y(std::pow(10.0, y), 1) - label / 2, label);
  }
  const float colours[][3] = {{1.0f, 0.6f, 0.1f}, {0.2f, 0.85f, 1.0f}, {1.0f, 0.3f, 0.9f}};
  for (int i = 0; i < 3; ++i) {
    glLineWidth(kDepthBits[i] == bits ? 3.0f : 1.0f);
    glColor3fv(colours[i]);
    glBegin(GL_LINE_STRIP);
    for (double l = 1; l <= 6.001; l += 0.05) {
      PlanePair s = scene;
      s.near = s.far / std::pow(10.0, l);
      glVertex2d(area.x(l), area.y(predicted_separation(s, kDepthBits[i]), s.distance));
    }
    glEnd();
  }
  glLineWidth(1);
  glPointSize(std::max(4.0f, float(height) / 40));
  glColor3f(1, 1, 1);
  glBegin(GL_POINTS);
  for (const auto& [log_ratio, separation] : measured)
    glVertex2d(area.x(log_ratio), area.y(separation, scene.distance));
  glEnd();
  glPointSize(1);
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

class ZFighting final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "zfighting",
        .section = "6 Buffer-Konzepte: Depth Buffer, z-Fighting",
        .summary =
            "two (nearly) coplanar planes of different colour fight where the depth buffer cannot tell them apart",
        .variants =
            {{"coplanar", "separation 0: both planes have the same depth, the red one shows through everywhere", {}},
             {"near_coplanar",
              "separation 0.001 (16 bits, near 1): clean in front, stripes behind, where Δz = z²(f-n)/(f·n·2^16) "
              "exceeds it",
              {{"separation", "0.001"}}},
             {"separated", "separation 0.02: above Δz everywhere, the green plane wins", {{"separation", "0.02"}}},
             {"small_near",
              "the same separation with near 0.05: f/n = 2000 makes Δz 20 times larger, it fights again",
              {{"separation", "0.02"}, {"near", "0.05"}}},
             {"small_near_24bit",
              "near 0.05 with a 24-bit depth buffer: 256 times finer steps, clean again",
              {{"separation", "0.02"}, {"near", "0.05"}, {"depth_bits", "24"}}},
             {"plot",
              "16 bits: measured minimal separation (white dots) against the predicted Δz (lines), log-log",
              {{"view", "plot"}}},
             {"plot_24bit", "the plot for a 24-bit depth buffer", {{"view", "plot"}, {"depth_bits", "24"}}}},
        .params = {ParamSpec::number("near", 1, 0, 1000, "glFrustum near plane distance (> 0)"),
                   ParamSpec::number("far", 100, 0, 1e6, "glFrustum far plane distance (> near)"),
                   ParamSpec::number("distance", 10, 0.01, 1e5, "eye distance of the planes' centre"),
                   ParamSpec::number("separation", 0, 0, 1e4, "how much nearer to the eye the green plane is"),
                   ParamSpec::number("tilt", 60, 0, 80, "degrees the planes lean back (0: facing the eye)"),
                   ParamSpec::choice("depth_bits", "16", {{"16", 16}, {"24", 24}, {"32", 32}},
                                     "bits of the depth buffer (32: EGL only; OSMesa offers 16 and 24)"),
                   ParamSpec::choice("view", "scene", {{"scene", 0}, {"plot", 1}},
                                     "the planes, or the measured-versus-predicted plot")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    n.depth_bits = p.choice_value("depth_bits");
    return n;
  }

  void validate(const cglab::ParamValues& p) const override {
    const PlanePair s = plane_pair(p);
    if (s.near <= 0) throw cglab::UsageError("near must be > 0: the perspective divides by the eye distance");
    if (s.far <= s.near)
      throw cglab::UsageError("far (" + number(s.far) + ") must be greater than near (" + number(s.near) + ")");
    if (s.farthest() >= s.far) {
      throw cglab::UsageError("the planes reach to z = " + number(s.farthest()) + ", beyond far = " + number(s.far));
    }
    if (s.nearest() - s.separation <= s.near) {
      throw cglab::UsageError("the green plane comes to z = " + number(s.nearest() - s.separation) +
                              ", in front of near = " + number(s.near) + ": lower separation or tilt");
    }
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
    const int bits = f.params.choice_value("depth_bits");
    const PlanePair scene = plane_pair(f.params);
    const double aspect = double(f.width) / f.height;
    if (f.params.text("view") == "scene") {
      draw_planes(scene, aspect);
      return;
    }
    const std::vector<std::pair<double, double>>& measured = measured_points(f);  // once per parameter set
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_plot(scene, bits, measured, f.width, f.height);
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    const PlanePair s = plane_pair(f.params);
    cglab::Metrics m{{"depth_bits", f.framebuffer.depth_bits},
                     {"predicted_separation_at_far_edge", predicted_separation(s, f.framebuffer.depth_bits)}};
    if (f.params.text("view") == "scene")
      m.emplace_back("fighting_fraction", fighting_fraction(cglab::read_frame(f.width, f.height), s));
    return m;
  }

  // The numerical stress test: for far = 100 and near = 1 .. 0.001, for every depth bit count the
  // backend gives, the measured minimal separation against the prediction. Each row times the
  // render at the predicted separation; its error is against a clean render (4x the measured
  // separation, or as much as the scene has room for), so an error > 0 means the prediction fights.
  void bench(cglab::BenchRunner& runner) override {
    for (int bits : kDepthBits) {
      const std::string depth = std::to_string(bits);
      cglab::FramebufferNeeds depth_only;
      depth_only.depth_bits = bits;
      if (!runner.backend_offers(depth_only)) {
        std::cerr << "zfighting: this backend has no " << bits << "-bit depth buffer, skipped\n";
        continue;
      }
      for (double near : {1.0, 0.1, 0.01, 0.001}) {
        const cglab::Settings base{{"view", "scene"}, {"depth_bits", depth}, {"near", number(near)}, {"far", "100"}};
        auto with_separation = [&](double sep) {
          cglab::Settings s = base;
          s.emplace_back("separation", number(sep));
          return s;
        };
        PlanePair scene{near, 100, 10, 0, 60 * std::numbers::pi / 180};
        const double predicted = predicted_separation(scene, bits);
        const cglab::BenchSample at_predicted = runner.measure(with_separation(predicted));
        const double measured = minimal_separation(predicted, room_for_separation(scene), [&](double sep) {
          scene.separation = sep;
          return fighting_fraction(runner.measure(with_separation(sep)).image, scene) > 0;
        });
        const std::string knob = "min_separation depth_bits=" + depth + " near=" + number(near) + " far=100";
        if (std::isnan(measured)) {
          runner.row(knob, "measured=none predicted=" + number(predicted), at_predicted, at_predicted.image);
          continue;
        }
        const cglab::BenchSample clean =
            runner.measure(with_separation(std::min(4 * measured, room_for_separation(scene))));
        runner.row(knob,
                   "measured=" + number(measured) + " predicted=" + number(predicted) +
                       " ratio=" + number(measured / predicted),
                   at_predicted, clean.image);
      }
    }
  }

 private:
  // The plot's measured points: for each far/near ratio, the smallest separation that renders
  // without fighting, found by rendering in this context. Computed for the first frame of a
  // parameter set and frame size, then kept (a window redraws 60 times a second).
  const std::vector<std::pair<double, double>>& measured_points(const cglab::Frame& f) {
    if (measured_ && measured_->params == f.params.all() && measured_->width == f.width &&
        measured_->height == f.height) {
      return measured_->points;
    }
    const int bits = f.params.choice_value("depth_bits");
    PlotMeasurement m{f.params.all(), f.width, f.height, {}};
    for (double log_ratio : plot_ratios()) {
      PlanePair s = plane_pair(f.params);
      s.near = s.far / std::pow(10.0, log_ratio);
      const double found = minimal_separation(predicted_separation(s, bits), room_for_separation(s), [&](double sep) {
        s.separation = sep;
        return fights_here(s, f.width, f.height);
      });
      if (!std::isnan(found)) m.points.emplace_back(log_ratio, found);
    }
    measured_ = std::move(m);
    return measured_->points;
  }

  struct PlotMeasurement {
    std::map<std::string, std::string> params;
    int width, height;
    std::vector<std::pair<double, double>> points;  // log10(far/near), minimal separation
  };
  std::optional<PlotMeasurement> measured_;
};

}  // namespace

CGLAB_DEMO(ZFighting)
