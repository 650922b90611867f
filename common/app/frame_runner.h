// One demo in one context: the frame as the base prepares it (viewport, the clear of exactly the
// buffers in use), the demo draws it inside a GlStateBracket (state_bracket.h), GL checks it, the
// base reads it back. The program, the batch, the window and the tests' demo harness all go through
// here, so a frame drawn after any other in the same context is the frame drawn alone.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "app/demo.h"
#include "backends/backend.h"

namespace cglab {

// The defaults, then the variant's preset, then `overrides`; then the demo's validate().
// Throws UsageError and leaves `params` unchanged when a value or the combination is rejected
// (InternalError when the variant's own preset is).
void configure(ParamValues& params, const Demo& demo, const Variant& variant, const Settings& overrides);
// `settings` over the current values; then the demo's validate(). Throws UsageError.
void apply(ParamValues& params, const Demo& demo, const Settings& settings);

class FrameRunner {
 public:
  // Loads GL through `backend` (whose context holds `needs`) and runs the demo's init(). Every frame
  // reads `params` as they are when it is drawn (the window's panel and a batch change them).
  FrameRunner(std::unique_ptr<Demo> demo, const ParamValues& params, const FramebufferNeeds& needs,
              std::unique_ptr<Backend> backend, int width, int height, double time, const std::string& label);

  // Throws RuntimeError on a GL error. `before_restore` runs after the demo's draw(), before the
  // bracket restores the state: a test reads there the GL state draw() set.
  void draw(double time, const std::function<void()>& before_restore = {});
  Image read() const;                                         // throws RuntimeError on a GL error
  Metrics metrics();                                          // throws RuntimeError on a GL error
  void relabel(const std::string& label) { label_ = label; }  // demo/variant, after a change of variant
  Backend& backend() { return *backend_; }
  const FramebufferNeeds& needs() const { return needs_; }
  const FramebufferGot& framebuffer() const { return frame_.framebuffer; }
  int width() const { return frame_.width; }
  int height() const { return frame_.height; }

 private:
  std::string label_;  // demo/variant, for error messages
  FramebufferNeeds needs_;
  std::unique_ptr<Backend> backend_;  // declared before demo_: the demo frees its GL objects first
  std::unique_ptr<Demo> demo_;
  Frame frame_;
  // Only the state-leak test's proof that it can fail turns the bracket off (environment variable
  // CGLAB_TEST_UNBRACKETED_FRAMES=1): then what a frame leaves behind reaches the next one.
  bool bracketed_;
};

}  // namespace cglab
