// Runs a demo's own code in a GLTestContext, frame by frame, the way run_demo does: the variant's
// preset, then settings, validate(), a context with the demo's needs(), init(), the clear of exactly
// those buffers, draw(), the GL error check, the read-back (top row first).
//
// A test gets the demo class by including its source with the registration turned into an alias:
//   #include "demo_harness.h"
//   #undef CGLAB_DEMO
//   #define CGLAB_DEMO(DemoClass) using TheDemo = DemoClass;
//   #include "zfighting.cpp"
// (demo.h is already included, so its #pragma once keeps this CGLAB_DEMO.)
#pragma once
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "demo.h"
#include "errors.h"
#include "gl_test_context.h"
#include "image.h"

namespace cglab::testing {

class DemoHarness {
 public:
  DemoHarness(std::unique_ptr<Demo> demo, const std::string& variant, const Settings& settings, int width, int height)
      : demo_(std::move(demo)),
        info_(demo_->info()),
        params_(configured(*demo_, info_, variant, settings)),
        needs_(demo_->needs(params_)),
        context_(width, height, needs_),
        frame_{params_, width, height, 0, read_framebuffer()} {
    demo_->init(frame_);
    check_gl_errors("after init");
  }
  DemoHarness(const DemoHarness&) = delete;  // frame_ refers to params_
  DemoHarness& operator=(const DemoHarness&) = delete;

  // Changes one parameter for the next frame, as the window's panel does.
  void set(const std::string& name, const std::string& value) {
    params_.set(name, value);
    demo_->validate(params_);
  }

  Image draw(double time = 0) {
    frame_.time = time;
    glViewport(0, 0, frame_.width, frame_.height);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1);
    glClearStencil(0);
    GLbitfield mask = GL_COLOR_BUFFER_BIT;
    if (needs_.depth_bits) mask |= GL_DEPTH_BUFFER_BIT;
    if (needs_.stencil_bits) mask |= GL_STENCIL_BUFFER_BIT;
    glClear(mask);
    demo_->draw(frame_);
    check_gl_errors("after a frame");
    return read_color(frame_.width, frame_.height);
  }

  Metrics metrics() { return demo_->metrics(frame_); }
  double metric(const std::string& name) {
    for (const auto& [key, value] : metrics()) {
      if (key == name) return value;
    }
    throw RuntimeError("no metric " + name);
  }

  const ParamValues& params() const { return params_; }
  const FramebufferGot& framebuffer() const { return frame_.framebuffer; }

  static Image read_color(int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(size_t(width) * height * 3)};
    std::vector<std::uint8_t> bottom_up(image.rgb.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
    const size_t row = size_t(width) * 3;
    for (int y = 0; y < height; ++y) std::copy_n(&bottom_up[(height - 1 - y) * row], row, &image.rgb[y * row]);
    return image;
  }

 private:
  static ParamValues configured(const Demo& demo, const DemoInfo& info, const std::string& variant,
                                const Settings& settings) {
    ParamValues params(info.params);
    const auto v = std::find_if(info.variants.begin(), info.variants.end(),
                                [&](const Variant& candidate) { return candidate.name == variant; });
    if (v == info.variants.end()) throw UsageError("no variant " + variant);
    for (const auto& [name, value] : v->preset) params.set(name, value);
    for (const auto& [name, value] : settings) params.set(name, value);
    demo.validate(params);
    return params;
  }

  static FramebufferGot read_framebuffer() {
    FramebufferGot got;
    glGetIntegerv(GL_DEPTH_BITS, &got.depth_bits);
    glGetIntegerv(GL_STENCIL_BITS, &got.stencil_bits);
    GLboolean flag = GL_FALSE;
    glGetBooleanv(GL_STEREO, &flag);
    got.stereo = flag == GL_TRUE;
    glGetBooleanv(GL_DOUBLEBUFFER, &flag);
    got.double_buffered = flag == GL_TRUE;
    return got;
  }

  std::unique_ptr<Demo> demo_;
  DemoInfo info_;  // params_ points into its parameter specs
  ParamValues params_;
  FramebufferNeeds needs_;
  GLTestContext context_;
  Frame frame_;
};

}  // namespace cglab::testing
