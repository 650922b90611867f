// cglab_suite — renders every variant of every demo, one process per demo and backend (--batch),
// and loads OpenImageIO once for all comparisons.
//   gallery: render on the given backends, compare with the goldens, write index.html, report.json
//            and a summary table; exit 1 when any image differs.
//   golden:  render on osmesa (egl without OSMesa) and rewrite only the goldens that are missing or fail (never in CI).
//   bench:   every demo's --bench on every headless backend into <out>/<demo>.csv, plotted into
//            <out>/<demo>.png by <plots>/<demo>.gp where the demo has such a gnuplot script, and the
//            cost of a render process against a bare OSMesa program into <out>/process.csv (the
//            programs take turns run by run). --only DEMO benches one demo and skips the process cost;
//            --size WxH benches at another size than the goldens' (the process cost stays at theirs).
//   exercises: docs/exercises.md from its template (tools/exercise_page.h), the numbers from the
//            demos' --json on the golden backend at the golden size; --check compares instead of
//            writing and exits 1 when the committed page is stale.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "exercise_page.h"
#include "suite.h"

namespace cglab::suite {

namespace {

struct Entry {
  std::string demo, variant, backend, png;
  double render_ms = 0;
  double batch_ms = 0;  // the demo's whole process on this backend
  Check check;
  std::string render_error;
  bool passed() const { return render_error.empty() && check.passed(); }
};

std::string status_of(const Entry& e) {
  if (!e.render_error.empty()) return "error";
  if (!e.check.result) return "no golden";
  return e.check.result->passed ? "ok" : "DIFFERS";
}

// One process per demo and backend renders all its variants (--batch).
std::vector<Entry> render_all(const Paths& paths, const std::vector<std::string>& wanted, const std::string& out) {
  std::vector<Entry> entries;
  for (const auto& demo : demos(paths)) {
    const auto built = backends(paths, demo);
    const auto names = variants(paths, demo);
    for (const auto& backend : wanted) {
      if (std::find(built.begin(), built.end(), backend) == built.end()) continue;
      std::vector<RenderJob> jobs;
      for (const auto& variant : names)
        jobs.push_back({variant, {}, out + "/" + backend + "/" + demo + "/" + variant + ".png"});
      Batch batch;
      std::string batch_error;
      try {
        batch = render_batch(paths, demo, backend, jobs);
      } catch (const RuntimeError& err) {
        batch_error = err.what();
      }
      for (size_t i = 0; i < jobs.size(); ++i) {
        Entry e;
        e.demo = demo;
        e.variant = jobs[i].variant;
        e.backend = backend;
        e.png = jobs[i].out_png;
        e.batch_ms = batch.wall_ms;
        e.render_error = batch_error.empty() ? batch.renders[i].error : batch_error;
        if (e.render_error.empty()) {
          e.render_ms = batch.renders[i].render_ms;
          e.check = check(paths, demo, e.variant, e.png);
        }
        entries.push_back(std::move(e));
      }
    }
  }
  return entries;
}

std::string relative(const std::string& path, const std::string& base) {
  return std::filesystem::relative(path, base).string();
}

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream f(temp);
    f << text;
    if (!f) throw RuntimeError("cannot write " + path);
  }
  std::filesystem::rename(temp, path);
}

void write_html(const std::vector<Entry>& entries, const Paths& paths, const std::string& out) {
  std::vector<const Entry*> order;
  for (const auto& e : entries) order.push_back(&e);
  std::stable_partition(order.begin(), order.end(), [](const Entry* e) { return !e->passed(); });
  std::ostringstream h;
  h << "<!doctype html><meta charset=utf-8><title>cglab gallery</title><style>"
       "body{font-family:sans-serif}td{padding:4px;vertical-align:top}img{width:256px;image-rendering:pixelated}"
       ".bad{background:#fdd}.ok{background:#efe}</style><h1>cglab gallery</h1><p>Failures first. "
       "Columns: golden, this render, amplified difference (x32, red = over the tolerance).</p><table>";
  for (const Entry* e : order) {
    const std::string golden = golden_path(paths, e->demo, e->variant);
    const std::string stem = e->png.substr(0, e->png.size() - 4);
    h << "<tr class=" << (e->passed() ? "ok" : "bad") << "><td><b>" << e->demo << "</b><br>" << e->variant << "<br>"
      << e->backend << "<br>" << status_of(*e);
    if (e->check.result) {
      h << "<br>max " << int(e->check.result->max_error_lsb) << " LSB<br>" << e->check.result->failing_pixels
        << " px over " << e->check.result->tolerance.threshold_lsb << " LSB<br>" << e->check.result->differing_pixels
        << " px differ";
    }
    h << "<br>render " << std::fixed << std::setprecision(1) << e->render_ms << " ms";
    if (!e->check.problem.empty()) h << "<br>" << e->check.problem;
    if (!e->render_error.empty()) h << "<br>" << e->render_error;
    h << "</td><td><img src=\"" << relative(golden, out) << "\"></td><td><img src=\"" << relative(e->png, out)
      << "\"></td>";
    if (!e->passed() && std::filesystem::exists(stem + ".diff.png")) {
      h << "<td><img src=\"" << relative(stem + ".diff.png", out) << "\"></td>";
    }
    h << "</tr>";
  }
  h << "</table>";
  write_text_atomic(out + "/index.html", h.str());
}

