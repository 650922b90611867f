// What the tests of the chapter 7 lighting demos share: the demo's LitScene after a frame (the
// spheres as drawn, with the GL state read back), the pixel at a point of the view, and a sphere's
// pixels.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "lighting/lit_demo.h"
#include "support/demo_harness.h"

namespace cglab::testing {

inline const LitScene& lit_scene(const DemoHarness& h) { return dynamic_cast<const LitDemo&>(h.demo()).scene(); }

// The pixel whose area contains the view point (x, y).
inline const std::uint8_t* pixel_at(const Image& frame, const OrthoView& view, double x, double y) {
  const int px = std::clamp(int((x - view.left) / (view.right - view.left) * frame.width), 0, frame.width - 1);
  const int py = std::clamp(int((view.top - y) / (view.top - view.bottom) * frame.height), 0, frame.height - 1);
  return frame.pixel(px, py);
}

// The pixel of a sphere at (u, v) of its radius from its centre, as the view shows it.
inline const std::uint8_t* sphere_pixel(const Image& frame, const OrthoView& view, const SphereProbe& sphere, double u,
                                        double v) {
  return pixel_at(frame, view, sphere.centre.x + u * sphere.radius, sphere.centre.y + v * sphere.radius);
}

// Calls visit(pixel) for every pixel whose centre lies within `fraction` of the sphere's radius.
inline void for_each_sphere_pixel(const Image& frame, const OrthoView& view, const SphereProbe& sphere, double fraction,
                                  const std::function<void(const std::uint8_t*)>& visit) {
  for (int py = 0; py < frame.height; ++py) {
    for (int px = 0; px < frame.width; ++px) {
      const double x = view.left + (px + 0.5) / frame.width * (view.right - view.left);
      const double y = view.top - (py + 0.5) / frame.height * (view.top - view.bottom);
      if (std::hypot(x - sphere.centre.x, y - sphere.centre.y) <= fraction * sphere.radius) visit(frame.pixel(px, py));
    }
  }
}

// The sphere's brightest pixel (largest channel sum) within 90% of its radius.
inline std::array<int, 3> brightest_pixel(const Image& frame, const OrthoView& view, const SphereProbe& sphere) {
  std::array<int, 3> best{0, 0, 0};
  for_each_sphere_pixel(frame, view, sphere, 0.9, [&](const std::uint8_t* p) {
    if (p[0] + p[1] + p[2] > best[0] + best[1] + best[2]) best = {p[0], p[1], p[2]};
  });
  return best;
}

// Light pixels (green > 100) in the band from 0.04 to 0.12 below a sphere, as wide as the sphere:
// where LitScene::label puts its name.
inline int label_pixels_below(const Image& frame, const OrthoView& view, const SphereProbe& sphere) {
  const double step = (view.top - view.bottom) / frame.height / 2;
  int lit = 0;
  for (double y = sphere.centre.y - sphere.radius - 0.04; y > sphere.centre.y - sphere.radius - 0.12; y -= step) {
    for (double x = sphere.centre.x - sphere.radius; x < sphere.centre.x + sphere.radius; x += step) {
      lit += pixel_at(frame, view, x, y)[1] > 100;
    }
  }
  return lit;
}

}  // namespace cglab::testing
