// What the accumulation scene demos share besides glAccum itself: the checkerboard floor (accum_aa,
// depth_of_field), the caption in the picture and the benchmark of error against pass count (all
// four with motion_blur and soft_shadows). The accumulation loop stays in each demo's draw(), in
// plain sight.
#pragma once
#include <string>
#include <vector>

#include "accum/accum_buffer.h"
#include "accum/jitter.h"
#include "app/demo.h"

namespace cglab::accum {

// A checkerboard in the plane y = `y`, unit tiles over x in [x0, x1) and eye distance z in
// [z_near, z_far) (drawn at -z), light and dark grey; as GL_QUADS in the current matrices.
void draw_checker_floor(double y, int x0, int x1, int z_near, int z_far);

// Two lines at the bottom left of the picture, each on a half-transparent box: a title and, smaller,
// the GL calls that made it. Sizes follow the frame height.
void draw_caption(const Frame& frame, const std::string& title, const std::string& detail);

// Whether passes has a Red Book table (1 for the series column), for PassSweep::series_of.
double is_redbook_table(int passes);

// The quality sweep of an accumulation scene: the demo with passes = each of `counts`, with
// `settings` (e.g. labels off) on each path the backend has, against a reference of
// `reference_passes` rendered by the emulation (exact sums). Rows: knob passes, value n, and the
// columns native (0/1), `series` (a 0/1 column the caller names; `series_of` gives its value for
// n), passes and reference_passes. The defaults sweep the jitter tables and grids.
struct PassSweep {
  int reference_passes;
  Settings settings;
  std::vector<int> counts = {1, 2, 3, 4, 8, 15, 24, 66, 16, 64, 256};
  std::string series = "redbook_table";
  double (*series_of)(int passes) = is_redbook_table;
};
void bench_passes(BenchRunner& runner, const FramebufferNeeds& native_needs, const PassSweep& sweep);

// The base of the accumulation scene demos: the AccumBuffer their draw() uses, and the metrics
// each reports: the buffer's (accum_native, accum_bits, ...) and passes_rendered, the number of
// images the last frame drew (1 where the scene needs no accumulation).
class AccumScene : public Demo {
 public:
  Metrics metrics(const Frame&) override;

 protected:
  AccumBuffer accum_;
  int passes_rendered_ = 0;
};

}  // namespace cglab::accum
