#include "app/frame_runner.h"

#include <cstdlib>
#include <cstring>

#include "app/state_bracket.h"
#include "core/errors.h"
#include "toolkit/readback.h"

namespace cglab {

void configure(ParamValues& params, const Demo& demo, const Variant& variant, const Settings& overrides) {
  ParamValues next = params;
  next.reset();
  try {
    for (const auto& [name, value] : variant.preset) next.set(name, value);
  } catch (const UsageError& e) {  // the demo's own preset: its mistake, not the user's
    throw InternalError("the preset of variant " + variant.name + ": " + e.what());
  }
  apply(next, demo, overrides);
  params = next;
}

void apply(ParamValues& params, const Demo& demo, const Settings& settings) {
  ParamValues next = params;
  for (const auto& [name, value] : settings) next.set(name, value);
  demo.validate(next);
  params = next;
}

FrameRunner::FrameRunner(std::unique_ptr<Demo> demo, const ParamValues& params, const FramebufferNeeds& needs,
                         std::unique_ptr<Backend> backend, int width, int height, double time, const std::string& label)
    : label_(label),
      needs_(needs),
      backend_(std::move(backend)),
      demo_(std::move(demo)),
      frame_{params, width, height, time, load_gl(*backend_, needs)},
      bracketed_(!(std::getenv("CGLAB_TEST_UNBRACKETED_FRAMES") &&
                   std::strcmp(std::getenv("CGLAB_TEST_UNBRACKETED_FRAMES"), "1") == 0)) {
  demo_->init(frame_);
  check_gl_errors("after init of " + label_);
}

void FrameRunner::draw(double time, const std::function<void()>& before_restore) {
  frame_.time = time;
  {
    const GlStateBracket saved(bracketed_);
    glViewport(0, 0, frame_.width, frame_.height);
    // Exactly the buffers the scene asked for, to black, depth 1 and stencil 0.
    glClearColor(0, 0, 0, 1);
    glClearDepth(1);
    glClearStencil(0);
    GLbitfield mask = GL_COLOR_BUFFER_BIT;
    if (needs_.depth_bits) mask |= GL_DEPTH_BUFFER_BIT;
    if (needs_.stencil_bits) mask |= GL_STENCIL_BUFFER_BIT;
    if (needs_.accum_bits) mask |= GL_ACCUM_BUFFER_BIT;
    glClear(mask);
    demo_->draw(frame_);
    if (before_restore) before_restore();
  }
  check_gl_errors("after a frame of " + label_);
}

Image FrameRunner::read() const {
  Image image;
  {
    const GlStateBracket saved(bracketed_);
    image = read_frame(frame_.width, frame_.height);
  }
  check_gl_errors("while reading back a frame of " + label_);
  return image;
}

Metrics FrameRunner::metrics() {
  Metrics m;
  {
    const GlStateBracket saved(bracketed_);
    m = demo_->metrics(frame_);
  }
  check_gl_errors("while reading the metrics of " + label_);
  return m;
}

}  // namespace cglab
