// A missing or broken libOSMesa/libEGL, and a Mesa driver that does not exist, as a user meets
// them: one line on stderr naming the library or the variable, exit 1, never a crash. The broken
// libraries lie in a folder on LD_LIBRARY_PATH: a file that is no shared library at all, and a
// real shared library (zlib's) under the backend's name, which lacks every entry point.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "process.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

const std::string bin_dir = CGLAB_BIN_DIR;
const std::string scratch = CGLAB_SCRATCH_DIR;

std::string zlib_path() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&crc32), &info) || !info.dli_fname) return "";
  return info.dli_fname;
}

// A library folder holding `library` as `kind`: "garbage" (text) or "foreign" (zlib).
std::string library_folder(const std::string& library, const std::string& kind) {
  const std::string folder = scratch + "/libs-" + kind + "-" + library;
  fs::remove_all(folder);
  fs::create_directories(folder);
  if (kind == "garbage") {
    std::ofstream(folder + "/" + library) << "this is not a shared library\n";
  } else {
    fs::copy_file(zlib_path(), folder + "/" + library);
  }
  return folder;
}

ProcessResult render(const std::string& backend, const std::vector<std::string>& env) {
  return run_process({bin_dir + "/stencil_mask", "--backend", backend, "--size", "8x8"}, env);
}

void expect_one_line_failure(const ProcessResult& r, const std::string& expected, const std::string& what) {
  EXPECT_EQ(r.exit_code, 1) << what << "\nstderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": not one line on stderr: " << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << what << ": " << r.err;
}

TEST(BackendLibraries, ABrokenOrForeignLibraryIsOneLine) {
  ASSERT_FALSE(zlib_path().empty());
  struct Case {
    std::string backend, library, kind, expected;
  };
  const std::vector<Case> cases = {
      {"osmesa", "libOSMesa.so.8", "garbage", "osmesa backend: cannot load libOSMesa.so.8"},
      {"osmesa", "libOSMesa.so.8", "foreign", "osmesa backend: libOSMesa lacks OSMesaCreateContextAttribs"},
      {"egl", "libEGL.so.1", "garbage", "egl backend: cannot load libEGL.so.1"},
      {"egl", "libEGL.so.1", "foreign", "egl backend: libEGL lacks eglGetProcAddress"}};
  for (const Case& c : cases) {
    const ProcessResult r = render(c.backend, {"LD_LIBRARY_PATH=" + library_folder(c.library, c.kind)});
    expect_one_line_failure(r, c.expected, c.backend + " with a " + c.kind + " " + c.library);
  }
}

// Debian 12's libOSMesa dereferences a null screen when GALLIUM_DRIVER names no driver it has
// (bogus, also zink, swr, d3d12); its libEGL fails to initialise and warns.
TEST(BackendLibraries, AnUnknownGalliumDriverIsOneLineNotACrash) {
  expect_one_line_failure(render("osmesa", {"GALLIUM_DRIVER=bogus"}), "osmesa backend: ", "osmesa");
  expect_one_line_failure(render("egl", {"GALLIUM_DRIVER=bogus"}), "egl backend: ", "egl");
  const ProcessResult softpipe = render("osmesa", {"GALLIUM_DRIVER=softpipe"});
  EXPECT_EQ(softpipe.exit_code, 0) << softpipe.err;
}

}  // namespace
}  // namespace cglab
