// The smallest value of a quality knob at which a render comes out right, found by rendering: the
// search behind zfighting's measured clean separation, usable for any knob whose renders go wrong
// below some threshold and stay right above it (a monotonic `fails`).
//
// Contract: start > 0 and max > 0. From min(start, max) the search doubles (while `fails`) or
// halves (while not, down to start/1024) until the answer changes, then bisects `steps` times on
// a log scale, so the result is within a factor 2^(2^-steps) above the threshold. It returns the
// smallest value seen that does not fail, or NaN when even `max` fails. `fails` is called about
// steps + log2(result/start) + 2 times.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>

namespace cglab {

inline double smallest_passing(double start, double max, const std::function<bool(double)>& fails, int steps = 10) {
  double lo = std::min(start, max), hi = lo;
  if (fails(lo)) {
    do {
      lo = hi;
      hi = std::min(2 * hi, max);
      if (lo == max) return NAN;
    } while (fails(hi));
  } else {
    do {
      hi = lo;
      lo /= 2;
    } while (lo > start / 1024 && !fails(lo));
  }
  for (int i = 0; i < steps; ++i) {
    const double mid = std::sqrt(lo * hi);
    (fails(mid) ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace cglab
