// The WindowSession the window backend drives: each frame through the FrameRunner, variant and
// parameter changes through the Selection (refused when they need other buffers than the window
// was created with), screenshots, and the frame kept for --out, --compare and --json.
#pragma once
#include <optional>

#include "app/frame_runner.h"
#include "app/selection.h"
#include "backends/backend.h"

namespace cglab {

class DemoWindowSession final : public WindowSession {
 public:
  DemoWindowSession(Selection& selection, FrameRunner& runner) : selection_(selection), runner_(runner) {}

  // Runs the window's event loop (WindowBackend::run) for `frames` frames from animation `time`.
  void run(int frames, double time);

  // After run(): the frame kept last (before the panel covered it), its metrics, and the render
  // time of the last frame drawn.
  const std::optional<Image>& captured() const { return captured_; }
  const Metrics& captured_metrics() const { return captured_metrics_; }
  double last_render_ms() const { return last_render_ms_; }

  void draw(double time) override;
  void capture() override;
  void screenshot() override;
  void check_gl(const char* where) override;
  const std::vector<Variant>& variants() const override { return selection_.info().variants; }
  int variant() const override { return selection_.variant(); }
  void select_variant(int index) override;
  ParamValues& params() override { return selection_.params(); }
  void params_changed() override;
  int swap_interval() const override { return selection_.demo().swap_interval(selection_.params()); }
  Metrics metrics() override { return runner_.metrics(); }

 private:
  // A window keeps the buffers it was created with; a change that needs other ones is refused.
  void check_fits(const ParamValues& params) const;

  Selection& selection_;
  FrameRunner& runner_;
  int shots_ = 0;
  std::optional<Image> captured_;
  Metrics captured_metrics_;
  double last_render_ms_ = 0;
};

}  // namespace cglab
