#include "aa/test_frame.h"

#include <algorithm>

#include "toolkit/text.h"

namespace cglab::aa {

void TestFrame::update(int width, int height) {
  if (scene_ && scene_->width == width && scene_->height == height) return;
  scene_ = aa_test_scene(width, height);
  exact_.reset();  // computed when first asked for: a frame that is only drawn never needs it
  polygon_pixels_ = 0;
  for (const FlatPolygon& p : scene_->polygons) polygon_pixels_ += polygon_area(p.vertices);
}

double TestFrame::polygon_pixels(int width, int height) {
  update(width, height);
  return polygon_pixels_;
}

const FlatScene& TestFrame::scene(int width, int height) {
  update(width, height);
  return *scene_;
}

const BoxFiltered& TestFrame::exact(int width, int height) {
  update(width, height);
  if (!exact_) exact_ = box_filter(*scene_);
  return *exact_;
}

Metrics TestFrame::error_metrics(const Image& frame) {
  const AaError e = error_against(frame, exact(frame.width, frame.height));
  return {{"rmse_lsb", e.rmse_lsb},
          {"max_error_lsb", e.max_lsb},
          {"edge_rmse_lsb", e.edge_rmse_lsb},
          {"edge_max_error_lsb", e.edge_max_lsb},
          {"edge_pixels", double(e.edge_pixels)}};
}

void bench_row(BenchRunner& runner, TestFrame& frames, const std::string& knob, const std::string& value,
               Settings settings, const FramebufferNeeds* needs) {
  settings.emplace_back("labels", "off");
  const BenchSample sample = runner.measure(settings, needs);
  const BoxFiltered& exact = frames.exact(sample.image.width, sample.image.height);
  const AaError e = error_against(sample.image, exact);
  Metrics columns{{"rmse_lsb", e.rmse_lsb}, {"edge_rmse_lsb", e.edge_rmse_lsb}, {"edge_max_error_lsb", e.edge_max_lsb}};
  for (const char* name : {"memory_bytes", "samples_passed", "shader_invocations", "touched_pixels", "passes"}) {
    double v = 0;
    for (const auto& [key, value] : sample.metrics) {
      if (key == name) v = value;
    }
    columns.emplace_back(name, v);
  }
  runner.row(knob, value, sample, exact.rounded(), columns);
}

void draw_caption(const Frame& frame, const std::string& line) {
  const int band = frame.height * 8 / 100;
  const int px = std::max(9, std::min(band * 2 / 3, frame.height / 28));
  text::draw(line, frame.width / 40, (band - px) / 2 + text::descent(px), {.pixels = px, .box_alpha = 0.75f});
}

}  // namespace cglab::aa
