// A current GL context for unit tests that check lecture formulas against real GL pixels:
// the first headless backend whose framebuffer holds `needs` (or a named one), glad loaded through it.
#pragma once
#include <memory>
#include <string>

#include "backends/backend.h"
#include "backends/gl.h"

namespace cglab::testing {

class GLTestContext {
 public:
  GLTestContext(int width, int height, const FramebufferNeeds& needs);
  // The named backend's context (osmesa, egl), GL loaded; throws RuntimeError where it lacks `needs`.
  GLTestContext(const std::string& backend, int width, int height, const FramebufferNeeds& needs);
  const FramebufferGot& framebuffer() const { return got_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::unique_ptr<Backend> backend_;
  FramebufferGot got_;
};

}  // namespace cglab::testing
