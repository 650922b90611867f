// Golden tests: every variant of every demo rendered on one backend, one process per demo
// (--batch), and compared with golden/<demo>/<variant>.png through OpenImageIO, loaded once for the
// whole run. With --wrong-renders, each line of tests/golden/wrong_renders.tsv renders a variant
// with a changed parameter or a missing GL state, and that render must FAIL its golden: proof that
// every comparison can fail (with --backend too, in the same process per demo as the goldens).
// With --state-leaks, every variant of every demo is rendered after every other variant of the
// same demo in one context and must be, byte for byte, the variant rendered alone; the leaky_demo
// fixture with the frame runner's bracket switched off proves that this check catches a leak. On
// another rasterizer (label cross), with --metrics FILE the variants it lists are checked by their
// metrics instead of their pixels, and with --cannot-render FILE the variants it lists must end
// with the error it names (a renderer without what they need).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <future>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "process.h"
#include "suite.h"

namespace cglab::suite {
namespace {

Paths paths;
std::string out_dir;
// --metrics FILE (label cross): "demo<TAB>variant<TAB>metric<TAB>low<TAB>high<TAB>why" lines. A picture
// whose pixels are meant to differ between rasterizers (z-fighting stripes, quantised depth) is
// checked on another rasterizer by what it teaches: each metric of its --json within [low, high];
// its wrong renders must miss at least one bound.
struct MetricBound {
  std::string metric;
  double low = 0, high = 0;
  std::string why;
};
std::map<std::string, std::vector<MetricBound>> metric_checks;
std::string metrics_file;

// The lines of a tab-separated list (# starts a comment), each split into `n` fields, the last one
// the rest of the line; throws RuntimeError naming the file and line where a field is missing or empty.
std::vector<std::vector<std::string>> read_table(const std::string& file, size_t n) {
  std::ifstream in(file);
  if (!in) throw RuntimeError("cannot read " + file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<std::string> row(n);
    for (size_t i = 0; i < n; ++i) std::getline(fields, row[i], i + 1 < n ? '\t' : '\n');
    if (std::any_of(row.begin(), row.end(), [](const std::string& f) { return f.empty(); }))
      throw RuntimeError("malformed line in " + file + ": " + line);
    rows.push_back(row);
  }
  return rows;
}

std::map<std::string, std::vector<MetricBound>> read_metric_checks(const std::string& file) {
  std::map<std::string, std::vector<MetricBound>> checks;
  for (const auto& row : read_table(file, 6)) {
    MetricBound b{row[2], 0, 0, row[5]};
    try {
      b.low = std::stod(row[3]);
      b.high = std::stod(row[4]);
    } catch (const std::exception&) {
      throw RuntimeError("malformed bounds in " + file + ": " + row[3] + " " + row[4]);
    }
    if (!(b.low <= b.high)) throw RuntimeError("malformed bounds in " + file + ": " + row[3] + " " + row[4]);
    checks[row[0] + "/" + row[1]].push_back(b);
  }
  return checks;
}

// The bounds a render misses, one line each.
std::string missed_bounds(const Render& r, const std::vector<MetricBound>& bounds) {
  std::string missed;
  for (const MetricBound& b : bounds) {
    const auto m = r.metrics.find(b.metric);
    if (m == r.metrics.end()) {
      missed += "\n  " + b.metric + " is not a number (" + b.why + ")";
    } else if (!(m->second >= b.low && m->second <= b.high)) {
      missed += "\n  " + b.metric + " = " + std::to_string(m->second) + " outside [" + std::to_string(b.low) + ", " +
                std::to_string(b.high) + "] (" + b.why + ")";
    }
  }
  return missed;
}

// --cannot-render FILE (label cross): "demo<TAB>variant<TAB>error<TAB>why" lines of variants this
// renderer cannot draw (softpipe has no multisampled buffer: GL_MAX_SAMPLES 1). Each must end with
// exactly that error, in its batch and as a process of its own (that one line on stderr, exit 1).
// A wrong render of the same demo that does not render must end with one of the demo's errors.
struct CannotRender {
  std::string error, why;
};
std::map<std::string, CannotRender> cannot_render;
std::string cannot_render_file;

std::map<std::string, CannotRender> read_cannot_render(const std::string& file) {
  std::map<std::string, CannotRender> expected;
  for (const auto& row : read_table(file, 4)) expected[row[0] + "/" + row[1]] = {row[2], row[3]};
  return expected;
}

// Whether `error` is one that the --cannot-render list expects of some variant of `demo`.
bool expected_error_of(const std::string& demo, const std::string& error) {
  return std::any_of(cannot_render.begin(), cannot_render.end(), [&](const auto& entry) {
    return entry.first.rfind(demo + "/", 0) == 0 && entry.second.error == error;
  });
}

// A variant the list says cannot render: the batch's error is the listed one, and the demo run
// alone for it ends with that one line on stderr and exit code 1.
void check_cannot_render(const std::string& demo, const std::string& variant, const Render& r,
                         const CannotRender& expected) {
  EXPECT_FALSE(r.rendered()) << demo << "/" << variant << " now renders on " << r.renderer << ": remove its line ("
                             << expected.why << ") from " << cannot_render_file;
  if (r.rendered()) return;
  EXPECT_EQ(r.error, expected.error) << demo << "/" << variant;
  const ProcessResult alone = run_process({paths.bin_dir + "/" + demo, "--headless", "--variant", variant});
  EXPECT_EQ(alone.exit_code, 1) << demo << "/" << variant << ": " << alone.err;
  EXPECT_EQ(alone.err, demo + ": error: " + expected.error + "\n") << demo << "/" << variant;
}

std::string test_name(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

std::string describe(const Check& c) {
  if (!c.result) return c.problem;
  return describe(*c.result) + ", " + std::to_string(c.result->differing_pixels) + " px differ";
}

// A test's body as a function, registered under a name.
void register_test(const std::string& suite, const std::string& name, std::function<void()> body) {
  struct T : testing::Test {
    std::function<void()> body;
    void TestBody() override { body(); }
  };
  testing::RegisterTest(suite.c_str(), test_name(name).c_str(), nullptr, nullptr, __FILE__, __LINE__,
                        [body]() -> testing::Test* {
                          auto* t = new T;
                          t->body = body;
                          return t;
                        });
}

// The renders of one demo's batch, made for the first test that needs them and kept for the others.
// That test also starts the batch the tests reach next, so that two demo processes run at once:
// most of a batch's time is the demo's own rendering, and the machine has more than one core.
struct SharedBatch {
  std::string demo, backend;
  std::vector<RenderJob> jobs;
  std::shared_ptr<SharedBatch> next;  // the batch the tests reach after this one
  std::future<Batch> running;
  std::optional<Batch> batch;
  std::string error;  // why the batch as a whole failed
  void start() {
    if (!running.valid() && !batch && error.empty())
      running = std::async(std::launch::async, [this] { return render_batch(paths, demo, backend, jobs); });
  }
  const Render& render(size_t i) {
    start();
    if (next) next->start();
    if (!batch && error.empty()) {
      try {
        batch = running.get();
      } catch (const RuntimeError& e) {
        error = e.what();
      }
    }
    if (!batch) throw RuntimeError(error);
    return batch->renders.at(i);
  }
};

// Every batch in the order the tests reach them, so that main can wait for one started ahead for
// a test that a filter left out.
std::vector<std::shared_ptr<SharedBatch>> batches;

// The one batch of `demo` on `backend`: the goldens and the wrong renders of a run share it, so that
// each demo starts one process.
std::shared_ptr<SharedBatch> batch_for(const std::string& demo, const std::string& backend) {
  for (const auto& b : batches) {
    if (b->demo == demo && b->backend == backend) return b;
  }
  auto b = std::make_shared<SharedBatch>();
  b->demo = demo;
  b->backend = backend;
  if (!batches.empty()) batches.back()->next = b;
  batches.push_back(b);
  return b;
}

// Renders job `i` of `shared` and checks it against its golden; `expect_pass` or its opposite.
void check_render(const std::shared_ptr<SharedBatch>& shared, size_t i, const std::string& variant, bool expect_pass,
                  const std::string& why) {
  const Render* r = nullptr;
  try {
    r = &shared->render(i);
  } catch (const RuntimeError& e) {
    FAIL() << e.what();
  }
  const auto cannot = cannot_render.find(shared->demo + "/" + variant);
  if (expect_pass && cannot != cannot_render.end())
    return check_cannot_render(shared->demo, variant, *r, cannot->second);
  // A wrong render that this renderer cannot draw (more samples than it has) cannot match its
  // golden either; it must fail the way the list expects of its demo.
  if (!expect_pass && !r->rendered() && expected_error_of(shared->demo, r->error)) return;
  ASSERT_TRUE(r->rendered()) << shared->demo << "/" << variant << " on " << shared->backend << ": " << r->error;
  const auto by_metrics = metric_checks.find(shared->demo + "/" + variant);
  if (by_metrics != metric_checks.end()) {
    const std::string missed = missed_bounds(*r, by_metrics->second);
    if (expect_pass) {
      EXPECT_TRUE(missed.empty()) << shared->demo << "/" << variant << " on " << r->renderer << ":" << missed;
    } else {
      EXPECT_FALSE(missed.empty()) << shared->demo << "/" << variant << " with a wrong render (" << why
                                   << ") still holds every metric bound on " << r->renderer;
    }
    return;
  }
  const std::string& png = shared->jobs[i].out_png;
  const Check c = check(paths, shared->demo, variant, png);
  if (expect_pass) {
    EXPECT_TRUE(c.passed()) << shared->demo << "/" << variant << " on " << shared->backend << ": " << describe(c)
                            << " (see " << png << ", .golden.png, .diff.png)";
  } else {
    ASSERT_TRUE(c.result) << c.problem;
    EXPECT_FALSE(c.result->passed) << shared->demo << "/" << variant << " with a wrong render (" << why
                                   << ") still matches its golden: " << describe(c);
  }
}

void register_goldens(const std::string& backend) {
  for (const auto& demo : demos(paths)) {
    auto shared = batch_for(demo, backend);
    for (const auto& variant : variants(paths, demo))
      shared->jobs.push_back({variant, {}, out_dir + "/" + backend + "/" + demo + "/" + variant + ".png"});
    for (size_t i = 0; i < shared->jobs.size(); ++i) {
      const std::string variant = shared->jobs[i].variant;
      register_test("Golden_" + backend, demo + "__" + variant, [=] { check_render(shared, i, variant, true, ""); });
    }
  }
}

// The default tolerance is as tight as the measurements allow (docs/tolerances.md): a frame off by
// 1 LSB everywhere passes, a single pixel off by 2 LSB fails.
void register_tolerance_checks() {
  register_test("Tolerance", "DefaultAllowsOneLsbAndNoPixelBeyond", [] {
    const Tolerance t = tolerance_for(paths.golden_dir + "/tolerances.json", "no_such_demo", "no_such_variant");
    Image golden;
    golden.width = golden.height = kGoldenSize;
    golden.rgb.assign(size_t(kGoldenSize) * kGoldenSize * 3, 128);
    Image off_by_one = golden;
    for (auto& c : off_by_one.rgb) c = 129;
    EXPECT_TRUE(compare_images(off_by_one, golden, t).passed);
    Image one_pixel_off = golden;
    one_pixel_off.pixel(17, 200)[1] = 130;
    const CompareResult r = compare_images(one_pixel_off, golden, t);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.failing_pixels, 1);
    EXPECT_EQ(r.max_error_lsb, 2);
  });
}

struct WrongRender {
  std::string demo, variant, why;
  std::vector<std::string> settings;
};

std::vector<WrongRender> read_wrong_renders(const std::string& file) {
  std::vector<WrongRender> cases;
  for (const auto& row : read_table(file, 4)) {
    WrongRender w{row[0], row[1], row[3], {}};
    std::istringstream each(row[2]);
    for (std::string s; each >> s;) w.settings.push_back(s);
    if (w.settings.empty())
      throw RuntimeError("malformed line in " + file + ": no settings for " + row[0] + "/" + row[1]);
    cases.push_back(w);
  }
  return cases;
}

// The wrong renders on `backend`, in the batches of its goldens where those run too.
void register_wrong_renders(const std::string& file, const std::string& backend) {
  const auto cases = read_wrong_renders(file);
  int n = 0;
  for (const auto& w : cases) {
    const std::shared_ptr<SharedBatch> shared = batch_for(w.demo, backend);
    const size_t i = shared->jobs.size();
    shared->jobs.push_back(
        {w.variant, w.settings, out_dir + "/wrong/" + w.demo + "/" + w.variant + "-" + std::to_string(++n) + ".png"});
    register_test("WrongRender", w.demo + "__" + w.variant + "__" + std::to_string(n),
                  [=] { check_render(shared, i, w.variant, false, w.why); });
  }
  // Every variant of every demo has at least one wrong render.
  register_test("WrongRender", "EveryVariantIsCovered", [=] {
    for (const auto& demo : demos(paths)) {
      for (const auto& variant : variants(paths, demo)) {
        const bool covered = std::any_of(cases.begin(), cases.end(),
                                         [&](const WrongRender& w) { return w.demo == demo && w.variant == variant; });
        EXPECT_TRUE(covered) << demo << "/" << variant << " has no line in tests/golden/wrong_renders.tsv";
      }
    }
  });
}

// A walk through n variants in which every ordered pair (a, b), a == b included, follows each
// other once: an Euler circuit of the complete directed graph with loops (n*n + 1 renders).
std::vector<int> every_ordered_pair(int n) {
  std::vector<int> next(n, 0), path = {0}, circuit;
  while (!path.empty()) {
    const int v = path.back();
    if (next[v] < n) {
      path.push_back(next[v]++);
    } else {
      circuit.push_back(v);
      path.pop_back();
    }
  }
  std::reverse(circuit.begin(), circuit.end());
  return circuit;
}

struct LeakReport {
  int pairs = 0;                   // renders checked after another variant in the same context
  std::vector<std::string> leaks;  // "b after a: N bytes differ"
};

// Renders every variant alone (each in a new context), then the walk through every ordered pair in
// one context per framebuffer configuration, and compares each render that followed another in
// the same context with the variant alone, byte for byte.
LeakReport find_leaks(const std::string& demo, const std::string& backend, const std::string& folder,
                      const std::vector<std::string>& env) {
  const auto names = variants(paths, demo);
  const int n = static_cast<int>(names.size());
  const std::vector<int> walk = every_ordered_pair(n);
  std::vector<RenderJob> jobs;
  for (const auto& name : names) jobs.push_back({name, {}, folder + "/alone-" + name + ".png", true});
  for (size_t k = 0; k < walk.size(); ++k)
    jobs.push_back({names[walk[k]], {}, folder + "/walk-" + std::to_string(k) + ".png", k == 0});
  const Batch batch = render_batch(paths, demo, backend, jobs, env);
  std::vector<Image> alone;
  for (int i = 0; i < n; ++i) {
    if (!batch.renders[i].rendered()) throw RuntimeError(demo + "/" + names[i] + ": " + batch.renders[i].error);
    alone.push_back(read_png(jobs[i].out_png));
  }
  LeakReport report;
  for (size_t k = 1; k < walk.size(); ++k) {
    const Render &before = batch.renders[n + k - 1], &render = batch.renders[n + k];
    const std::string pair = names[walk[k]] + " after " + names[walk[k - 1]];
    if (!render.rendered()) throw RuntimeError(demo + ": " + pair + ": " + render.error);
    if (!before.rendered() || before.context != render.context) continue;  // another framebuffer: a new context
    ++report.pairs;
    const Image image = read_png(jobs[n + k].out_png);
    const std::vector<std::uint8_t>& expected = alone[walk[k]].rgb;
    if (image.rgb != expected) {
      size_t differ = 0;
      for (size_t b = 0; b < expected.size() && b < image.rgb.size(); ++b) differ += image.rgb[b] != expected[b];
      report.leaks.push_back(pair + ": " + std::to_string(differ) + " bytes differ (" + jobs[n + k].out_png + ")");
    }
  }
  return report;
}

std::string listing(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += "\n  " + l;
  return s;
}

void register_state_leaks() {
  const std::string backend = golden_backend(paths);
  for (const auto& demo : demos(paths)) {
    register_test("StateLeak", demo, [=] {
      const LeakReport r = find_leaks(demo, backend, out_dir + "/leaks/" + demo, {});
      EXPECT_GT(r.pairs, 0) << demo << ": no two renders shared a context";
      EXPECT_TRUE(r.leaks.empty()) << demo << ": " << r.leaks.size() << " of " << r.pairs
                                   << " renders differ from the variant alone:" << listing(r.leaks);
    });
  }
  // The proof that the check can fail: leaky_demo leaves blending on and the matrix moved. With the
  // bracket the square is the same after every variant; without it the check must find the leaks.
  register_test("StateLeak", "TheCheckCatchesALeakWithoutTheBracket", [=] {
    const LeakReport bracketed = find_leaks("leaky_demo", backend, out_dir + "/leaks/leaky_demo", {});
    EXPECT_EQ(bracketed.pairs, 9);
    EXPECT_TRUE(bracketed.leaks.empty()) << listing(bracketed.leaks);
    const LeakReport unbracketed = find_leaks("leaky_demo", backend, out_dir + "/leaks/leaky_demo-unbracketed",
                                              {"CGLAB_TEST_UNBRACKETED_FRAMES=1"});
    EXPECT_EQ(unbracketed.pairs, 9);
    const auto found = [&](const std::string& pair) {
      return std::any_of(unbracketed.leaks.begin(), unbracketed.leaks.end(),
                         [&](const std::string& leak) { return leak.rfind(pair + ":", 0) == 0; });
    };
    EXPECT_TRUE(found("square after leaves_blending_on")) << listing(unbracketed.leaks);
    EXPECT_TRUE(found("square after leaves_the_matrix_moved")) << listing(unbracketed.leaks);
    EXPECT_FALSE(found("leaves_blending_on after square")) << listing(unbracketed.leaks);
  });
}

}  // namespace
}  // namespace cglab::suite

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  using namespace cglab::suite;
  std::string backend, wrong_renders;
  bool state_leaks = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--state-leaks") {
      state_leaks = true;
      continue;
    }
    if (i + 1 == argc) {
      std::cerr << "golden_tests: usage: " << flag << " needs a value\n";
      return 2;
    }
    const std::string value = argv[++i];
    if (flag == "--bin")
      paths.bin_dir = value;
    else if (flag == "--demos")
      paths.demo_list = value;
    else if (flag == "--golden")
      paths.golden_dir = value;
    else if (flag == "--out")
      out_dir = value;
    else if (flag == "--backend")
      backend = value;
    else if (flag == "--wrong-renders")
      wrong_renders = value;
    else if (flag == "--metrics")
      metrics_file = value;
    else if (flag == "--cannot-render")
      cannot_render_file = value;
    else {
      std::cerr << "golden_tests: usage: unknown option " << flag << "\n";
      return 2;
    }
  }
  if (paths.bin_dir.empty() || paths.golden_dir.empty() || out_dir.empty() ||
      (backend.empty() && wrong_renders.empty()) == !state_leaks) {
    std::cerr << "golden_tests: usage: --bin DIR --demos FILE --golden DIR --out DIR ([--backend B] [--wrong-renders "
                 "FILE] | --state-leaks) [--metrics FILE] [--cannot-render FILE]\n";
    return 2;
  }
  try {
    if (demos(paths).empty()) throw cglab::RuntimeError("the demo list " + paths.demo_list + " is empty");
    if (!metrics_file.empty()) metric_checks = read_metric_checks(metrics_file);
    if (!cannot_render_file.empty()) cannot_render = read_cannot_render(cannot_render_file);
    if (!backend.empty()) register_goldens(backend);
    if (!wrong_renders.empty()) {
      register_wrong_renders(wrong_renders, backend.empty() ? golden_backend(paths) : backend);
      register_tolerance_checks();
    }
    if (state_leaks) register_state_leaks();
  } catch (const std::exception& e) {
    std::cerr << "golden_tests: error: " << e.what() << "\n";
    return 1;
  }
  const int failed = RUN_ALL_TESTS();
  for (const auto& b : batches) {
    if (b->running.valid()) b->running.wait();
  }
  return failed;
}
