// What the gallery, `make golden`, `make bench` and the golden tests share: the list of demos and
// their variants, one render as its own process, and the comparison with golden/<demo>/<variant>.png.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "compare/compare.h"
#include "process.h"

namespace cglab::suite {

struct Paths {
  std::string bin_dir;     // build/bin
  std::string demo_list;   // build/demos.txt
  std::string golden_dir;  // golden
};

struct RenderJob {
  std::string demo, variant, backend;
  std::vector<std::string> settings;  // KEY=VALUE for --set
  std::string out_png;
};

struct Render {
  ProcessResult process;
  double render_ms = 0;  // from the demo's --json
  std::string renderer;  // GL_RENDERER
};

struct Check {
  std::optional<CompareResult> result;  // empty when the golden is missing or unreadable
  std::string problem;                  // why there is no result
  bool passed() const { return result && result->passed; }
};

constexpr int kGoldenSize = 256;
constexpr int kWindowFrames = 3;

std::vector<std::string> demos(const Paths& paths);
std::vector<std::string> variants(const Paths& paths, const std::string& demo);
std::vector<std::string> backends(const Paths& paths, const std::string& demo);
// The backend goldens are rendered on: osmesa, or egl where OSMesa is not built (Mesa >= 25.1).
std::string golden_backend(const Paths& paths);
std::string golden_path(const Paths& paths, const std::string& demo, const std::string& variant);

// Renders at the golden size (a window for kWindowFrames frames). Throws RuntimeError on failure.
Render render(const Paths& paths, const RenderJob& job);

// Compares a render with its golden. On failure writes <png>.golden.png and <png>.diff.png beside it.
Check check(const Paths& paths, const std::string& demo, const std::string& variant, const std::string& png);

// Creates a folder and its parents.
void make_folders(const std::string& path);

}  // namespace cglab::suite