void write_report(const std::vector<Entry>& entries, const std::string& out) {
  nlohmann::json report = nlohmann::json::array();
  for (const auto& e : entries) {
    nlohmann::json j = {{"demo", e.demo},         {"variant", e.variant}, {"backend", e.backend},
                        {"status", status_of(e)}, {"passed", e.passed()}, {"render_ms", e.render_ms},
                        {"batch_ms", e.batch_ms}, {"image", e.png}};
    if (e.check.result) {
      j["max_error_lsb"] = e.check.result->max_error_lsb;
      j["failing_pixels"] = e.check.result->failing_pixels;
      j["differing_pixels"] = e.check.result->differing_pixels;
      j["threshold_lsb"] = e.check.result->tolerance.threshold_lsb;
      j["max_failing_pixels"] = e.check.result->tolerance.max_failing_pixels;
    }
    if (!e.check.problem.empty()) j["problem"] = e.check.problem;
    if (!e.render_error.empty()) j["error"] = e.render_error;
    report.push_back(j);
  }
  write_text_atomic(out + "/report.json", report.dump(1) + "\n");
}

void print_summary(const std::vector<Entry>& entries, const std::vector<std::string>& wanted) {
  std::cout << std::left << std::setw(20) << "demo" << std::setw(28) << "variant";
  for (const auto& b : wanted) std::cout << std::setw(26) << b;
  std::cout << "\n";
  for (size_t i = 0; i < entries.size();) {
    const Entry& first = entries[i];
    std::cout << std::setw(20) << first.demo << std::setw(28) << first.variant;
    for (const auto& b : wanted) {
      std::ostringstream cell;
      if (i < entries.size() && entries[i].demo == first.demo && entries[i].variant == first.variant &&
          entries[i].backend == b) {
        const Entry& e = entries[i++];
        cell << status_of(e);
        if (e.check.result) cell << " max " << int(e.check.result->max_error_lsb);
        cell << " " << std::fixed << std::setprecision(1) << e.render_ms << "ms";
      } else {
        cell << "-";
      }
      std::cout << std::setw(26) << cell.str();
    }
    std::cout << "\n";
  }
  const long failed = std::count_if(entries.begin(), entries.end(), [](const Entry& e) { return !e.passed(); });
  std::cout << "gallery: " << entries.size() - failed << " passed, " << failed << " failed\n";
}

int gallery(const Paths& paths, const std::vector<std::string>& wanted, const std::string& out) {
  make_folders(out);
  const auto entries = render_all(paths, wanted, out);
  write_html(entries, paths, out);
  write_report(entries, out);
  print_summary(entries, wanted);
  std::cout << "wrote " << out << "/index.html and " << out << "/report.json\n";
  return std::all_of(entries.begin(), entries.end(), [](const Entry& e) { return e.passed(); }) ? 0 : 1;
}

