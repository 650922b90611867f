// The file of --batch: one render per line, each a JSON object (JSON Lines); blank lines are
// skipped. Every key is optional:
//   {"variant": "stencil_buffer", "set": {"star_radius": 0.8, "func": "notequal"}, "time": 0.5,
//    "size": "256x256", "out": "a.png", "compare": "golden.png", "diff": "a-diff.png", "fresh": true}
// variant (default the first), set (parameter values over the variant's preset, as strings or
// numbers), time (animation seconds, default 0), size (default --size), out/compare/diff (as the
// options of one render), fresh (render in a new context even where the previous line's could be
// reused). `{}` renders the first variant and writes nothing but its JSON line.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/params.h"

namespace cglab {

struct BatchLine {
  int number = 0;  // 1-based, in the file
  std::optional<std::string> variant;
  Settings settings;
  double time = 0;
  std::optional<std::string> size;
  std::string out, compare, diff;
  bool fresh = false;
};

// Throws UsageError naming the file and the line for a malformed batch: not a readable regular
// file, over 16 MiB, no render at all, a line that is not a JSON object, an unknown key, or a value
// of the wrong type (what each value means is checked by the program, also before any render).
std::vector<BatchLine> read_batch(const std::string& path);

}  // namespace cglab
