// The two ways a demo run can fail: a bad command line (exit 2) or a runtime problem (exit 1).
// Both end with one clear line on stderr, written by run_demo.
#pragma once
#include <stdexcept>
#include <string>

namespace cglab {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RuntimeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace cglab
