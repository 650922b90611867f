// Buffers read back from GL with glReadPixels, as the CPU sees them, and drawn back with
// glDrawPixels: the one place demos, metrics and tests move pixels between GL and the CPU.
//
// Contract: every function reads or writes the width × height region at the window origin (the
// demos' viewport); it sets the pixel-store parameters it needs (alignment 1, no row length or
// skips) and restores them, and the draw-back functions restore every state they change. Colour
// comes as an Image, top row first (as a PNG stores it); stencil and depth come in GL's own order,
// bottom row first, so that at(x, y) is window pixel (x, y) with y up.
#pragma once
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace cglab {

// One value per pixel of the stencil or depth buffer, bottom row first.
template <typename T>
struct BufferValues {
  int width = 0;
  int height = 0;
  std::vector<T> values;  // width * height
  const T& at(int x, int y) const { return values[static_cast<size_t>(y) * width + x]; }
  T& at(int x, int y) { return values[static_cast<size_t>(y) * width + x]; }
};

// The colour buffer (GL_RGB, 8 bits per channel), top row first.
Image read_frame(int width, int height);
// The stencil buffer (GL_STENCIL_INDEX, the low 8 bits).
BufferValues<std::uint8_t> read_stencil(int width, int height);
// The depth buffer as GL converts it to float: the window depth z_w in [0, 1].
BufferValues<float> read_depth(int width, int height);

// One pixel's stencil value, and its window depth read as GL_UNSIGNED_INT / (2^32 - 1): within
// 2^-31 of the stored value for 16-, 24- and 32-bit depth buffers, where a float read rounds to
// float precision (2^-24 near 1, coarser than a 32-bit buffer's steps).
int stencil_at(int x, int y);
double depth_at(int x, int y);

// The way back, over the region at the origin with glWindowPos2i(0, 0) and glDrawPixels, with the
// depth, stencil, alpha and scissor tests, blending and texturing off and pixel zoom 1: `image` as
// it was read (its top row at the top), and `grey` as grey levels (GL_LUMINANCE, 0 black, 1 white).
void draw_frame(const Image& image);
void draw_grey(const BufferValues<float>& grey);

}  // namespace cglab
