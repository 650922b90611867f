// What the tests of the chapter 7 lighting demos share: the demo's LitScene after a frame (the
// spheres as drawn, with the GL state read back), the pixel at a point of the view, and a sphere's
// pixels.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "lighting/lit_demo.h"
#include "support/demo_harness.h"

namespace cglab::testing {

inline const LitScene& lit_scene(const DemoHarness& h) { return dynamic_cast<const LitDemo&>(h.demo()).scene(); }

// The variant's text as info() gives it, for tests that its numbers are the parameters'.
inline std::string variant_text(const DemoHarness& h, const std::string& variant) {
  for (const Variant& v : h.demo().info().variants) {
    if (v.name == variant) return v.meaning;
  }
  throw RuntimeError("no variant " + variant);
}

// Whether `text` contains `part`, for EXPECT_TRUE with both in the message.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// No checked sphere pixel of any of `variants` has a channel at 255 (saturated_pixels 0, over more
// than `min_pixels` checked pixels), lit with each of `shadings`: nothing the lesson shows clips.
template <typename DemoClass>
void expect_nothing_clips(std::initializer_list<const char*> variants, std::initializer_list<const char*> shadings,
                          int width, int height, double min_pixels = 5000) {
  for (const char* variant : variants) {
    for (const char* shading : shadings) {
      DemoHarness h(std::make_unique<DemoClass>(), variant, {{"shading", shading}}, width, height);
      h.draw();
      EXPECT_GT(h.metric("reference_pixels"), min_pixels) << variant << ", shading " << shading;
      EXPECT_EQ(h.metric("saturated_pixels"), 0) << variant << ", shading " << shading;
    }
  }
}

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

// Calls visit(x, y, pixel) for every pixel, with the view point of its centre.
inline void for_each_pixel(const Image& frame, const OrthoView& view,
                           const std::function<void(double x, double y, const std::uint8_t*)>& visit) {
  for (int py = 0; py < frame.height; ++py) {
    for (int px = 0; px < frame.width; ++px) {
      visit(view.left + (px + 0.5) / frame.width * (view.right - view.left),
            view.top - (py + 0.5) / frame.height * (view.top - view.bottom), frame.pixel(px, py));
    }
  }
}

// Whether the view point (x, y) lies within `fraction` of the sphere's radius of its centre.
inline bool on_sphere(const SphereProbe& sphere, double x, double y, double fraction) {
  return std::hypot(x - sphere.centre.x, y - sphere.centre.y) <= fraction * sphere.radius;
}

// Calls visit(pixel) for every pixel whose centre lies within `fraction` of the sphere's radius.
inline void for_each_sphere_pixel(const Image& frame, const OrthoView& view, const SphereProbe& sphere, double fraction,
                                  const std::function<void(const std::uint8_t*)>& visit) {
  for_each_pixel(frame, view, [&](double x, double y, const std::uint8_t* p) {
    if (on_sphere(sphere, x, y, fraction)) visit(p);
  });
}

// The sphere's brightest pixel (largest channel sum) within 90% of its radius: its colour and the
// view point of its centre (the first such pixel, top row first).
struct BrightestPixel {
  std::array<int, 3> rgb{0, 0, 0};
  double x = 0, y = 0;
};
inline BrightestPixel brightest(const Image& frame, const OrthoView& view, const SphereProbe& sphere) {
  BrightestPixel best;
  for_each_pixel(frame, view, [&](double x, double y, const std::uint8_t* p) {
    if (on_sphere(sphere, x, y, 0.9) && p[0] + p[1] + p[2] > best.rgb[0] + best.rgb[1] + best.rgb[2]) {
      best = {{p[0], p[1], p[2]}, x, y};
    }
  });
  return best;
}
inline std::array<int, 3> brightest_pixel(const Image& frame, const OrthoView& view, const SphereProbe& sphere) {
  return brightest(frame, view, sphere).rgb;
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
