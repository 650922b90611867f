// Supersampling anti-aliasing (lecture "Szenen-Anti-Aliasing", SSAA): the scene rasterised at
// factor × factor sub-pixels per pixel into a framebuffer object, every sub-pixel fully rendered,
// then each pixel the mean of its sub-pixels.
//
// Contract of render(): binds a framebuffer object with an RGBA8 colour texture of
// (factor·width) × (factor·height), sets the viewport to it, calls draw_scene() (which draws in the
// frame's own coordinates, e.g. draw_flat_scene) with work() counting, then binds framebuffer 0,
// restores the frame's viewport and draws one quad whose shader (shaders/ssaa_average.frag) writes
// the mean of the factor² texels of each block, rounded once to 8 bits. The buffer is kept between
// frames of the same size and factor. Throws RuntimeError when (factor·width) or (factor·height)
// exceeds GL_MAX_TEXTURE_SIZE or the framebuffer object is incomplete. Frees its GL objects in the
// destructor (same context).
#pragma once
#include <functional>

#include "aa/work_counter.h"
#include "backends/gl.h"
#include "core/image.h"

namespace cglab::aa {

class Supersampler {
 public:
  Supersampler() = default;
  ~Supersampler();
  Supersampler(const Supersampler&) = delete;
  Supersampler& operator=(const Supersampler&) = delete;

  void render(int width, int height, int factor, const std::function<void()>& draw_scene);
  // The bytes of the sub-pixel colour buffer as GL reports it: width × height × the component bits
  // of level 0 (GL_TEXTURE_*_SIZE) / 8.
  long long bytes() const { return bytes_; }
  const WorkCounter& work() const { return work_; }
  // The sub-pixel image of the last render, top row first (for tests: its block means are the frame).
  Image read_subpixels() const;

 private:
  void allocate(int width, int height);
  void release();

  GLuint framebuffer_ = 0, texture_ = 0, program_ = 0;
  int width_ = 0, height_ = 0, factor_ = 0;  // of the sub-pixel buffer
  long long bytes_ = 0;
  WorkCounter work_;
};

}  // namespace cglab::aa
