// depth_buffer — lecture 6 "Depth- bzw. Z-Buffer": the depth buffer holds, per pixel, the window
// depth z_w of the nearest fragment. Under glFrustum(l, r, b, t, n, f)
//
//   z_w = (f+n)/(2(f-n)) + fn/((f-n) z_e) + 1/2        (reference/depth_precision.h)
//
// which is affine in 1/z_e: most of [0, 1] is spent close to the near plane. The demo draws a
// scene, reads the depth buffer back with glReadPixels(GL_DEPTH_COMPONENT) and draws it as an
// image with glDrawPixels: raw z_w as grey, or linearised, the eye distance
// -z_e = fn / (f - z_w (f-n)) mapped from [n, f] to [0, 1]. Planes at equally spaced distances
// show equal grey steps only in the linear view; in the raw view they crowd towards white.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/demo.h"
#include "core/errors.h"
#include "reference/depth_precision.h"
#include "toolkit/readback.h"
#include "toolkit/view.h"

namespace {

constexpr float kPlaneHalfHeightNdc = 0.8f;  // the planes leave the background visible above and below

struct Frustum {
  double near, far, right, top;  // right and top at the near plane
};

Frustum frustum_of(const cglab::ParamValues& p, float aspect) {
  const double near = p.num("near");
  const double top = near * std::tan(p.num("fov_y") * std::numbers::pi / 360);
  return {near, p.num("far"), top * aspect, top};
}

// The distance of plane i of `count`, equally spaced between near and far.
double plane_distance(int i, int count, const Frustum& fr) { return fr.near + (i + 0.5) * (fr.far - fr.near) / count; }

// Plane i fills the i-th of `count` vertical strips of the screen, at its own distance.
void draw_planes(int count, const Frustum& fr) {
  for (int i = 0; i < count; ++i) {
    const double d = plane_distance(i, count, fr);
    const double scale_x = fr.right / fr.near * d, scale_y = fr.top / fr.near * d;  // NDC to eye at d
    const double left = -1 + 2.0 * i / count, right = -1 + 2.0 * (i + 1) / count;
    const float hue = float(i) / float(count);
    glColor3f(0.5f + 0.5f * std::cos(2 * float(std::numbers::pi) * hue),
              0.5f + 0.5f * std::cos(2 * float(std::numbers::pi) * (hue - 1.0f / 3)),
              0.5f + 0.5f * std::cos(2 * float(std::numbers::pi) * (hue - 2.0f / 3)));
    glBegin(GL_QUADS);
    glVertex3d(left * scale_x, -kPlaneHalfHeightNdc * scale_y, -d);
    glVertex3d(right * scale_x, -kPlaneHalfHeightNdc * scale_y, -d);
    glVertex3d(right * scale_x, kPlaneHalfHeightNdc * scale_y, -d);
    glVertex3d(left * scale_x, kPlaneHalfHeightNdc * scale_y, -d);
    glEnd();
  }
}

// The floor's tiles: 16 rows from the near plane to just before the far plane, square where that
// leaves at most 32 columns on each side of the view axis, wider where it would take more (a thin
// slab far away, a wide field of view), so the work stays bounded whatever near, far and --size.
struct FloorTiles {
  static constexpr int kRows = 16, kMaxColumns = 32;
  double depth, width;
  int columns;  // on each side of the view axis
};

FloorTiles floor_tiles(const Frustum& fr) {
  const double half_width = fr.right / fr.near * fr.far;  // the floor's half width at the far plane
  const double depth = (fr.far - fr.near) / FloorTiles::kRows;
  const double width = std::max(depth, half_width / FloorTiles::kMaxColumns);
  return {depth, width, int(std::ceil(half_width / width))};
}

// A checkered floor one unit below the eye, tiled by floor_tiles().
void draw_floor(const Frustum& fr) {
  const FloorTiles t = floor_tiles(fr);
  constexpr int kRows = FloorTiles::kRows;
  glBegin(GL_QUADS);
  for (int row = 0; row < kRows; ++row) {
    const double z0 = -fr.near - row * t.depth;
    const double z1 = row == kRows - 1 ? -fr.far + 0.001 * t.depth : z0 - t.depth;
    for (int c = -t.columns; c < t.columns; ++c) {
      if ((row + c) % 2 == 0) {
        glColor3f(0.85f, 0.85f, 0.80f);
      } else {
        glColor3f(0.25f, 0.45f, 0.70f);
      }
      glVertex3d(c * t.width, -1, z0);
      glVertex3d((c + 1) * t.width, -1, z0);
      glVertex3d((c + 1) * t.width, -1, z1);
      glVertex3d(c * t.width, -1, z1);
    }
  }
  glEnd();
}

class DepthBuffer final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "depth_buffer",
        .section = "6 Depth- bzw. Z-Buffer",
        .summary = "the depth buffer read back: raw window depth against linear eye distance under glFrustum",
        .variants =
            {{"planes_color", "8 planes at equally spaced distances between near 1 and far 10", {{"view", "color"}}},
             {"planes_raw",
              "their raw depth z_w: 0.40, 0.70, 0.82, 0.89, 0.93, 0.96, 0.98, 0.99, crowding towards white",
              {}},
             {"planes_linear", "their linearised eye distance: eight equal grey steps", {{"view", "linear"}}},
             {"planes_raw_small_near",
              "near 0.1: the first plane already has z_w 0.87, the other seven lie above 0.95",
              {{"near", "0.1"}}},
             {"floor_color", "a checkered floor from near 1 to far 10", {{"scene", "floor"}, {"view", "color"}}},
             {"floor_raw",
              "its raw depth: z_w rises evenly up the screen (it is affine in 1/z_e, as the screen row is)",
              {{"scene", "floor"}}},
             {"floor_linear",
              "its eye distance: slow near the eye, steep towards the horizon",
              {{"scene", "floor"}, {"view", "linear"}}},
             {"planes_linear_16bit",
              "near 0.1, far 1000, 16 depth bits: one step spans up to 130 units far away; "
              "the last plane (937.5, z_w 0.999993) rounds to 1, fails GL_LESS and vanishes",
              {{"view", "linear"}, {"near", "0.1"}, {"far", "1000"}, {"depth_bits", "16"}}}},
        .params = {
            ParamSpec::choice("scene", "planes", {{"planes", 0}, {"floor", 1}},
                              "equally spaced planes facing the eye, or a floor receding to the horizon"),
            ParamSpec::choice(
                "view", "raw", {{"color", 0}, {"raw", 1}, {"linear", 2}},
                "the colour buffer, raw depth z_w as grey, or the eye distance from near (black) to far (white)"),
            ParamSpec::number("near", 1, 0, 1000, "glFrustum near plane distance (> 0)"),
            ParamSpec::number("far", 10, 0, 100000, "glFrustum far plane distance (> near)"),
            ParamSpec::number("fov_y", 60, 10, 150, "vertical field of view in degrees"),
            ParamSpec::integral("planes", 8, 2, 32, "number of planes"),
            ParamSpec::choice("depth_bits", "24", {{"16", 16}, {"24", 24}, {"32", 32}}, "bits of the depth buffer")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    n.depth_bits = p.choice_value("depth_bits");
    return n;
  }

