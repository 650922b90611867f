// What the anti-aliasing demos share around their technique: the test scene at the frame's size
// and its exact box-filtered image (reference/aa_test_scene.h, computed once per size), a frame's
// error against it as metrics, and the one-line caption in the band below the scene.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

// One setting of the anti-aliasing sweep (`make bench`): its CSV knob and value, and the demo's
// parameter values for it.
struct SweepSetting {
  std::string knob, value;
  Settings settings;
};
// For each (time, error) pair whether it is on the Pareto front: no other pair is at most as slow
// and at most as far off, and better in one of the two.
std::vector<bool> pareto_front(const std::vector<std::pair<double, double>>& time_error);
// Measures every setting with labels off in `rounds` rounds, each round all settings in turn (so
// that a change in the machine's load hits all of them alike), and writes one row per setting:
// ms_per_frame the median of its rounds' medians; the fixed error columns against the exact image
// rounded to 8 bits; then rmse_lsb, edge_rmse_lsb, edge_max_error_lsb (against the unrounded exact
// values), the frame's metrics memory_bytes, samples_passed, shader_invocations, touched_pixels
// and passes (0 where the demo reports none), the frame's width and height, rounds, and pareto:
// 1 where (ms_per_frame, rmse_lsb) is on the Pareto front of the sweep, else 0.
void write_sweep(BenchRunner& runner, TestFrame& frames, const std::vector<SweepSetting>& settings, int rounds);

// The scene leaves the lowest 8 % of the frame to the background: the caption stands there, one
// line, white on a dark box, so that it hides nothing of the scene.
void draw_caption(const Frame& frame, const std::string& line);

}  // namespace cglab::aa
