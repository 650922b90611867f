#include "aa/supersample.h"

#include <string>

#include "core/errors.h"
#include "toolkit/readback.h"
#include "toolkit/shader.h"
#include "toolkit/shapes.h"

namespace cglab::aa {

Supersampler::~Supersampler() {
  release();
  if (program_ != 0) glDeleteProgram(program_);
}

void Supersampler::release() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  framebuffer_ = texture_ = 0;
  width_ = height_ = 0;
  bytes_ = 0;
}

void Supersampler::allocate(int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (width > max_size || height > max_size) {
    throw RuntimeError("supersampling needs a " + std::to_string(width) + "x" + std::to_string(height) +
                       " buffer; GL_MAX_TEXTURE_SIZE is " + std::to_string(max_size));
  }
  release();
  GLint bound_texture = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound_texture);
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  GLint bits = 0;
  for (GLenum component : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE}) {
    GLint b = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, component, &b);
    bits += b;
  }
  glBindTexture(GL_TEXTURE_2D, GLuint(bound_texture));
  bytes_ = (long long)width * height * bits / 8;
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw RuntimeError("the supersampling framebuffer object is incomplete (status " + std::to_string(status) + ")");
  }
  width_ = width;
  height_ = height;
}

void Supersampler::render(int width, int height, int factor, const std::function<void()>& draw_scene) {
  if (program_ == 0) program_ = load_program("accum_emulation.vert", "ssaa_average.frag");
  if (width_ != width * factor || height_ != height * factor) allocate(width * factor, height * factor);
  factor_ = factor;

  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);  // 1. every sub-pixel rendered
  glViewport(0, 0, width_, height_);
  work_.begin();
  draw_scene();
  work_.end();

  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // 2. each pixel the mean of its factor x factor sub-pixels
  glViewport(0, 0, width, height);
  GLint bound_texture = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound_texture);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "subpixels"), 0);
  glUniform1i(glGetUniformLocation(program_, "factor"), factor);
  shapes::fill_viewport();
  glUseProgram(0);
  glBindTexture(GL_TEXTURE_2D, GLuint(bound_texture));
}

Image Supersampler::read_subpixels() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  Image image = read_frame(width_, height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return image;
}

}  // namespace cglab::aa
