// The exact reference of the shading demo: the analytic surface (surface.h) lit per pixel with the
// lighting equation of reference/lighting_model.h, the same equation fixed-function GL and the
// Phong shader evaluate. It is what a perfect shading of a perfectly fine tessellation would show;
// a frame's difference from it is what the shading method and the polygon mesh lose.
//
// For each pixel centre of a viewport the ray of the projection (glOrtho's or glFrustum's matrix,
// eye coordinates) through it is moved into object coordinates by the inverse modelview matrix and
// meets the surface. The hit is lit at its eye-coordinate position with the normal transformed as
// GL transforms normals (inverse transpose of the modelview's upper 3x3, then normalised); a hit on
// the surface's inside counts as a back face. No GL calls.
#pragma once
#include <vector>

#include "core/image.h"
#include "geometry/surface.h"
#include "reference/lighting_model.h"

namespace cglab {

// glViewport's rectangle: window pixels, origin at the bottom left.
struct Viewport {
  int x, y, width, height;
};

class ExactFrame {
 public:
  // A frame of width x height pixels of `background` (RGB in [0,1]), nothing covered.
  ExactFrame(int width, int height, const glm::dvec3& background);

  // Renders `surface` into the pixels of `viewport`.
  void render(const Surface& surface, const glm::dmat4& projection, const glm::dmat4& modelview,
              const lighting::LightingState& state, const Viewport& viewport);

  // Pixel (x, y), top row first as in Image: the lit colour in [0,1], and whether the surface is there.
  const glm::dvec3& colour(int x, int y) const { return colour_[index(x, y)]; }
  bool covered(int x, int y) const { return covered_[index(x, y)] != 0; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  size_t index(int x, int y) const { return size_t(y) * width_ + x; }
  int width_, height_;
  std::vector<glm::dvec3> colour_;
  std::vector<std::uint8_t> covered_;
};

// A frame against the exact reference, in 1/255 steps over the three channels.
struct RegionError {
  double rms_lsb = 0;
  double max_lsb = 0;
  long pixels = 0;
};
struct ExactError {
  RegionError inside;      // pixels both the exact surface and the frame's mesh cover
  RegionError silhouette;  // pixels only one of them covers: the polygonal outline against the exact one
};
// Within `viewport`. The frame covers a pixel where it differs from `background` (8 bits): the
// scene must give every lit pixel some ambient light.
ExactError exact_error(const Image& frame, const ExactFrame& exact, const Viewport& viewport,
                       const std::array<std::uint8_t, 3>& background);

// Whether a frame's pixel shows the mesh: it differs from the background.
bool frame_covers(const std::uint8_t* frame_pixel, const std::array<std::uint8_t, 3>& background);

// The largest channel difference of every pixel, in 1/255 steps (the error heat map's value).
double pixel_error_lsb(const std::uint8_t* frame_pixel, const glm::dvec3& exact_colour);

}  // namespace cglab
