// cglab_suite — renders every variant of every demo, one process per demo and backend (--batch),
// and loads OpenImageIO once for all comparisons.
//   gallery: render on the given backends, compare with the goldens, write the self-contained
//            folder of index.html, report.json and exercises.html (tools/gallery.h), "[n/N] demo/variant"
//            as it goes, the failures and the counts at the end; exit 1 when any image differs.
//   golden:  render on osmesa (egl without OSMesa) and rewrite only the goldens that are missing or fail (never in CI).
//   bench:   every demo's --bench on every headless backend into <out>/<demo>.csv (none for a demo
//            without a quality sweep), plotted into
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
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "exercise_page.h"
#include "gallery.h"
#include "suite.h"

namespace cglab::suite {

namespace {

struct Entry {
  std::string demo, variant, backend, png;
  double render_ms = 0;
  double batch_ms = 0;  // the demo's whole process on this backend
  Render render;        // what the demo said about itself and the context
  Check check;
  std::string render_error;
  bool passed() const { return render_error.empty() && check.passed(); }
};

std::string status_of(const Entry& e) {
  if (!e.render_error.empty()) return "error";
  if (!e.check.result) return "no golden";
  return e.check.result->passed ? "ok" : "DIFFERS";
}

// Every variant of the demos in `only` (all where empty) on each wanted backend the demo has, one
// process per demo and backend (--batch), printing "[n/N] demo/variant backend status" as each
// render is checked. `diffs`: a difference picture for every comparison, not only the failing ones.
std::vector<Entry> render_all(const Paths& paths, const std::vector<std::string>& wanted, const std::string& out,
                              const std::vector<std::string>& only = {}, bool diffs = false) {
  struct Planned {
    std::string demo;
    std::vector<std::string> backends, variants;
  };
  std::vector<Planned> plan;
  size_t total = 0;
  for (const auto& demo : demos(paths)) {
    if (!only.empty() && std::find(only.begin(), only.end(), demo) == only.end()) continue;
    Planned p{demo, {}, variants(paths, demo)};
    const auto built = backends(paths, demo);
    for (const auto& backend : wanted)
      if (std::find(built.begin(), built.end(), backend) != built.end()) p.backends.push_back(backend);
    total += p.backends.size() * p.variants.size();
    plan.push_back(std::move(p));
  }
  std::vector<Entry> entries;
  for (const Planned& p : plan) {
    for (const auto& backend : p.backends) {
      std::vector<RenderJob> jobs;
      for (const auto& variant : p.variants)
        jobs.push_back({variant, {}, out + "/" + backend + "/" + p.demo + "/" + variant + ".png"});
      Batch batch;
      std::string batch_error;
      try {
        batch = render_batch(paths, p.demo, backend, jobs);
      } catch (const RuntimeError& err) {
        batch_error = err.what();
      }
      for (size_t i = 0; i < jobs.size(); ++i) {
        Entry e;
        e.demo = p.demo;
        e.variant = jobs[i].variant;
        e.backend = backend;
        e.png = jobs[i].out_png;
        e.batch_ms = batch.wall_ms;
        e.render_error = batch_error.empty() ? batch.renders[i].error : batch_error;
        if (e.render_error.empty()) {
          e.render = batch.renders[i];
          e.render_ms = e.render.render_ms;
          e.check = check(paths, p.demo, e.variant, e.png, diffs);
        }
        std::cout << "[" << entries.size() + 1 << "/" << total << "] " << e.demo << "/" << e.variant << " " << backend
                  << " " << status_of(e) << std::endl;
        entries.push_back(std::move(e));
      }
    }
  }
  return entries;
}

std::string relative(const std::string& path, const std::string& base) {
  return std::filesystem::relative(path, base).string();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

// The checkout's commit as git describes it, "+changes" where files differ from it.
std::string commit_of_checkout() {
  try {
    const ProcessResult r = run_process({"git", "describe", "--always", "--dirty=+changes"});
    if (r.exit_code == 0) return r.out.substr(0, r.out.find('\n'));
  } catch (const RuntimeError&) {  // no git: the report says so
  }
  return "unknown (not a git checkout)";
}

// The entries as the gallery's rows (one per variant, a render per backend), with the goldens
// copied into <out>/golden and every path relative to `out`.
GalleryRun gallery_run(const Paths& paths, const std::vector<Entry>& entries, const std::vector<std::string>& wanted,
                       const std::string& out) {
  GalleryRun run{utc_now(), commit_of_checkout(), kGoldenSize, wanted, {}, {}};
  std::map<std::string, size_t> row_of;  // "demo/variant": the entries come backend by backend
  for (const Entry& e : entries) {
    const auto [found, added] = row_of.emplace(e.demo + "/" + e.variant, run.rows.size());
    if (added) {
      GalleryRow row;
      row.demo = e.demo;
      row.variant = e.variant;
      const std::string golden = golden_path(paths, e.demo, e.variant);
      if (std::filesystem::is_regular_file(golden)) {
        row.golden = "golden/" + e.demo + "/" + e.variant + ".png";
        make_folders(out + "/golden/" + e.demo);
        std::filesystem::copy_file(golden, out + "/" + row.golden, std::filesystem::copy_options::overwrite_existing);
      }
      run.rows.push_back(row);
    }
    GalleryRow& row = run.rows[found->second];
    if (e.render_error.empty()) {
      row.section = e.render.section;
      row.summary = e.render.summary;
      row.meaning = e.render.meaning;
      run.renderers.emplace(e.backend, e.render.renderer);
    }
    if (e.check.result) row.tolerance = e.check.result->tolerance;
    GalleryRender& r = row.renders[e.backend];
    r.render_ms = e.render_ms;
    r.compared = e.check.result;
    r.error = !e.render_error.empty() ? e.render_error : e.check.problem;
    if (std::filesystem::exists(e.png)) r.png = relative(e.png, out);
    const std::string diff = e.png.substr(0, e.png.size() - 4) + ".diff.png";
    if (std::filesystem::exists(diff)) r.diff = relative(diff, out);
  }
  return run;
}

int gallery(const Paths& paths, const std::vector<std::string>& wanted, const std::vector<std::string>& only,
            const std::string& exercise_page, const std::string& out) {
  make_folders(out);
  const auto entries = render_all(paths, wanted, out, only, true);
  const GalleryRun run = gallery_run(paths, entries, wanted, out);
  write_gallery(run, out);
  if (!exercise_page.empty()) write_exercise_pages(exercise_page, out);
  for (const Entry& e : entries) {
    if (e.passed()) continue;
    std::cout << "FAILED " << e.demo << "/" << e.variant << " on " << e.backend << ": " << status_of(e);
    if (e.check.result) {
      std::cout << ", " << describe(*e.check.result);
    }
    const std::string why = !e.render_error.empty() ? e.render_error : e.check.problem;
    std::cout << (why.empty() ? "" : ", " + why) << "\n";
  }
  const GalleryCounts c = count(run);
  std::cout << "gallery: " << c.passed << " passed, " << c.failed << " failed (variants; renders: " << c.renders_passed
            << " passed, " << c.renders_failed << " failed)\nwrote " << out << "/index.html and " << out
            << "/report.json\n";
  return c.failed == 0 ? 0 : 1;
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
              << (e.check.result ? " (" + describe(*e.check.result) + ")" : "") << "\n";
    ++written;
  }
  std::cout << "golden: " << written << " written; review them with git diff before committing\n";
  return errors ? 1 : 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// What a demo without a quality sweep answers --bench with (exit 2; app/bench_runner.h).
constexpr const char* kNoSweep = "has no quality sweep";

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
    bool header = false, sweep = true;
    for (const auto& backend : backends(paths, demo)) {
      if (backend == "window") continue;
      const ProcessResult r =
          run_process({paths.bin_dir + "/" + demo, "--backend", backend, "--bench", "--size", bench_size});
      if (r.exit_code == 2 && r.err.find(kNoSweep) != std::string::npos) {
        sweep = false;
        break;
      }
      if (r.exit_code != 0) throw RuntimeError(demo + " --bench on " + backend + " failed: " + r.err);
      std::istringstream rows(r.out);
      std::string line;
      std::getline(rows, line);
      if (!header) csv << line << "\n";
      header = true;
      while (std::getline(rows, line)) csv << line << "\n";
    }
    if (!sweep) {  // no CSV and no plot, also none left from an earlier run
      std::filesystem::remove(out + "/" + demo + ".csv");
      std::filesystem::remove(out + "/" + demo + ".png");
      std::cout << "== " << demo << ": no quality sweep\n";
      continue;
    }
    write_text_atomic(out + "/" + demo + ".csv", csv.str());
    std::cout << "== " << demo << "\n" << csv.str();
    const std::string script = plots + "/" + demo + ".gp";
    if (!plots.empty() && std::filesystem::exists(script)) {
      plot(script, out + "/" + demo + ".csv", out + "/" + demo + ".png");
    } else if (!plots.empty()) {
      std::cout << "no plot: " << script << " does not exist\n";
    }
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
  std::vector<std::string> gallery_only;
  std::string gallery_exercises;
  gallery_cmd->add_option("--only", gallery_only, "these demos only (DEMO,DEMO)")->delimiter(',');
  gallery_cmd->add_option("--exercises", gallery_exercises, "the exercise page to convert (docs/exercises.md)");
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
    if (gallery_cmd->parsed()) return gallery(paths, backends_wanted, gallery_only, gallery_exercises, out);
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
