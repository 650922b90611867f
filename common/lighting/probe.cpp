#include "lighting/probe.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace cglab {

namespace {
// Closer than this to the terminator or a spot's edge, a normal a tenth of a degree off flips a step.
constexpr double kDiscontinuityMargin = 0.02;
// Closer than this (radians) to an opening's rim, a pixel may show either side of the mesh's rim.
constexpr double kRimMargin = 0.03;

// The point the pixel at `offset` from the centre shows: the front of the sphere, or through its
// opening the inside of the far side (a back face); none on or near the rim or in the hole.
std::optional<lighting::SurfacePoint> visible_point(const SphereProbe& sphere, const glm::dvec2& offset) {
  const double r = sphere.radius;
  const glm::dvec3 front(offset / r, std::sqrt(std::max(0.0, 1 - glm::dot(offset, offset) / (r * r))));
  if (sphere.open_degrees <= 0) return lighting::SurfacePoint{sphere.centre + r * front, front, true};
  const double open = sphere.open_degrees * std::numbers::pi / 180;
  const auto from_pole = [&](const glm::dvec3& n) {
    return std::acos(std::clamp(glm::dot(n, sphere.pole), -1.0, 1.0));
  };
  const double front_angle = from_pole(front);
  if (front_angle >= open + kRimMargin) return lighting::SurfacePoint{sphere.centre + r * front, front, true};
  if (front_angle > open - kRimMargin) return std::nullopt;
  const glm::dvec3 back(front.x, front.y, -front.z);
  if (from_pole(back) < open + kRimMargin) return std::nullopt;
  return lighting::SurfacePoint{sphere.centre + r * back, back, false};
}

}  // namespace

ReferenceError sphere_reference_error(const Image& frame, const OrthoView& view,
                                      const std::vector<SphereProbe>& spheres, double inner_fraction) {
  ReferenceError error;
  double sum_squares = 0;
  for (int py = 0; py < frame.height; ++py) {
    for (int px = 0; px < frame.width; ++px) {
      const double x = view.left + (px + 0.5) / frame.width * (view.right - view.left);
      const double y = view.top - (py + 0.5) / frame.height * (view.top - view.bottom);
      for (const SphereProbe& sphere : spheres) {
        const glm::dvec2 offset = glm::dvec2(x, y) - glm::dvec2(sphere.centre);
        if (glm::length(offset) > inner_fraction * sphere.radius) continue;
        const std::optional<lighting::SurfacePoint> point = visible_point(sphere, offset);
        if (!point || lighting::discontinuity_distance(sphere.state, *point) < kDiscontinuityMargin) break;
        const glm::dvec4 expected = lighting::evaluate(sphere.state, *point);
        const std::uint8_t* got = frame.pixel(px, py);
        if (got[0] == 255 || got[1] == 255 || got[2] == 255) ++error.saturated_pixels;
        for (int c = 0; c < 3; ++c) {
          // Against the 8-bit value a perfect renderer writes: whole LSB, as the GL tests count them.
          const double difference = std::abs(int(got[c]) - int(std::lround(expected[c] * 255)));
          error.max_lsb = std::max(error.max_lsb, difference);
          sum_squares += difference * difference;
        }
        ++error.pixels;
        break;
      }
    }
  }
  error.rms_lsb = error.pixels ? std::sqrt(sum_squares / (3.0 * double(error.pixels))) : 0;
  return error;
}

}  // namespace cglab
