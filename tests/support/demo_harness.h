// Runs a demo's own code frame by frame through the same FrameRunner as run_demo: the variant's preset,
// then settings, validate(), a headless context with the demo's needs(), init(), the clear of
// exactly those buffers, draw(), the GL error check, the read-back (top row first).
//
// A test gets the demo class by including its source with the registration turned into an alias:
//   #include "support/demo_harness.h"
//   #undef CGLAB_DEMO
//   #define CGLAB_DEMO(DemoClass) using TheDemo = DemoClass;
//   #include "zfighting.cpp"
// (demo.h is already included, so its #pragma once keeps this CGLAB_DEMO.)
#pragma once
#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/demo.h"
#include "app/frame_runner.h"
#include "core/errors.h"
#include "core/image.h"

namespace cglab::testing {

class DemoHarness {
 public:
  DemoHarness(std::unique_ptr<Demo> demo, const std::string& variant, const Settings& settings, int width, int height)
      : demo_(demo.get()), info_(demo->info()), params_(info_.params) {
    const auto v = std::find_if(info_.variants.begin(), info_.variants.end(),
                                [&](const Variant& candidate) { return candidate.name == variant; });
    if (v == info_.variants.end()) throw UsageError("no variant " + variant);
    configure(params_, *demo_, *v, settings);
    const FramebufferNeeds needs = demo_->needs(params_);
    runner_ = std::make_unique<FrameRunner>(
        std::move(demo), params_, needs, create_fitting_headless_backend(ContextRequest{width, height, needs, "test"}),
        width, height, 0, info_.name + "/" + variant);
  }
  DemoHarness(const DemoHarness&) = delete;  // the frame runner refers to params_
  DemoHarness& operator=(const DemoHarness&) = delete;

  // Changes one parameter for the next frame, as the window's panel does.
  void set(const std::string& name, const std::string& value) { apply(params_, *demo_, {{name, value}}); }

  // `inspect` runs at the end of the frame, while the GL state is still the one draw() set (the
  // frame runner restores it after each frame).
  Image draw(double time = 0, const std::function<void()>& inspect = {}) {
    runner_->draw(time, inspect);
    return runner_->read();
  }

  Metrics metrics() { return runner_->metrics(); }
  double metric(const std::string& name) {
    for (const auto& [key, value] : metrics()) {
      if (key == name) return value;
    }
    throw RuntimeError("no metric " + name);
  }

  const ParamValues& params() const { return params_; }
  const Demo& demo() const { return *demo_; }
  const FramebufferGot& framebuffer() const { return runner_->framebuffer(); }

 private:
  const Demo* demo_;  // owned by runner_
  DemoInfo info_;     // params_ points into its parameter specs
  ParamValues params_;
  std::unique_ptr<FrameRunner> runner_;
};

// The pixel at GL window coordinates (x, y), y up from the bottom row, of a frame read back top row first.
inline const std::uint8_t* window_pixel(const Image& image, int x, int y) {
  return image.pixel(x, image.height - 1 - y);
}

}  // namespace cglab::testing
