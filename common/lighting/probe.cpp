#include "lighting/probe.h"

#include <algorithm>
#include <cmath>

namespace cglab {

namespace {
// Closer than this to the terminator or a spot's edge, a normal a tenth of a degree off flips a step.
constexpr double kDiscontinuityMargin = 0.02;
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
        const double r = sphere.radius;
        if (glm::length(offset) > inner_fraction * r) continue;
        const glm::dvec3 normal(offset / r, std::sqrt(std::max(0.0, 1 - glm::dot(offset, offset) / (r * r))));
        const lighting::SurfacePoint point{sphere.centre + r * normal, normal, true};
        if (lighting::discontinuity_distance(sphere.state, point) < kDiscontinuityMargin) break;
        const glm::dvec4 expected = lighting::evaluate(sphere.state, point);
        const std::uint8_t* got = frame.pixel(px, py);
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
