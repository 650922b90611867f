#include "accum/scene_kit.h"

#include <algorithm>

#include "accum/jitter.h"
#include "backends/gl.h"
#include "toolkit/text.h"

namespace cglab::accum {

void draw_checker_floor(double y, int x0, int x1, int z_near, int z_far) {
  glBegin(GL_QUADS);
  for (int i = x0; i < x1; ++i) {
    for (int k = z_near; k < z_far; ++k) {
      const float c = (i + k) % 2 == 0 ? 0.85f : 0.18f;
      glColor3f(c, c, c * 0.9f);
      glVertex3d(i, y, -k);
      glVertex3d(i, y, -(k + 1));
      glVertex3d(i + 1, y, -(k + 1));
      glVertex3d(i + 1, y, -k);
    }
  }
  glEnd();
}

void draw_caption(const Frame& frame, const std::string& title, const std::string& detail) {
  const int px = std::max(10, frame.height / 30), margin = frame.width / 40;
  text::draw(title, margin, margin + px + px / 2, {.pixels = px, .box_alpha = 0.6f});
  text::draw(detail, margin, margin, {.pixels = px * 4 / 5, .r = 0.8f, .g = 0.8f, .b = 0.8f, .box_alpha = 0.6f});
}

Metrics AccumScene::metrics(const Frame&) {
  Metrics m = accum_.metrics();
  m.emplace_back("passes_rendered", passes_rendered_);
  return m;
}

double is_redbook_table(int passes) { return redbook_table(passes).empty() ? 0.0 : 1.0; }

void bench_passes(BenchRunner& runner, const FramebufferNeeds& native_needs, const PassSweep& sweep) {
  auto with = [&](int passes, const char* path) {
    Settings s = sweep.settings;
    s.insert(s.end(), {{"passes", std::to_string(passes)}, {"accum", path}});
    return s;
  };
  const BenchSample reference = runner.measure(with(sweep.reference_passes, "emulated"));
  const bool has_native = runner.backend_offers(native_needs);
  for (const char* path : {"native", "emulated"}) {
    if (std::string(path) == "native" && !has_native) continue;
    for (const int n : sweep.counts) {
      runner.row("passes", std::to_string(n), runner.measure(with(n, path)), reference.image,
                 {{"native", std::string(path) == "native" ? 1.0 : 0.0},
                  {sweep.series, sweep.series_of(n)},
                  {"passes", double(n)},
                  {"reference_passes", double(sweep.reference_passes)}});
    }
  }
}

}  // namespace cglab::accum
