// A current GL context for unit tests that check lecture formulas against real GL pixels:
// the first headless backend of this build (osmesa, then egl) whose framebuffer holds `needs`
// (OSMesa makes 24 bits of a 32-bit depth request; EGL has a 32-bit config), glad loaded through it.
#pragma once
#include <memory>

#include "backend.h"
#include "gl.h"

namespace cglab::testing {

class GLTestContext {
 public:
  GLTestContext(int width, int height, const FramebufferNeeds& needs);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::unique_ptr<Backend> backend_;
};

}  // namespace cglab::testing