int golden(const Paths& paths, const std::string& out) {
  if (std::getenv("CI")) {
    std::cerr << "cglab_suite: golden: refusing to rewrite goldens in CI\n";
    return 2;
  }
  int written = 0, errors = 0;
  for (const Entry& e : render_all(paths, {golden_backend(paths)}, out)) {
    if (!e.render_error.empty()) {
      std::cerr << e.demo << "/" << e.variant << ": " << e.render_error << "\n";
      ++errors;
      continue;
    }
    if (e.check.passed()) continue;
    const std::string target = golden_path(paths, e.demo, e.variant);
    // Only a golden that is missing or compared and failed is rewritten; an unreadable golden or
    // a broken tolerance table is a problem to look at, not a picture to replace.
    if (!e.check.result && std::filesystem::exists(target)) {
      std::cerr << e.demo << "/" << e.variant << ": " << e.check.problem << "\n";
      ++errors;
      continue;
    }
    make_folders(std::filesystem::path(target).parent_path().string());
    write_png_atomic(read_png(e.png), target);
    std::cout << (e.check.result ? "rewrote " : "added ") << target
              << (e.check.result ? " (max " + std::to_string(int(e.check.result->max_error_lsb)) + " LSB, " +
                                       std::to_string(e.check.result->failing_pixels) + " px over tolerance)"
                                 : "")
              << "\n";
    ++written;
  }
  std::cout << "golden: " << written << " written; review them with git diff before committing\n";
  return errors ? 1 : 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// <plots>/<demo>.gp, run as gnuplot -e "csv='<out>/<demo>.csv'; png='<out>/<demo>.png'" <script>.
void plot(const std::string& script, const std::string& csv, const std::string& png) {
  const ProcessResult r = run_process({"gnuplot", "-e", "csv='" + csv + "'; png='" + png + "'", script});
  if (r.exit_code != 0) {
    throw RuntimeError("gnuplot " + script + " failed (install gnuplot-nox): " + r.err.substr(0, r.err.find('\n')));
  }
  std::cout << "plotted " << png << "\n";
}

int bench(const Paths& paths, const std::string& bare_osmesa, const std::string& plots, const std::string& only,
          const std::string& bench_size, const std::string& out, int runs) {
  make_folders(out);
  std::vector<std::string> benched = demos(paths);
  if (!only.empty()) {
    if (std::find(benched.begin(), benched.end(), only) == benched.end()) throw UsageError("no demo " + only);
    benched = {only};
  }
  for (const auto& demo : benched) {
    std::ostringstream csv;
    bool header = false;
    for (const auto& backend : backends(paths, demo)) {
      if (backend == "window") continue;
      const ProcessResult r =
          run_process({paths.bin_dir + "/" + demo, "--backend", backend, "--bench", "--size", bench_size});
      if (r.exit_code != 0) throw RuntimeError(demo + " --bench on " + backend + " failed: " + r.err);
      std::istringstream rows(r.out);
      std::string line;
      std::getline(rows, line);
      if (!header) csv << line << "\n";
      header = true;
      while (std::getline(rows, line)) csv << line << "\n";
    }
    write_text_atomic(out + "/" + demo + ".csv", csv.str());
    std::cout << "== " << demo << "\n" << csv.str();
    const std::string script = plots + "/" + demo + ".gp";
    if (!plots.empty() && std::filesystem::exists(script))
      plot(script, out + "/" + demo + ".csv", out + "/" + demo + ".png");
  }
  if (!only.empty()) return 0;
  // The cost of one headless render process, start to PNG written, against the bare OSMesa
  // baseline. The programs take turns, so a change in the machine's load hits all of them alike.
  const std::string png = out + "/process.png", size = std::to_string(kGoldenSize) + "x" + std::to_string(kGoldenSize);
  const std::string demo = demos(paths).front();
  std::vector<std::pair<std::string, std::vector<std::string>>> commands;
  if (std::filesystem::exists(bare_osmesa)) commands.push_back({"bare_osmesa", {bare_osmesa, png + ".raw"}});
  for (const auto& backend : backends(paths, demo)) {
    if (backend == "window") continue;
    commands.push_back(
        {demo + " " + backend, {paths.bin_dir + "/" + demo, "--backend", backend, "--size", size, "--out", png}});
  }
  std::vector<std::vector<double>> ms(commands.size());
  for (int i = 0; i < runs; ++i) {
    for (size_t c = 0; c < commands.size(); ++c) {
      const ProcessResult r = run_process(commands[c].second);
      if (r.exit_code != 0) throw RuntimeError(commands[c].first + " failed: " + r.err);
      ms[c].push_back(r.wall_ms);
    }
  }
  std::ostringstream csv;
  csv << "program,runs,median_ms,min_ms,ratio_to_bare\n";
  const double bare = commands.front().first == "bare_osmesa" ? median(ms.front()) : 0;
  for (size_t c = 0; c < commands.size(); ++c) {
    const double m = median(ms[c]);
    csv << commands[c].first << "," << runs << "," << m << "," << *std::min_element(ms[c].begin(), ms[c].end()) << ","
        << (bare > 0 ? std::to_string(m / bare) : std::string()) << "\n";
  }
  std::filesystem::remove(png);
  std::filesystem::remove(png + ".raw");
  write_text_atomic(out + "/process.csv", csv.str());
  std::cout << "== render process (" << demo << ", " << size << ")\n" << csv.str();
  return 0;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RuntimeError("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// With check_only the fresh page goes to <out>/exercises.md for a diff.
int exercises(const Paths& paths, const std::string& template_path, const std::string& page_path, bool check_only,
              const std::string& out) {
  const std::string docs = std::filesystem::path(template_path).parent_path().string();
  const std::string backend = golden_backend(paths);
  ExerciseSources sources;
  sources.demos = [&] { return demos(paths); };
  sources.read_doc = [&](const std::string& file) -> std::optional<std::string> {
    const std::string path = docs + "/" + file;
    if (!std::filesystem::is_regular_file(path)) return std::nullopt;
    return read_text(path);
  };
  sources.render = [&](const std::string& demo, const std::string& variant) {
    const auto known = demos(paths);
    if (std::find(known.begin(), known.end(), demo) == known.end()) throw RuntimeError("no demo " + demo + " is built");
    const std::string size = std::to_string(kGoldenSize) + "x" + std::to_string(kGoldenSize);
    std::vector<std::string> argv = {paths.bin_dir + "/" + demo, "--backend", backend, "--size", size, "--json"};
    if (!variant.empty()) argv.insert(argv.end(), {"--variant", variant});
    const ProcessResult r = run_process(argv);
    if (r.exit_code != 0) throw RuntimeError(demo + " --variant " + variant + ": " + r.err.substr(0, r.err.find('\n')));
    std::cerr << "[" << demo << "/" << (variant.empty() ? "(first)" : variant) << "]\n";
    return nlohmann::json::parse(r.out);
  };
  const std::string page = expand_exercise_page(read_text(template_path), sources);
  if (!check_only) {
    write_text_atomic(page_path, page);
    std::cout << "wrote " << page_path << "\n";
    return 0;
  }
  if (std::filesystem::exists(page_path) && read_text(page_path) == page) {
    std::cout << page_path << " is what " << template_path << " gives now\n";
    return 0;
  }
  make_folders(out);
  write_text_atomic(out + "/exercises.md", page);
  std::cerr << "cglab_suite: " << page_path << " differs from a fresh generation (" << out
            << "/exercises.md): run `make exercises` and commit the page\n";
  return 1;
}

}  // namespace

}  // namespace cglab::suite

int main(int argc, char** argv) {
  using namespace cglab::suite;
  CLI::App app("cglab_suite — gallery, goldens and benchmarks for every demo");
  Paths paths;
  std::string out;
  app.add_option("--bin", paths.bin_dir, "folder of the demo executables")->required();
  app.add_option("--demos", paths.demo_list, "demo list written by CMake (build/demos.txt)")->required();
  app.add_option("--golden", paths.golden_dir, "golden folder")->required();
  app.add_option("--out", out, "output folder")->required();
  app.require_subcommand(1);
  std::vector<std::string> backends_wanted = {"osmesa", "egl"};
  auto* gallery_cmd = app.add_subcommand("gallery", "render, compare, write index.html and report.json");
  gallery_cmd->add_option("--backends", backends_wanted, "backends to render on")->delimiter(',');
  app.add_subcommand("golden", "rewrite only failing or missing goldens (osmesa renders)");
  std::string bare;
  int runs = 21;
  auto* bench_cmd = app.add_subcommand("bench", "every demo's --bench, and the render-process cost");
  bench_cmd->add_option("--bare-osmesa", bare, "the bare OSMesa baseline program (left out where not built)");
  bench_cmd->add_option("--runs", runs, "process runs per program")->check(CLI::PositiveNumber);
  std::string plots, only, bench_size = std::to_string(kGoldenSize) + "x" + std::to_string(kGoldenSize);
  bench_cmd->add_option("--plots", plots, "folder of gnuplot scripts <demo>.gp (tools/plots)");
  bench_cmd->add_option("--only", only, "bench this demo only");
  bench_cmd->add_option("--size", bench_size, "WxH of the demos' --bench (default the goldens' 256x256)");
  std::string exercise_template, exercise_page;
  bool exercise_check = false;
  auto* exercises_cmd = app.add_subcommand("exercises", "docs/exercises.md from its template");
  exercises_cmd->add_option("--template", exercise_template, "the template (docs/exercises.md.in)")->required();
  exercises_cmd->add_option("--page", exercise_page, "the page (docs/exercises.md)")->required();
  exercises_cmd->add_flag("--check", exercise_check, "compare with the page instead of writing it");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "cglab_suite: usage: " << e.what() << "\n";
    return 2;
  }
  try {
    if (gallery_cmd->parsed()) return gallery(paths, backends_wanted, out);
    if (bench_cmd->parsed()) return bench(paths, bare, plots, only, bench_size, out, runs);
    if (exercises_cmd->parsed()) return exercises(paths, exercise_template, exercise_page, exercise_check, out);
    return golden(paths, out);
  } catch (const cglab::UsageError& e) {
    std::cerr << "cglab_suite: usage: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cglab_suite: error: " << e.what() << "\n";
    return 1;
  }
}
