// Wall time of frames and set-up, for --json and --bench.
#pragma once
#include <chrono>

namespace cglab {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace cglab
