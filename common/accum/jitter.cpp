#include "accum/jitter.h"

#include <cmath>

#include "core/errors.h"

namespace cglab::accum {

namespace {

// k with k·k = n, or 0.
int square_side(int n) {
  const int k = int(std::lround(std::sqrt(double(std::max(n, 0)))));
  return k * k == n ? k : 0;
}

}  // namespace

std::span<const JitterPoint> redbook_table(int size) {
  switch (size) {
    case 2: return kJitter2;
    case 3: return kJitter3;
    case 4: return kJitter4;
    case 8: return kJitter8;
    case 15: return kJitter15;
    case 24: return kJitter24;
    case 66: return kJitter66;
    default: return {};
  }
}

bool has_jitter_offsets(int passes) { return !redbook_table(passes).empty() || square_side(passes) > 0; }

std::string jitter_offset_counts() {
  return "1, 2, 3, 4, 8, 15, 24, 66 (the Red Book's tables) or a square (16, 64, 256, ...)";
}

void check_jitter_offsets(int passes) {
  if (!has_jitter_offsets(passes)) {
    throw UsageError(std::to_string(passes) + " passes have no jitter offsets: use " + jitter_offset_counts());
  }
}

std::vector<JitterPoint> jitter_offsets(int passes) {
  const std::span<const JitterPoint> table = redbook_table(passes);
  if (!table.empty()) return {table.begin(), table.end()};
  check_jitter_offsets(passes);
  const int k = square_side(passes);
  std::vector<JitterPoint> grid;
  grid.reserve(size_t(passes));
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < k; ++i) grid.push_back({float((i + 0.5) / k - 0.5), float((j + 0.5) / k - 0.5)});
  }
  return grid;
}

}  // namespace cglab::accum
