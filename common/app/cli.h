// The command line every demo shares: its options, their parsing (CLI11) and the checks of option
// combinations. run_demo() (demo.h) parses, hands the options to the Program and turns each error
// into its one line on stderr and its exit code.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cglab {

struct Options {
  std::string backend;  // as given; Program::run resolves it with choose_backend
  bool headless = false;
  std::optional<std::string> variant;  // none: the first
  bool list_variants = false, long_listing = false, list_params = false, list_backends = false;
  int width = 512, height = 512;  // --size
  double time = 0;
  int frames = 0;
  std::vector<std::string> sets;
  std::string out, compare, diff;
  bool json = false, bench = false;
  std::string batch;
};

// "WxH", each side 1..8192; throws UsageError whose message starts with `what` (e.g. "--size").
std::pair<int, int> parse_size(const std::string& text, const std::string& what);

// The backend that runs: --backend, the first headless one for --headless, else the window.
// Throws RuntimeError when it was not built.
std::string choose_backend(const Options& options);
bool uses_window(const Options& options);

}  // namespace cglab
