#include "support/gl_test_context.h"

namespace cglab::testing {

GLTestContext::GLTestContext(int width, int height, const FramebufferNeeds& needs)
    : width_(width),
      height_(height),
      backend_(create_fitting_headless_backend(ContextRequest{width, height, needs, "test"})) {
  got_ = load_gl(*backend_, needs);
  glViewport(0, 0, width, height);
}

GLTestContext::GLTestContext(const std::string& backend, int width, int height, const FramebufferNeeds& needs)
    : width_(width), height_(height), backend_(create_backend(backend, ContextRequest{width, height, needs, "test"})) {
  got_ = load_gl(*backend_, needs);
  glViewport(0, 0, width, height);
}

}  // namespace cglab::testing
