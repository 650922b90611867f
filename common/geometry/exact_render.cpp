#include "geometry/exact_render.h"

#include <algorithm>
#include <cmath>

namespace cglab {

ExactFrame::ExactFrame(int width, int height, const glm::dvec3& background)
    : width_(width), height_(height), colour_(size_t(width) * height, background), covered_(size_t(width) * height) {}

void ExactFrame::render(const Surface& surface, const glm::dmat4& projection, const glm::dmat4& modelview,
                        const lighting::LightingState& state, const Viewport& viewport) {
  const glm::dmat4 unproject = glm::inverse(projection);
  const glm::dmat4 to_object = glm::inverse(modelview);
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(modelview)));
  for (int row = 0; row < viewport.height; ++row) {
    for (int column = 0; column < viewport.width; ++column) {
      // The pixel centre in normalized device coordinates, on the near and the far plane.
      const double ndc_x = (column + 0.5) / viewport.width * 2 - 1, ndc_y = (row + 0.5) / viewport.height * 2 - 1;
      const glm::dvec4 near = unproject * glm::dvec4(ndc_x, ndc_y, -1, 1),
                       far = unproject * glm::dvec4(ndc_x, ndc_y, 1, 1);
      const glm::dvec3 eye_near = glm::dvec3(near) / near.w, eye_far = glm::dvec3(far) / far.w;
      const glm::dvec3 origin(to_object * glm::dvec4(eye_near, 1));
      const glm::dvec3 direction(to_object * glm::dvec4(eye_far - eye_near, 0));
      const auto hit = surface.intersect({origin, direction});
      if (!hit) continue;
      const int x = viewport.x + column, y = height_ - 1 - (viewport.y + row);
      if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
      const glm::dvec3 position(modelview * glm::dvec4(hit->point, 1));
      const glm::dvec3 normal = glm::normalize(normal_matrix * hit->normal);
      const bool front = glm::dot(normal, eye_far - eye_near) < 0;
      colour_[index(x, y)] = glm::dvec3(lighting::evaluate(state, {position, normal, front}));
      covered_[index(x, y)] = 1;
    }
  }
}

bool frame_covers(const std::uint8_t* frame_pixel, const std::array<std::uint8_t, 3>& background) {
  return frame_pixel[0] != background[0] || frame_pixel[1] != background[1] || frame_pixel[2] != background[2];
}

double pixel_error_lsb(const std::uint8_t* frame_pixel, const glm::dvec3& exact_colour) {
  double largest = 0;
  for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(frame_pixel[c] - exact_colour[c] * 255));
  return largest;
}

ExactError exact_error(const Image& frame, const ExactFrame& exact, const Viewport& viewport,
                       const std::array<std::uint8_t, 3>& background) {
  ExactError error;
  double squares[2] = {0, 0};
  for (int row = 0; row < viewport.height; ++row) {
    const int y = frame.height - 1 - (viewport.y + row);
    for (int column = 0; column < viewport.width; ++column) {
      const int x = viewport.x + column;
      const std::uint8_t* got = frame.pixel(x, y);
      const bool mesh = frame_covers(got, background);
      if (!mesh && !exact.covered(x, y)) continue;
      const bool inside = mesh && exact.covered(x, y);
      RegionError& region = inside ? error.inside : error.silhouette;
      for (int c = 0; c < 3; ++c) {
        const double difference = std::abs(got[c] - exact.colour(x, y)[c] * 255);
        squares[inside ? 0 : 1] += difference * difference;
        region.max_lsb = std::max(region.max_lsb, difference);
      }
      ++region.pixels;
    }
  }
  const auto rms = [](double sum, long pixels) { return pixels ? std::sqrt(sum / (3.0 * double(pixels))) : 0; };
  error.inside.rms_lsb = rms(squares[0], error.inside.pixels);
  error.silhouette.rms_lsb = rms(squares[1], error.silhouette.pixels);
  return error;
}

}  // namespace cglab
