// A library call that may crash on a bad environment (libOSMesa dereferences a null screen when
// GALLIUM_DRIVER names a driver this Mesa lacks) runs inside a guard that turns the crash into
// the one line every failure ends with, and exit code 1.
#pragma once
#include <functional>
#include <string>

namespace cglab {

// Runs `step`. Should it crash (SIGSEGV, SIGBUS, SIGILL, SIGFPE), prints
// "<program>: error: <what> crashed (SIGSEGV)" and, when GALLIUM_DRIVER is set, which driver was
// asked for, then exits with 1. The signal handlers in place before are restored afterwards.
void run_crash_guarded(const std::string& what, const std::function<void()>& step);

}  // namespace cglab
