// The one CLI every demo shares (CLI11), and the path of a frame: backend, glad, init, draw,
// GL error check, read-back, PNG, golden comparison, JSON.
#include <sys/stat.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>

#include "app/bench_runner.h"
#include "app/demo.h"
#include "app/frame_runner.h"
#include "backends/backend.h"
#include "compare/compare.h"
#include "core/errors.h"

namespace cglab {

namespace {

constexpr int kMaxSide = 8192;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Options {
  std::string backend;
  bool headless = false;
  std::string variant;
  bool list_variants = false, list_params = false, list_backends = false;
  std::string size = "512x512";
  double time = 0;
  int frames = 0;
  std::vector<std::string> sets;
  std::string out, compare, diff;
  bool json = false, bench = false;
  int width = 0, height = 0;
};

void parse_size(Options& o) {
  static const std::regex form("([0-9]{1,6})x([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(o.size, m, form)) throw UsageError("--size expects WxH (e.g. 256x256), got '" + o.size + "'");
  o.width = std::stoi(m[1]);
  o.height = std::stoi(m[2]);
  if (o.width < 1 || o.height < 1 || o.width > kMaxSide || o.height > kMaxSide) {
    throw UsageError("--size " + o.size + ": each side must be 1.." + std::to_string(kMaxSide));
  }
}

std::string choose_backend(const Options& o) {
  const auto built = built_backends();
  if (o.headless) {
    for (const auto& b : built) {
      if (is_headless(b)) return b;
    }
    throw RuntimeError("no headless backend was built");
  }
  const std::string name = o.backend.empty() ? "window" : o.backend;
  if (std::find(built.begin(), built.end(), name) == built.end()) {
    throw RuntimeError("backend " + name + " was not built in this copy (built: " + [&] {
      std::string s;
      for (const auto& b : built) s += (s.empty() ? "" : ", ") + b;
      return s;
    }() + ")");
  }
  return name;
}

const CompareApi& compare_api() {
  static const CompareApi* api = [] {
    using Get = const CompareApi* (*)();
    return reinterpret_cast<Get>(load_module_symbol("libcglab_compare.so", "cglab_compare_api"))();
  }();
  return *api;
}

class Program {
 public:
  Program(const DemoFactory& factory, Options options)
      : factory_(factory),
        probe_(factory()),
        info_(probe_->info()),
        options_(std::move(options)),
        params_(info_.params) {
    for (const auto& s : options_.sets) overrides_.push_back(parse_assignment(s));
  }

  int run() {
    select_variant(find_variant(options_.variant));  // also checks --variant and --set for the listings
    if (options_.list_variants) {
      for (const auto& v : info_.variants) std::cout << v.name << "\n";
      return 0;
    }
    if (options_.list_params) {
      for (const auto& p : info_.params) std::cout << p.listing() << "\n";
      return 0;
    }
    if (options_.list_backends) {
      for (const auto& b : built_backends()) std::cout << b << "\n";
      return 0;
    }
    backend_ = choose_backend(options_);
    if (!options_.out.empty()) check_writable(options_.out, "--out");
    if (!options_.diff.empty()) check_writable(options_.diff, "--diff");
    if (options_.bench) return bench();
    return render();
  }

 private:
  int find_variant(const std::string& name) const {
    if (name.empty()) return 0;
    std::string known;
    for (size_t i = 0; i < info_.variants.size(); ++i) {
      if (info_.variants[i].name == name) return static_cast<int>(i);
      known += (known.empty() ? "" : ", ") + info_.variants[i].name;
    }
    throw UsageError("unknown variant '" + name + "' (known: " + known + ")");
  }

  void select_variant(int index) {
    configure(params_, *probe_, info_.variants[index], overrides_);
    variant_ = index;
  }

  std::string where() const { return info_.name + "/" + info_.variants[variant_].name; }

  int render() {
    const auto start = Clock::now();
    const double time = options_.time;
    const FramebufferNeeds needs = probe_->needs(params_);
    FrameRunner runner(
        factory_(), params_, needs,
        create_backend(backend_, ContextRequest{options_.width, options_.height, needs, "cglab " + where()}),
        options_.width, options_.height, time, where());
    const double setup_ms = ms_since(start);
    double render_ms = 0;
    if (is_headless(backend_)) {
      const auto t0 = Clock::now();
      runner.draw(time);
      glFinish();
      render_ms = ms_since(t0);
      frame_ = runner.read();
      metrics_ = runner.metrics();
    } else {
      run_window(runner, time);       // keeps the last frame drawn in frame_
      render_ms = window_render_ms_;  // of the last frame drawn
    }
    int status = 0;
    if (!options_.out.empty()) write_png_atomic(*frame_, options_.out);
    std::optional<CompareResult> compared;
    if (!options_.compare.empty()) {
      compared = compare();
      if (!compared->passed) status = 1;
    }
    if (options_.json) print_json(runner, setup_ms, render_ms, compared);
    if (compared && !compared->passed) {
      std::cerr << info_.name << ": " << where() << " on " << backend_ << " differs from " << options_.compare << ": "
                << compared->failing_pixels << " pixels over " << compared->tolerance.threshold_lsb << " LSB (allowed "
                << compared->tolerance.max_failing_pixels << "), max " << compared->max_error_lsb << " LSB\n";
    }
    return status;
  }

  CompareResult compare() {
    const CompareApi& api = compare_api();
    // golden/<demo>/<variant>.png has its table at golden/tolerances.json.
    const std::string table =
        (std::filesystem::absolute(options_.compare).parent_path().parent_path() / "tolerances.json").string();
    struct stat st {};
    const Tolerance tolerance = stat(table.c_str(), &st) == 0
                                    ? api.tolerance_for(table, info_.name, info_.variants[variant_].name)
                                    : Tolerance{0, 0, "no tolerances.json beside the golden: exact match"};
    const Image golden = read_png(options_.compare);
    CompareResult result = api.compare_images(*frame_, golden, tolerance);
    if (!options_.diff.empty()) write_png_atomic(api.amplified_difference(*frame_, golden, tolerance), options_.diff);
    return result;
  }

  void print_json(FrameRunner& runner, double setup_ms, double render_ms,
                  const std::optional<CompareResult>& compared) {
    nlohmann::json j;
    j["demo"] = info_.name;
    j["section"] = info_.section;
    j["summary"] = info_.summary;
    j["variant"] = info_.variants[variant_].name;
    j["variant_meaning"] = info_.variants[variant_].meaning;
    j["backend"] = backend_;
    j["GL_RENDERER"] = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    j["GL_VERSION"] = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    j["size"] = {options_.width, options_.height};
    const FramebufferGot& fb = runner.framebuffer();
    j["framebuffer"] = {{"depth_bits", fb.depth_bits},
                        {"stencil_bits", fb.stencil_bits},
                        {"accum_bits", fb.accum_bits},
                        {"samples", fb.samples}};
    j["params"] = params_.all();
    j["setup_ms"] = setup_ms;
    j["render_ms"] = render_ms;
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [name, value] : metrics_) metrics[name] = value;
    j["metrics"] = metrics;
    if (compared) {
      j["compare"] = {{"golden", options_.compare},
                      {"passed", compared->passed},
                      {"max_error_lsb", compared->max_error_lsb},
                      {"rms_error_lsb", compared->rms_error_lsb},
                      {"failing_pixels", compared->failing_pixels},
                      {"differing_pixels", compared->differing_pixels},
                      {"threshold_lsb", compared->tolerance.threshold_lsb},
                      {"max_failing_pixels", compared->tolerance.max_failing_pixels},
                      {"reason", compared->tolerance.reason}};
    }
    std::cout << j.dump() << "\n";
  }

  class Session final : public WindowSession {
   public:
    Session(Program& program, FrameRunner& runner) : program_(program), runner_(runner) {}
    void draw(double time) override {
      const auto t0 = Clock::now();
      runner_.draw(time);
      glFinish();
      program_.window_render_ms_ = ms_since(t0);
    }
    void capture() override {
      program_.frame_ = runner_.read();
      program_.metrics_ = runner_.metrics();
    }
    void screenshot() override {
      const std::string stem = program_.info_.name + "-" + program_.info_.variants[program_.variant_].name + "-";
      std::string path;
      do {  // the next number not taken, so an earlier run's screenshots stay
        path = stem + std::to_string(++shots_) + ".png";
      } while (std::filesystem::exists(path));
      write_png_atomic(runner_.read(), path);
      std::cout << "saved " << path << "\n";
    }
    void check_gl(const char* where) override { check_gl_errors(where); }
    const std::vector<Variant>& variants() const override { return program_.info_.variants; }
    int variant() const override { return program_.variant_; }
    void select_variant(int index) override {
      const int old_variant = program_.variant_;
      const ParamValues old_params = program_.params_;
      try {
        program_.select_variant(index);
        check_fits();
      } catch (const UsageError&) {
        program_.variant_ = old_variant;
        program_.params_ = old_params;
        throw;
      }
    }
    ParamValues& params() override { return program_.params_; }
    void params_changed() override {
      program_.probe_->validate(program_.params_);
      check_fits();
    }
    int swap_interval() const override { return program_.probe_->swap_interval(program_.params_); }

   private:
    // A window keeps the buffers it was created with; a change that needs other ones is refused.
    void check_fits() const {
      if (program_.probe_->needs(program_.params_) != runner_.needs()) {
        throw UsageError("this needs other buffers than the window was created with; restart with --variant/--set");
      }
    }

    Program& program_;
    FrameRunner& runner_;
    int shots_ = 0;
  };

  void run_window(FrameRunner& runner, double time) {
    Session session(*this, runner);
    static_cast<WindowBackend&>(runner.backend()).run(session, options_.frames, time);
  }

  class Bench final : public BenchRunner {
   public:
    explicit Bench(Program& program) : program_(program) {}
    BenchSample measure(const Settings& settings, const FramebufferNeeds* needs) override {
      ParamValues params = program_.params_;
      apply(params, *program_.probe_, settings);
      const Options& o = program_.options_;
      const FramebufferNeeds n = needs ? *needs : program_.probe_->needs(params);
      FrameRunner runner(program_.factory_(), params, n,
                         create_backend(program_.backend_, ContextRequest{o.width, o.height, n, program_.where()}),
                         o.width, o.height, o.time, program_.where());
      for (int i = 0; i < 2; ++i) runner.draw(o.time);  // warm-up: shader compiles, first-touch allocations
      glFinish();
      std::vector<double> ms;
      const auto begin = Clock::now();
      while (ms.size() < 5 || (ms.size() < 200 && ms_since(begin) < 300)) {
        const auto t0 = Clock::now();
        runner.draw(o.time);
        glFinish();
        ms.push_back(ms_since(t0));
      }
      std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
      return BenchSample{ms[ms.size() / 2], runner.read()};
    }
    bool backend_offers(const FramebufferNeeds& needs) override {
      try {
        const auto backend = create_backend(program_.backend_, ContextRequest{1, 1, needs, program_.where()});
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
    void finish() { csv_.finish(); }

   private:
    Program& program_;
    BenchCsv csv_{std::cout, program_.backend_};
  };

  int bench() {
    Bench runner(*this);
    probe_->bench(runner);
    runner.finish();
    return 0;
  }

  DemoFactory factory_;
  std::unique_ptr<Demo> probe_;  // declares info and needs; never gets a context
  DemoInfo info_;
  Options options_;
  Settings overrides_;  // --set, in order
  ParamValues params_;
  int variant_ = 0;
  std::string backend_;
  std::optional<Image> frame_;
  double window_render_ms_ = 0;
  Metrics metrics_;
};

const char* kControls =
    "\nWindow controls: Esc quit, Right/N next variant, Left/P previous variant, H show/hide the\n"
    "parameter panel, S save a screenshot (<demo>-<variant>-N.png), Space pause the animation.\n"
    "Exit codes: 0 ok, 1 comparison failed or runtime error, 2 usage error.\n";

}  // namespace

void Demo::bench(BenchRunner& runner) {
  // Without a quality knob the sweep is the current variant's frame time; its error is 0 by definition.
  const BenchSample sample = runner.measure({});
  runner.row("variant", "current", sample, sample.image);
}

int run_demo(int argc, char** argv, const DemoFactory& factory) {
  std::string name = argc > 0 ? argv[0] : "demo";
  name = name.substr(name.find_last_of('/') + 1);
  try {
    Options o;
    const auto info = factory()->info();
    CLI::App app(info.name + " — lecture " + info.section + ": " + info.summary, info.name);
    app.add_option("--backend", o.backend, "window|osmesa|egl (default window)")
        ->check(CLI::IsMember({"window", "osmesa", "egl"}));
    app.add_flag("--headless", o.headless, "render off-screen: osmesa, or egl where OSMesa is not built");
    app.add_option("--variant", o.variant, "variant to render (default: the first)");
    app.add_flag("--list-variants", o.list_variants, "print one variant name per line");
    app.add_flag("--list-params", o.list_params,
                 "print one line per parameter: name, default, min|choices, max, meaning");
    app.add_flag("--list-backends", o.list_backends, "print the backends this build has");
    app.add_option("--size", o.size, "WxH (default 512x512)");
    app.add_option("--time", o.time, "animation time of the rendered frame in seconds")->check(CLI::NonNegativeNumber);
    app.add_option("--frames", o.frames, "window: exit after N frames (0 = until closed)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--set", o.sets, "KEY=VALUE, repeatable");
    app.add_option("--out", o.out, "write the final frame to FILE.png");
    app.add_option("--compare", o.compare, "compare the frame with GOLDEN.png");
    app.add_option("--diff", o.diff, "with --compare: write the amplified difference to FILE.png");
    app.add_flag("--json", o.json, "print one JSON object about the run");
    app.add_flag("--bench", o.bench, "print the quality sweep as CSV");
    const std::vector<DemoCommand> commands = factory()->commands();
    std::vector<std::string> command_values(commands.size());
    for (size_t i = 0; i < commands.size(); ++i) {
      app.add_option(commands[i].option, command_values[i], commands[i].help)->type_name(commands[i].value_name);
    }
    app.footer(kControls);
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return 0;
    } catch (const CLI::ParseError& e) {
      throw UsageError(e.what());
    }
    if (o.headless && !o.backend.empty()) throw UsageError("--headless and --backend exclude each other");
    for (const char* path_option : {"--out", "--compare", "--diff"}) {
      const CLI::Option* given = app.get_option(path_option);
      if (given->count() > 0 && given->as<std::string>().empty())
        throw UsageError(std::string(path_option) + ": empty path");
    }
    if (o.bench && (!o.out.empty() || !o.compare.empty() || o.json)) {
      throw UsageError("--bench prints CSV; it takes no --out, --compare or --json");
    }
    const bool window = !o.headless && (o.backend.empty() || o.backend == "window");
    if (app.get_option("--frames")->count() > 0 && !window) throw UsageError("--frames is for the window backend");
    if (!o.diff.empty() && o.compare.empty()) throw UsageError("--diff needs --compare");
    if (!std::isfinite(o.time)) throw UsageError("--time must be a finite number");
    parse_size(o);
    for (size_t i = 0; i < commands.size(); ++i) {
      if (app.get_option(commands[i].option)->count() == 0) continue;
      size_t given = 0;
      for (const CLI::Option* option : app.get_options()) given += option->count();
      if (given != 1) throw UsageError(commands[i].option + " takes no other options");
      commands[i].run(command_values[i], std::cout);
      return 0;
    }
    Program program(factory, std::move(o));
    return program.run();
  } catch (const UsageError& e) {
    std::cerr << name << ": usage: " << e.what() << "\n";
    return 2;
  } catch (const InternalError& e) {
    std::cerr << name << ": internal error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace cglab
