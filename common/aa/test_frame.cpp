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

std::vector<bool> pareto_front(const std::vector<std::pair<double, double>>& time_error) {
  std::vector<bool> front;
  for (const auto& [time, error] : time_error) {
    bool dominated = false;
    for (const auto& [t, e] : time_error) dominated |= t <= time && e <= error && (t < time || e < error);
    front.push_back(!dominated);
  }
  return front;
}

void write_sweep(BenchRunner& runner, TestFrame& frames, const std::vector<SweepSetting>& settings, int rounds) {
  std::vector<std::vector<double>> ms(settings.size());
  std::vector<BenchSample> last(settings.size());
  for (int round = 0; round < rounds; ++round) {
    for (size_t i = 0; i < settings.size(); ++i) {
      Settings s = settings[i].settings;
      s.emplace_back("labels", "off");
      last[i] = runner.measure(s);
      ms[i].push_back(last[i].ms_per_frame);
    }
  }
  std::vector<Metrics> columns(settings.size());
  std::vector<std::pair<double, double>> time_error;
  for (size_t i = 0; i < settings.size(); ++i) {
    BenchSample& sample = last[i];
    std::sort(ms[i].begin(), ms[i].end());
    sample.ms_per_frame = ms[i][ms[i].size() / 2];
    const AaError e = error_against(sample.image, frames.exact(sample.image.width, sample.image.height));
    columns[i] = {{"rmse_lsb", e.rmse_lsb}, {"edge_rmse_lsb", e.edge_rmse_lsb}, {"edge_max_error_lsb", e.edge_max_lsb}};
    for (const char* name : {"memory_bytes", "samples_passed", "shader_invocations", "touched_pixels", "passes"}) {
      double v = 0;
      for (const auto& [key, metric] : sample.metrics) {
        if (key == name) v = metric;
      }
      columns[i].emplace_back(name, v);
    }
    columns[i].emplace_back("width", sample.image.width);
    columns[i].emplace_back("height", sample.image.height);
    columns[i].emplace_back("rounds", rounds);
    time_error.emplace_back(sample.ms_per_frame, e.rmse_lsb);
  }
  const std::vector<bool> front = pareto_front(time_error);
  for (size_t i = 0; i < settings.size(); ++i) {
    columns[i].emplace_back("pareto", front[i] ? 1.0 : 0.0);
    const BenchSample& sample = last[i];
    runner.row(settings[i].knob, settings[i].value, sample,
               frames.exact(sample.image.width, sample.image.height).rounded(), columns[i]);
  }
}

void draw_caption(const Frame& frame, const std::string& line) {
  const int band = frame.height * 8 / 100;
  const int px = std::max(9, std::min(band * 2 / 3, frame.height / 28));
  text::draw(line, frame.width / 40, (band - px) / 2 + text::descent(px), {.pixels = px, .box_alpha = 0.75f});
}

}  // namespace cglab::aa