  void validate(const cglab::ParamValues& p) const override {
    if (p.num("near") <= 0) throw cglab::UsageError("near must be > 0 (glFrustum needs 0 < near < far)");
    if (p.num("far") <= p.num("near")) {
      throw cglab::UsageError("far (" + p.text("far") + ") must be greater than near (" + p.text("near") + ")");
    }
    const std::string error =
        cglab::perspective_error(p.num("near"), p.num("far"), std::tan(p.num("fov_y") * std::numbers::pi / 360));
    if (!error.empty()) throw cglab::UsageError(error);
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const Frustum fr = frustum_of(p, float(f.width) / float(f.height));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-fr.right, fr.right, -fr.top, fr.top, fr.near, fr.far);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (p.text("scene") == "planes") {
      draw_planes(p.integer("planes"), fr);
    } else {
      draw_floor(fr);
    }
    glDisable(GL_DEPTH_TEST);  // from here on the depth buffer keeps the scene's values
    if (p.text("view") == "color") return;

    // The depth buffer back to the CPU: one float z_w in [0, 1] per pixel (glReadPixels) ...
    cglab::BufferValues<float> depth = cglab::read_depth(f.width, f.height);
    if (p.text("view") == "linear") {
      for (float& z : depth.values) {
        z = float((cglab::depth::eye_distance(z, fr.near, fr.far) - fr.near) / (fr.far - fr.near));
      }
    }
    // ... and back to GL as a grey image over the whole window (glDrawPixels, GL_LUMINANCE).
    cglab::draw_grey(depth);
  }

  // The depth buffer at the centre, and for the planes the largest difference between the depth
  // read back at each plane and the projection formula, in steps of the depth buffer.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const Frustum fr = frustum_of(p, float(f.width) / float(f.height));
    const double steps = std::ldexp(1.0, f.framebuffer.depth_bits) - 1;
    const double centre = cglab::depth_at(f.width / 2, f.height / 2);
    cglab::Metrics m = {{"depth_bits", f.framebuffer.depth_bits},
                        {"raw_depth_centre", centre},
                        {"eye_distance_centre", cglab::depth::eye_distance(centre, fr.near, fr.far)}};
    if (p.text("scene") == "planes") {
      const int count = p.integer("planes");
      double worst = 0;
      for (int i = 0; i < count; ++i) {
        const int x = int((i + 0.5) * f.width / count);
        const double expected = cglab::depth::window_depth(-plane_distance(i, count, fr), fr.near, fr.far);
        worst = std::max(worst, std::abs(cglab::depth_at(x, f.height / 2) - expected) * steps);
      }
      m.emplace_back("plane_depth_formula_max_error_steps", worst);
    }
    return m;
  }

  // The frame with each depth buffer the backend offers, against the deepest one. (OSMesa accepts
  // a 32-bit request but makes 24 bits: backend_offers says no.)
  void bench(cglab::BenchRunner& runner) override {
    std::optional<cglab::BenchSample> reference;
    for (int bits : {32, 24, 16}) {
      cglab::FramebufferNeeds n;
      n.depth_bits = bits;
      if (!runner.backend_offers(n)) continue;
      const cglab::BenchSample sample = runner.measure({{"depth_bits", std::to_string(bits)}});
      if (!reference) reference = sample;
      runner.row("depth_bits", std::to_string(bits), sample, reference->image);
    }
  }
};

}  // namespace

CGLAB_DEMO(DepthBuffer)
