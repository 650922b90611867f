// One demo in one context: the frame as the base prepares it (viewport, the clear of exactly the
// buffers in use), the demo draws it, GL checks it, the base reads it back. run_demo and the tests'
// demo harness both go through here.
#pragma once
#include <memory>
#include <string>

#include "app/demo.h"
#include "backends/backend.h"

namespace cglab {

// The defaults, then the variant's preset, then `overrides`; then the demo's validate().
// Throws UsageError and leaves `params` unchanged when a value or the combination is rejected.
void configure(ParamValues& params, const Demo& demo, const Variant& variant, const Settings& overrides);
// `settings` over the current values; then the demo's validate(). Throws UsageError.
void apply(ParamValues& params, const Demo& demo, const Settings& settings);

class FrameRunner {
 public:
  // Loads GL through `backend` (whose context holds `needs`) and runs the demo's init().
  FrameRunner(std::unique_ptr<Demo> demo, const ParamValues& params, const FramebufferNeeds& needs,
              std::unique_ptr<Backend> backend, int width, int height, double time, const std::string& label);

  void draw(double time);  // throws RuntimeError on a GL error
  Image read() const;      // throws RuntimeError on a GL error
  Metrics metrics();
  Backend& backend() { return *backend_; }
  const FramebufferNeeds& needs() const { return needs_; }
  const FramebufferGot& framebuffer() const { return frame_.framebuffer; }

 private:
  std::string label_;  // demo/variant, for error messages
  FramebufferNeeds needs_;
  std::unique_ptr<Backend> backend_;  // declared before demo_: the demo frees its GL objects first
  std::unique_ptr<Demo> demo_;
  Frame frame_;
};

}  // namespace cglab
