// Multisample anti-aliasing (lecture "Szenen-Anti-Aliasing", MSAA): the scene rasterised into a
// multisampled framebuffer object — coverage stored per sample, the fragment shaded once per pixel
// and its colour written to every covered sample — then resolved into framebuffer 0 by
// glBlitFramebuffer, which averages the samples of each pixel.
//
// Contract of render(): binds a framebuffer object with a multisampled RGBA8 renderbuffer
// (glRenderbufferStorageMultisample) of the frame's size, enables or disables GL_MULTISAMPLE as
// asked (disabled, every sample of a pixel gets the pixel centre's value: no anti-aliasing), calls
// draw_scene() with work() counting, resolves with glBlitFramebuffer(GL_COLOR_BUFFER_BIT,
// GL_NEAREST) into framebuffer 0 and leaves GL_MULTISAMPLE enabled (GL's default). Throws
// RuntimeError when samples exceeds GL_MAX_SAMPLES (naming both) or the buffer is incomplete.
#pragma once
#include <functional>

#include "aa/work_counter.h"
#include "backends/gl.h"

namespace cglab::aa {

// GL_MAX_SAMPLES of the current context.
int max_samples();
// Throws RuntimeError unless 1 <= samples <= max_samples(), in one line naming both.
void check_samples(int samples);

class MultisampleTarget {
 public:
  MultisampleTarget() = default;
  ~MultisampleTarget();
  MultisampleTarget(const MultisampleTarget&) = delete;
  MultisampleTarget& operator=(const MultisampleTarget&) = delete;

  void render(int width, int height, int samples, bool multisample, const std::function<void()>& draw_scene);
  // What GL made: GL_RENDERBUFFER_SAMPLES (at least the samples asked for), and the bytes of the
  // colour samples: width × height × samples × the component bits (GL_RENDERBUFFER_*_SIZE) / 8.
  int samples() const { return samples_; }
  long long bytes() const { return bytes_; }
  const WorkCounter& work() const { return work_; }

 private:
  void allocate(int width, int height, int samples);
  void release();

  GLuint framebuffer_ = 0, renderbuffer_ = 0;
  int width_ = 0, height_ = 0, asked_ = 0, samples_ = 0;
  long long bytes_ = 0;
  WorkCounter work_;
};

}  // namespace cglab::aa
