#include "suite.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "core/files.h"

namespace cglab::suite {

namespace {

constexpr std::size_t kMaxTextBytes = std::size_t(64) << 20;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

std::vector<std::string> ask(const Paths& paths, const std::string& demo, const std::string& flag) {
  const ProcessResult r = run_process({paths.bin_dir + "/" + demo, flag});
  if (r.exit_code != 0) throw RuntimeError(demo + " " + flag + " failed: " + r.err);
  return lines(r.out);
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// The batch file: one JSON object per job, line k for job k.
std::string batch_text(const std::vector<RenderJob>& jobs) {
  std::string text;
  for (const RenderJob& job : jobs) {
    nlohmann::json set = nlohmann::json::object();
    for (const std::string& s : job.settings) {
      const auto eq = s.find('=');
      if (eq == std::string::npos) throw RuntimeError("setting '" + s + "' is not KEY=VALUE");
      set[s.substr(0, eq)] = s.substr(eq + 1);
    }
    nlohmann::json line = {{"variant", job.variant}, {"set", set}, {"out", job.out_png}};
    if (job.fresh) line["fresh"] = true;
    text += line.dump() + "\n";
  }
  return text;
}

}  // namespace

std::string read_text(const std::string& path) { return read_input_file(path, kMaxTextBytes); }

void write_text_atomic(const std::string& path, const std::string& text) { write_file_atomic(path, text); }

std::vector<std::string> demos(const Paths& paths) {
  if (!std::filesystem::is_regular_file(paths.demo_list))
    throw RuntimeError("cannot read the demo list " + paths.demo_list + " (configure first)");
  return lines(read_text(paths.demo_list));
}

std::vector<std::string> variants(const Paths& paths, const std::string& demo) {
  return ask(paths, demo, "--list-variants");
}

std::vector<std::string> backends(const Paths& paths, const std::string& demo) {
  return ask(paths, demo, "--list-backends");
}

std::string golden_backend(const Paths& paths) {
  for (const auto& b : backends(paths, demos(paths).at(0))) {
    if (b != "window") return b;  // --list-backends lists osmesa before egl
  }
  throw RuntimeError("no headless backend was built");
}

std::string golden_path(const Paths& paths, const std::string& demo, const std::string& variant) {
  return paths.golden_dir + "/" + demo + "/" + variant + ".png";
}

void make_folders(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw RuntimeError("cannot create " + path + ": " + ec.message());
}

Batch render_batch(const Paths& paths, const std::string& demo, const std::string& backend,
                   const std::vector<RenderJob>& jobs, const std::vector<std::string>& env) {
  if (jobs.empty()) return {};
  for (const RenderJob& job : jobs) {
    make_folders(std::filesystem::path(job.out_png).parent_path().string());
    // What an earlier run left here must not pass for this run's pictures.
    const std::string stem = job.out_png.substr(0, job.out_png.size() - 4);
    for (const std::string& stale : {job.out_png, stem + ".golden.png", stem + ".diff.png"})
      std::filesystem::remove(stale);
  }
  const std::string file =
      (std::filesystem::path(jobs.front().out_png).parent_path() / (demo + "." + backend + ".batch")).string();
  {
    std::ofstream f(file);
    f << batch_text(jobs);
    if (!f) throw RuntimeError("cannot write " + file);
  }
  const std::string size = std::to_string(kGoldenSize) + "x" + std::to_string(kGoldenSize);
  std::vector<std::string> argv = {paths.bin_dir + "/" + demo, "--backend", backend, "--size", size, "--batch", file};
  if (backend == "window") {
    argv.push_back("--frames");
    argv.push_back(std::to_string(kWindowFrames));
  }
  const ProcessResult r = run_process(argv, env);
  const std::string on = demo + " on " + backend;
  if (r.exit_code != 0 && r.exit_code != 1) {
    // Exit 2 is a malformed batch; a signal may have cut it short: the lines printed still count.
    if (r.exit_code == 2 || r.out.empty())
      throw RuntimeError(on + " --batch exited " + std::to_string(r.exit_code) + ": " + first_line(r.err));
  }
  Batch batch;
  batch.wall_ms = r.wall_ms;
  Render missing;  // what a job whose line never came shows
  missing.error = on + " --batch exited " + std::to_string(r.exit_code) + " before this render: " + first_line(r.err);
  batch.renders.assign(jobs.size(), missing);
  for (const std::string& text : lines(r.out)) {
    try {
      const auto j = nlohmann::json::parse(text);
      const int line = j.at("line").get<int>();
      if (line < 1 || line > int(jobs.size())) throw RuntimeError(on + " --batch printed line " + std::to_string(line));
      Render& render = batch.renders[line - 1];
      if (j.contains("error")) {
        render.error = j["error"].get<std::string>();
      } else {
        render = Render{"",
                        j.at("render_ms").get<double>(),
                        j.at("GL_RENDERER").get<std::string>(),
                        j.at("context").get<int>(),
                        j.value("section", ""),
                        j.value("summary", ""),
                        j.value("variant_meaning", ""),
                        {}};
        const nlohmann::json metrics = j.value("metrics", nlohmann::json::object());
        for (const auto& [name, value] : metrics.items())
          if (value.is_number()) render.metrics[name] = value.get<double>();
      }
    } catch (const nlohmann::json::exception& e) {
      throw RuntimeError(on + " --batch printed no valid JSON line: " + e.what());
    }
  }
  return batch;
}

Check check(const Paths& paths, const std::string& demo, const std::string& variant, const std::string& png,
            bool always_diff) {
  Check c;
  const std::string golden_file = golden_path(paths, demo, variant);
  try {
    const Tolerance tolerance = tolerance_for(paths.golden_dir + "/tolerances.json", demo, variant);
    const Image frame = read_png(png);
    const Image golden = read_png(golden_file);
    c.result = compare_images(frame, golden, tolerance);
    const std::string stem = png.substr(0, png.size() - 4);
    if (!c.result->passed) write_png_atomic(golden, stem + ".golden.png");
    if (!c.result->passed || always_diff)
      write_png_atomic(amplified_difference(frame, golden, tolerance), stem + ".diff.png");
  } catch (const RuntimeError& e) {
    c.problem = e.what();
  }
  return c;
}

}  // namespace cglab::suite
