// What the anti-aliasing demos share around their technique: the test scene at the frame's size
// and its exact box-filtered image (reference/aa_test_scene.h, computed once per size), a frame's
// error against it as metrics, and the one-line caption in the band below the scene.
#pragma once
#include <optional>
#include <string>

#include "app/demo.h"
#include "reference/aa_test_scene.h"
#include "reference/box_filter.h"

namespace cglab::aa {

class TestFrame {
 public:
  const FlatScene& scene(int width, int height);
  const BoxFiltered& exact(int width, int height);
  // The area of all the scene's polygons in pixels: the fragments one sample per pixel shades.
  double polygon_pixels(int width, int height);
  // rmse_lsb, max_error_lsb, edge_rmse_lsb, edge_max_error_lsb (against the unrounded exact
  // values) and edge_pixels, of `frame` (read before any caption was drawn).
  Metrics error_metrics(const Image& frame);

 private:
  void update(int width, int height);
  std::optional<FlatScene> scene_;
  std::optional<BoxFiltered> exact_;
  double polygon_pixels_ = 0;
};

// One row of the anti-aliasing sweeps (`make bench`): renders `settings` with labels off and writes
// it against the exact image rounded to 8 bits (the fixed columns rms_error_lsb, max_error_lsb),
// with the extra columns of every anti-aliasing sweep, in this order: rmse_lsb, edge_rmse_lsb,
// edge_max_error_lsb (against the unrounded exact values), then the frame's metrics memory_bytes,
// samples_passed, shader_invocations, touched_pixels and passes (0 where the demo reports none).
void bench_row(BenchRunner& runner, TestFrame& frames, const std::string& knob, const std::string& value,
               Settings settings, const FramebufferNeeds* needs = nullptr);

// The scene leaves the lowest 8 % of the frame to the background: the caption stands there, one
// line, white on a dark box, so that it hides nothing of the scene.
void draw_caption(const Frame& frame, const std::string& line);

}  // namespace cglab::aa
