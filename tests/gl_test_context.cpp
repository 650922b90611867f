#include "gl_test_context.h"

#include "errors.h"

namespace cglab::testing {

GLTestContext::GLTestContext(int width, int height, const FramebufferNeeds& needs)
    : width_(width), height_(height) {
  for (const auto& name : built_backends()) {
    if (!is_headless(name)) continue;
    backend_ = create_backend(name, ContextRequest{width, height, needs, "test"});
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(backend_->proc_loader()))) {
      throw RuntimeError("glad could not load GL");
    }
    glViewport(0, 0, width, height);
    return;
  }
  throw RuntimeError("no headless backend");
}

}  // namespace cglab::testing
