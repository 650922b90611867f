#include "app/program.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/batch.h"
#include "app/bench_runner.h"
#include "app/clock.h"
#include "app/window_session.h"
#include "backends/backend.h"
#include "core/errors.h"
#include "core/files.h"
#include "core/user_text.h"

namespace cglab {

namespace {

const CompareApi& compare_api() {
  static const CompareApi* api = [] {
    using Get = const CompareApi* (*)();
    return reinterpret_cast<Get>(load_module_symbol("libcglab_compare.so", "cglab_compare_api"))();
  }();
  return *api;
}

Settings parse_assignments(const std::vector<std::string>& sets) {
  Settings settings;
  for (const auto& s : sets) settings.push_back(parse_assignment(s));
  return settings;
}

// What a failed render reports: the demo's own mistakes as such, never as the user's.
std::string describe(const std::exception& error) {
  return dynamic_cast<const InternalError*>(&error) ? std::string("internal error: ") + error.what() : error.what();
}

// A variant text on one line of a listing: its line breaks become spaces.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// One line of JSON; bytes that are not UTF-8 (a path, a GL string) become U+FFFD instead of an exception.
std::string dump(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

}  // namespace

Program::Program(const DemoFactory& factory, Options options)
    : options_(std::move(options)), selection_(factory, parse_assignments(options_.sets)) {}

int Program::run() {
  selection_.select(selection_.find_variant(options_.variant));  // also checks --variant and --set for the listings
  const DemoInfo& info = selection_.info();
  if (options_.list_variants) {
    for (const auto& v : info.variants) {
      std::cout << v.name;
      if (options_.long_listing) std::cout << "\t" << one_line(v.meaning);
      std::cout << "\n";
    }
    return 0;
  }
  if (options_.list_params) {
    for (const auto& p : info.params) std::cout << p.listing(selection_.params().text(p.name)) << "\n";
    return 0;
  }
  if (options_.list_backends) {
    for (const auto& b : built_backends()) std::cout << b << "\n";
    return 0;
  }
  backend_ = choose_backend(options_);
  if (!options_.out.empty()) check_png_output(options_.out, "--out");
  if (!options_.diff.empty()) check_png_output(options_.diff, "--diff");
  check_distinct_files({{"--out", options_.out}, {"--compare", options_.compare}, {"--diff", options_.diff}});
  if (options_.bench) {
    run_bench(selection_, backend_, options_.width, options_.height, options_.time, std::cout);
    return 0;
  }
  if (!options_.batch.empty()) return batch();
  return render();
}

int Program::render() {
  const auto start = Clock::now();
  const Request request{0,
                        selection_.variant(),
                        selection_.params(),
                        options_.time,
                        options_.width,
                        options_.height,
                        options_.out,
                        options_.compare,
                        options_.diff,
                        false,
                        ""};
  const auto runner = open_context(request);
  const double setup_ms = ms_since(start);
  const Rendered rendered = draw(*runner, request);
  return finish(*runner, request, rendered, setup_ms, 0);
}

int Program::batch() {
  const std::vector<Request> requests = batch_requests();
  int status = 0, contexts = 0;
  std::unique_ptr<FrameRunner> runner;
  for (const Request& request : requests) {
    if (!request.error.empty()) {
      print_failure(request, request.error);
      status = 1;
      continue;
    }
    const auto start = Clock::now();
    try {
      selection_.select(request.variant, request.params);
      if (!runner || request.fresh || runner->needs() != selection_.needs() || runner->width() != request.width ||
          runner->height() != request.height) {
        runner.reset();  // the last context goes before the next is made
        runner = open_context(request);
        ++contexts;
      } else {
        runner->relabel(selection_.where());
      }
      const double setup_ms = ms_since(start);
      const Rendered rendered = draw(*runner, request);
      status |= finish(*runner, request, rendered, setup_ms, contexts);
    } catch (const std::exception& e) {
      runner.reset();  // a failed frame may have left its context in any state: the next render gets a new one
      print_failure(request, describe(e));
      status = 1;
    }
  }
  return status;
}

std::vector<Program::Request> Program::batch_requests() const {
  std::vector<Request> requests;
  for (const BatchLine& line : read_batch(options_.batch)) {
    try {
      const int variant = selection_.find_variant(line.variant);
      if (!std::isfinite(line.time) || line.time < 0) throw UsageError("time must be a finite number >= 0");
      const auto [width, height] =
          line.size ? parse_size(*line.size, "size") : std::pair<int, int>{options_.width, options_.height};
      if (!line.out.empty()) check_png_output(line.out, "out");
      if (!line.diff.empty() && line.compare.empty()) throw UsageError("diff needs compare");
      if (!line.diff.empty()) check_png_output(line.diff, "diff");
      // A render must not overwrite its golden, its batch file or its other output.
      check_distinct_files(
          {{"out", line.out}, {"compare", line.compare}, {"diff", line.diff}, {"--batch", options_.batch}});
      Request request{line.number, variant,      selection_.params(), line.time,  width, height,
                      line.out,    line.compare, line.diff,           line.fresh, ""};
      try {
        request.params = selection_.configured(variant, line.settings);
      } catch (const InternalError& e) {
        request.error = describe(e);
      }
      requests.push_back(std::move(request));
    } catch (const UsageError& e) {
      throw UsageError("--batch " + options_.batch + " line " + std::to_string(line.number) + ": " + e.what());
    }
  }
  return requests;
}

std::unique_ptr<FrameRunner> Program::open_context(const Request& request) const {
  const FramebufferNeeds needs = selection_.needs();
  return std::make_unique<FrameRunner>(
      selection_.new_demo(), selection_.params(), needs,
      create_backend(backend_, ContextRequest{request.width, request.height, needs, "cglab " + selection_.where()}),
      request.width, request.height, request.time, selection_.where());
}

Program::Rendered Program::draw(FrameRunner& runner, const Request& request) {
  if (is_headless(backend_)) {
    const auto t0 = Clock::now();
    runner.draw(request.time);
    glFinish();
    const double render_ms = ms_since(t0);
    Image frame = runner.read();
    return Rendered{std::move(frame), runner.metrics(), render_ms};
  }
  DemoWindowSession session(selection_, runner);
  session.run(options_.frames, request.time);
  if (!session.captured()) throw RuntimeError("the window closed before it kept a frame");
  return Rendered{*session.captured(), session.captured_metrics(), session.last_render_ms()};  // of the last frame
}

int Program::finish(const FrameRunner& runner, const Request& request, const Rendered& rendered, double setup_ms,
                    int context) {
  if (!request.out.empty()) write_png_atomic(rendered.frame, request.out);
  std::optional<CompareResult> compared;
  if (!request.compare.empty()) compared = compare(request, rendered.frame);
  if (options_.json || request.line > 0) print_json(runner, request, rendered, setup_ms, context, compared);
  if (compared && !compared->passed) {
    std::cerr << selection_.info().name << ": " << selection_.where() << " on " << backend_ << " differs from "
              << quoted_input(request.compare) << ": " << describe(*compared) << "\n";
    return 1;
  }
  return 0;
}

CompareResult Program::compare(const Request& request, const Image& frame) const {
  const CompareApi& api = compare_api();
  // golden/<demo>/<variant>.png has its table at golden/tolerances.json.
  const std::string table =
      (std::filesystem::absolute(request.compare).parent_path().parent_path() / "tolerances.json").string();
  struct stat st {};
  const Tolerance tolerance = stat(table.c_str(), &st) == 0
                                  ? api.tolerance_for(table, selection_.info().name, selection_.variant_name())
                                  : Tolerance{.reason = "no tolerances.json beside the golden: exact match"};
  const Image golden = read_png(request.compare);
  if (golden.width != frame.width || golden.height != frame.height) {
    const std::string size = std::to_string(golden.width) + "x" + std::to_string(golden.height);
    throw RuntimeError(quoted_input(request.compare) + " is " + size + ", the frame " + std::to_string(frame.width) +
                       "x" + std::to_string(frame.height) + ": render it with " +
                       (request.line > 0 ? "\"size\": \"" + size + "\"" : "--size " + size));
  }
  CompareResult result = api.compare_images(frame, golden, tolerance);
  if (!request.diff.empty()) write_png_atomic(api.amplified_difference(frame, golden, tolerance), request.diff);
  return result;
}

void Program::print_json(const FrameRunner& runner, const Request& request, const Rendered& rendered, double setup_ms,
                         int context, const std::optional<CompareResult>& compared) const {
  nlohmann::json j;
  if (request.line > 0) {
    j["line"] = request.line;
    j["context"] = context;
  }
  j["demo"] = selection_.info().name;
  j["section"] = selection_.info().section;
  j["summary"] = selection_.info().summary;
  j["variant"] = selection_.variant_name();
  j["variant_meaning"] = selection_.info().variants[selection_.variant()].meaning;
  j["backend"] = backend_;
  j["GL_RENDERER"] = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  j["GL_VERSION"] = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  j["size"] = {request.width, request.height};
  const FramebufferGot& fb = runner.framebuffer();
  j["framebuffer"] = {{"depth_bits", fb.depth_bits},
                      {"stencil_bits", fb.stencil_bits},
                      {"accum_bits", fb.accum_bits},
                      {"samples", fb.samples}};
  nlohmann::json params = nlohmann::json::object();  // numbers as JSON numbers, choices as their names
  for (const ParamSpec& spec : selection_.params().specs()) {
    if (spec.is_choice) {
      params[spec.name] = selection_.params().text(spec.name);
    } else if (const double v = selection_.params().num(spec.name); v == std::trunc(v) && std::abs(v) < 0x1p53) {
      params[spec.name] = static_cast<std::int64_t>(v);  // 100, not 100.0
    } else {
      params[spec.name] = v;
    }
  }
  j["params"] = params;
  j["setup_ms"] = setup_ms;
  j["render_ms"] = rendered.render_ms;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : rendered.metrics) metrics[name] = value;
  j["metrics"] = metrics;
  if (compared) {
    j["compare"] = {{"golden", request.compare},
                    {"passed", compared->passed},
                    {"max_error_lsb", compared->max_error_lsb},
                    {"rms_error_lsb", compared->rms_error_lsb},
                    {"failing_pixels", compared->failing_pixels},
                    {"edge_pixels", compared->edge_pixels},
                    {"ramp_pixels", compared->ramp_pixels},
                    {"differing_pixels", compared->differing_pixels},
                    {"threshold_lsb", compared->tolerance.threshold_lsb},
                    {"max_failing_pixels", compared->tolerance.max_failing_pixels},
                    {"max_edge_pixels", compared->tolerance.max_edge_pixels},
                    {"edge_reach_px", compared->tolerance.edge_reach_px},
                    {"ramp_step_lsb", compared->tolerance.ramp_step_lsb},
                    {"max_ramp_pixels", compared->tolerance.max_ramp_pixels},
                    {"reason", compared->tolerance.reason}};
  }
  std::cout << dump(j) << std::endl;  // a reader of the batch sees each render as it ends
}

void Program::print_failure(const Request& request, const std::string& what) const {
  const std::string variant = selection_.info().variants[request.variant].name;
  const nlohmann::json j = {{"line", request.line}, {"demo", selection_.info().name},          {"variant", variant},
                            {"backend", backend_},  {"size", {request.width, request.height}}, {"error", what}};
  std::cout << dump(j) << std::endl;
  std::cerr << selection_.info().name << ": error: --batch line " << request.line << " (" << variant
            << "): " << escaped(what) << "\n";
}

}  // namespace cglab
