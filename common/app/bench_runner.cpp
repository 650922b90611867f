#include "app/bench_runner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "app/clock.h"
#include "app/frame_runner.h"
#include "backends/backend.h"
#include "core/errors.h"

namespace cglab {

namespace {

const std::vector<std::string> kFixedColumns = {"backend",      "knob",          "value",
                                                "ms_per_frame", "rms_error_lsb", "max_error_lsb"};

bool plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(),
                                      [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

bool plain_column_name(const std::string& name) {
  return plain_name(name) && std::find(kFixedColumns.begin(), kFixedColumns.end(), name) == kFixedColumns.end();
}

// A measured number: a count (bytes, samples, pixels) in full, anything else with the six
// significant digits a plot needs.
std::string csv_number(double value) {
  char text[32];
  const bool count = value == std::trunc(value) && std::fabs(value) < 0x1p53;
  std::snprintf(text, sizeof text, count ? "%.0f" : "%.6g", value);
  return text;
}

// One value per cell: a name or a number (no separators, spaces or packed key=value pairs).
bool plain_value(const std::string& value) {
  return !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '+';
  });
}

class SweepRunner final : public BenchRunner {
 public:
  SweepRunner(const Selection& selection, std::string backend, int width, int height, double time, std::ostream& out)
      : selection_(selection), backend_(backend), width_(width), height_(height), time_(time), csv_(out, backend) {}

  BenchSample measure(const Settings& settings, const FramebufferNeeds* needs) override {
    ParamValues params = selection_.params();
    try {
      apply(params, selection_.demo(), settings);
    } catch (const UsageError& e) {  // the sweep's settings are the demo's, not the user's
      throw InternalError("bench settings: " + std::string(e.what()));
    }
    const FramebufferNeeds n = needs ? *needs : selection_.needs(params);
    const std::string where = selection_.where();
    FrameRunner runner(selection_.new_demo(), params, n,
                       create_backend(backend_, ContextRequest{width_, height_, n, where}), width_, height_, time_,
                       where);
    for (int i = 0; i < 2; ++i) runner.draw(time_);  // warm-up: shader compiles, first-touch allocations
    glFinish();
    std::vector<double> ms;
    const auto begin = Clock::now();
    while (ms.size() < 5 || (ms.size() < 200 && ms_since(begin) < 300)) {
      const auto t0 = Clock::now();
      runner.draw(time_);
      glFinish();
      ms.push_back(ms_since(t0));
    }
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    Image image = runner.read();
    return BenchSample{ms[ms.size() / 2], std::move(image), runner.metrics()};
  }

  bool backend_offers(const FramebufferNeeds& needs) override {
    try {
      const auto backend = create_backend(backend_, ContextRequest{1, 1, needs, selection_.where()});
      load_gl(*backend, needs);  // throws when the context has fewer bits than asked for
      return true;
    } catch (const RuntimeError&) {
      return false;
    }
  }

  void row(const std::string& knob, const std::string& value, const BenchSample& sample, const Image& reference,
           const Metrics& extra) override {
    csv_.row(knob, value, sample.ms_per_frame, image_error(sample.image, reference), extra);
  }

  void finish() {
    if (!csv_.rows()) throw UsageError("--bench: " + selection_.info().name + " has no quality sweep to bench");
    csv_.finish();
  }

 private:
  const Selection& selection_;
  std::string backend_;
  int width_, height_;
  double time_;
  BenchCsv csv_;
};

}  // namespace

void run_bench(const Selection& selection, const std::string& backend, int width, int height, double time,
               std::ostream& out) {
  SweepRunner runner(selection, backend, width, height, time, out);
  selection.new_demo()->bench(runner);
  runner.finish();
}

void Demo::bench(BenchRunner&) {}  // no quality knob: nothing to sweep

void BenchCsv::row(const std::string& knob, const std::string& value, double ms_per_frame, const ImageError& error,
                   const Metrics& extra) {
  if (!plain_name(knob) || !plain_value(value)) {
    throw InternalError("bench row " + knob + "=" + value +
                        ": a knob is a plain name and its value one name or number");
  }
  std::vector<std::string> names;
  for (const auto& [name, v] : extra) names.push_back(name);
  if (!extra_names_) {
    for (const auto& name : names) {
      if (!plain_column_name(name)) throw InternalError("bench column '" + name + "' is not a plain column name");
    }
    print_header(names);
  } else if (names != *extra_names_) {
    throw InternalError("bench row " + knob + "=" + value + " has other extra columns than the sweep's first row");
  }
  out_ << backend_ << "," << knob << "," << value << "," << csv_number(ms_per_frame) << "," << csv_number(error.rms_lsb)
       << "," << csv_number(error.max_lsb);
  for (const auto& [name, v] : extra) out_ << "," << csv_number(v);
  out_ << "\n";
  ++rows_;
}

void BenchCsv::finish() {
  if (!extra_names_) print_header({});
}

void BenchCsv::print_header(const std::vector<std::string>& extra_names) {
  for (size_t i = 0; i < kFixedColumns.size(); ++i) out_ << (i ? "," : "") << kFixedColumns[i];
  for (const auto& name : extra_names) out_ << "," << name;
  out_ << "\n";
  extra_names_ = extra_names;
}

}  // namespace cglab
