#include "gl_test_context.h"

#include "errors.h"

namespace cglab::testing {

GLTestContext::GLTestContext(int width, int height, const FramebufferNeeds& needs)
    : width_(width), height_(height) {
  std::string reasons;
  for (const auto& name : built_backends()) {
    if (!is_headless(name)) continue;
    try {
      backend_ = create_backend(name, ContextRequest{width, height, needs, "test"});
      load_gl(*backend_, needs);
      glViewport(0, 0, width, height);
      return;
    } catch (const RuntimeError& e) {
      backend_.reset();
      reasons += std::string(reasons.empty() ? "" : "; ") + e.what();
    }
  }
  throw RuntimeError("no headless backend has this framebuffer: " + reasons);
}

}  // namespace cglab::testing
