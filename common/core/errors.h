// The ways a demo run can fail: a bad command line (exit 2), a runtime problem (exit 1), or a
// programming error inside the demo (exit 1, "internal error: ..."), never blamed on the user.
// Each ends with one clear line on stderr, written by run_demo.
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

// The demo's code broke a contract of the base (e.g. asked for a parameter it never declared).
struct InternalError : std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace cglab
