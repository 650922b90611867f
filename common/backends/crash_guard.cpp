#include "backends/crash_guard.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iterator>

namespace cglab {

namespace {

constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE};

// Built before the step runs: the handler may only write and exit.
char crash_prefix[512];
size_t crash_prefix_length = 0;
char crash_suffix[512];
size_t crash_suffix_length = 0;

const char* crash_signal_name(int signal) {
  switch (signal) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGILL: return "SIGILL";
    default: return "SIGFPE";
  }
}

extern "C" void report_crash(int signal) {
  const char* name = crash_signal_name(signal);
  ssize_t ignored = write(STDERR_FILENO, crash_prefix, crash_prefix_length);
  ignored = write(STDERR_FILENO, name, std::strlen(name));
  ignored = write(STDERR_FILENO, crash_suffix, crash_suffix_length);
  (void)ignored;
  _exit(1);
}

void keep(char* buffer, size_t capacity, size_t* length, const std::string& text) {
  *length = std::min(text.size(), capacity);
  std::memcpy(buffer, text.data(), *length);
}

}  // namespace

void run_crash_guarded(const std::string& what, const std::function<void()>& step) {
  keep(crash_prefix, sizeof crash_prefix, &crash_prefix_length,
       std::string(program_invocation_short_name) + ": error: " + what + " crashed (");
  const char* driver = std::getenv("GALLIUM_DRIVER");
  std::string suffix = ")";
  if (driver && *driver) {
    suffix += " with GALLIUM_DRIVER=" + std::string(driver) +
              ": unset it or name a driver this Mesa has (llvmpipe or softpipe on Debian 12)";
  }
  keep(crash_suffix, sizeof crash_suffix, &crash_suffix_length, suffix + "\n");
  struct sigaction action {};
  action.sa_handler = report_crash;
  sigfillset(&action.sa_mask);
  struct sigaction saved[std::size(kCrashSignals)]{};
  for (size_t i = 0; i < std::size(kCrashSignals); ++i) sigaction(kCrashSignals[i], &action, &saved[i]);
  const auto restore = [&] {
    for (size_t i = 0; i < std::size(kCrashSignals); ++i) sigaction(kCrashSignals[i], &saved[i], nullptr);
  };
  try {
    step();
  } catch (...) {
    restore();
    throw;
  }
  restore();
}

}  // namespace cglab
