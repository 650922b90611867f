#include "aa/multisample.h"

#include <string>

#include "core/errors.h"

namespace cglab::aa {

int max_samples() {
  GLint n = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &n);
  return n;
}

void check_samples(int samples) {
  const int most = max_samples();
  if (samples < 1 || samples > most) {
    throw RuntimeError("samples=" + std::to_string(samples) + " is more than this context's GL_MAX_SAMPLES (" +
                       std::to_string(most) + ")");
  }
}

MultisampleTarget::~MultisampleTarget() { release(); }

void MultisampleTarget::release() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  if (renderbuffer_ != 0) glDeleteRenderbuffers(1, &renderbuffer_);
  framebuffer_ = renderbuffer_ = 0;
  width_ = height_ = asked_ = samples_ = 0;
  bytes_ = 0;
}

void MultisampleTarget::allocate(int width, int height, int samples) {
  check_samples(samples);
  release();
  glGenRenderbuffers(1, &renderbuffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  GLint got = 0, bits = 0;
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
  for (GLenum component :
       {GL_RENDERBUFFER_RED_SIZE, GL_RENDERBUFFER_GREEN_SIZE, GL_RENDERBUFFER_BLUE_SIZE, GL_RENDERBUFFER_ALPHA_SIZE}) {
    GLint b = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, component, &b);
    bits += b;
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw RuntimeError("the " + std::to_string(samples) + "-sample framebuffer object is incomplete (status " +
                       std::to_string(status) + ")");
  }
  width_ = width;
  height_ = height;
  asked_ = samples;
  samples_ = got;
  bytes_ = (long long)width * height * got * bits / 8;
}

void MultisampleTarget::render(int width, int height, int samples, bool multisample,
                               const std::function<void()>& draw_scene) {
  if (width_ != width || height_ != height || asked_ != samples) allocate(width, height, samples);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  if (multisample) {
    glEnable(GL_MULTISAMPLE);
  } else {
    glDisable(GL_MULTISAMPLE);
  }
  work_.begin();
  draw_scene();
  work_.end();
  glEnable(GL_MULTISAMPLE);
  // The resolve: each pixel of framebuffer 0 the mean of its samples.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace cglab::aa
