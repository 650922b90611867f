// What the gallery, `make golden`, `make bench` and the golden tests share: the list of demos and
// their variants, the renders of one demo on one backend in one process (--batch), and the
// comparison with golden/<demo>/<variant>.png.
#pragma once
#include <map>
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

// One render of a batch: a variant, parameters over its preset, the PNG it writes.
struct RenderJob {
  std::string variant;
  std::vector<std::string> settings;  // KEY=VALUE
  std::string out_png;
  bool fresh = false;  // in a new context even where the last render's would do
};

struct Render {
  std::string error;                      // why it did not render; empty when it did
  double render_ms = 0;                   // from its JSON line
  std::string renderer;                   // GL_RENDERER
  int context = 0;                        // which of the batch's contexts drew it (1, 2, ...)
  std::string section, summary, meaning;  // the demo's lecture section and summary, the variant's text
  std::map<std::string, double> metrics;  // its --json metrics that are numbers
  bool rendered() const { return error.empty(); }
};

struct Batch {
  std::vector<Render> renders;  // one per job, in the jobs' order
  double wall_ms = 0;           // the whole process
};

struct Check {
  std::optional<CompareResult> result;  // empty when the golden is missing or unreadable
  std::string problem;                  // why there is no result
  bool passed() const { return result && result->passed; }
};

constexpr int kGoldenSize = 256;
// A window draws each variant twice and the second frame is compared: a redraw must give the same
// picture (a frame that left state behind would not).
constexpr int kWindowFrames = 2;

std::vector<std::string> demos(const Paths& paths);
std::vector<std::string> variants(const Paths& paths, const std::string& demo);
std::vector<std::string> backends(const Paths& paths, const std::string& demo);
// The backend goldens are rendered on: osmesa, or egl where OSMesa is not built (Mesa >= 25.1).
std::string golden_backend(const Paths& paths);
std::string golden_path(const Paths& paths, const std::string& demo, const std::string& variant);

// Renders every job of `demo` on `backend` in one process (`--batch`, its file written beside the
// first job's PNG) at the golden size, a window for kWindowFrames frames each; `env` as for
// run_process. Removes what an earlier run left at each PNG first. A render that fails carries its
// error; throws RuntimeError when the process fails as a whole (e.g. a malformed batch).
Batch render_batch(const Paths& paths, const std::string& demo, const std::string& backend,
                   const std::vector<RenderJob>& jobs, const std::vector<std::string>& env = {});

// Compares a render with its golden. On failure writes <png>.golden.png and <png>.diff.png beside it,
// <png>.diff.png also on success where `always_diff`.
Check check(const Paths& paths, const std::string& demo, const std::string& variant, const std::string& png,
            bool always_diff = false);

// A text file of the suite's (at most 64 MiB) read whole with core/files.h read_input_file;
// throws RuntimeError when it cannot be read.
std::string read_text(const std::string& path);
// core/files.h write_file_atomic: no reader sees half a file.
void write_text_atomic(const std::string& path, const std::string& text);

// Creates a folder and its parents.
void make_folders(const std::string& path);

}  // namespace cglab::suite
