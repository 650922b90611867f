#include "suite.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"

namespace cglab::suite {

namespace {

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

}  // namespace

std::vector<std::string> demos(const Paths& paths) {
  std::ifstream in(paths.demo_list);
  if (!in) throw RuntimeError("cannot read the demo list " + paths.demo_list + " (configure first)");
  std::stringstream text;
  text << in.rdbuf();
  return lines(text.str());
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

Render render(const Paths& paths, const RenderJob& job) {
  make_folders(std::filesystem::path(job.out_png).parent_path().string());
  // What an earlier run left here must not pass for this run's pictures.
  const std::string stem = job.out_png.substr(0, job.out_png.size() - 4);
  for (const std::string& stale : {job.out_png, stem + ".golden.png", stem + ".diff.png"})
    std::filesystem::remove(stale);
  const std::string size = std::to_string(kGoldenSize) + "x" + std::to_string(kGoldenSize);
  std::vector<std::string> argv = {paths.bin_dir + "/" + job.demo,
                                   "--backend",
                                   job.backend,
                                   "--variant",
                                   job.variant,
                                   "--size",
                                   size,
                                   "--out",
                                   job.out_png,
                                   "--json"};
  if (job.backend == "window") {
    argv.push_back("--frames");
    argv.push_back(std::to_string(kWindowFrames));
  }
  for (const auto& s : job.settings) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  Render r;
  r.process = run_process(argv);
  if (r.process.exit_code != 0) {
    throw RuntimeError(job.demo + "/" + job.variant + " on " + job.backend + " exited " +
                       std::to_string(r.process.exit_code) + ": " + r.process.err);
  }
  try {
    const auto info = nlohmann::json::parse(r.process.out);
    r.render_ms = info.at("render_ms").get<double>();
    r.renderer = info.at("GL_RENDERER").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw RuntimeError(job.demo + " --json printed no valid JSON: " + e.what());
  }
  return r;
}

Check check(const Paths& paths, const std::string& demo, const std::string& variant, const std::string& png) {
  Check c;
  const std::string golden_file = golden_path(paths, demo, variant);
  try {
    const Tolerance tolerance = tolerance_for(paths.golden_dir + "/tolerances.json", demo, variant);
    const Image frame = read_png(png);
    const Image golden = read_png(golden_file);
    c.result = compare_images(frame, golden, tolerance);
    if (!c.result->passed) {
      const std::string stem = png.substr(0, png.size() - 4);
      write_png_atomic(golden, stem + ".golden.png");
      write_png_atomic(amplified_difference(frame, golden, tolerance), stem + ".diff.png");
    }
  } catch (const RuntimeError& e) {
    c.problem = e.what();
  }
  return c;
}

}  // namespace cglab::suite
