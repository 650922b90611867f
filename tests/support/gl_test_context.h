// A current GL context for unit tests that check lecture formulas against real GL pixels:
// the first headless backend whose framebuffer holds `needs`, glad loaded through it.
#pragma once
#include <memory>

#include "backends/backend.h"
#include "backends/gl.h"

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
