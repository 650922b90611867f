// Runs a program and collects its exit code, stdout, stderr and wall time: how the suite, the
// gallery and the tests run demos (each render is its own process, as a user's would be).
#pragma once
#include <string>
#include <vector>

namespace cglab {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal when killed by a signal
  std::string out;
  std::string err;
  double wall_ms = 0;
};

// `env` entries "NAME=VALUE" set a variable, "-NAME" removes it; the rest is inherited.
// argv[0] without a slash is looked up on PATH. Throws RuntimeError when the program cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env = {});

}  // namespace cglab
