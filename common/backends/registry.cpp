// Picks a backend by name. OSMesa and EGL are compiled in where their headers were found; the
// window backend lives in lib/libcglab_window.so so that headless runs never load GLFW or X11.
#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

#include "backends/backend.h"
#include "backends/gl.h"
#include "core/errors.h"

namespace cglab {

std::vector<std::string> built_backends() {
  std::vector<std::string> names;
#ifdef CGLAB_HAVE_OSMESA
  names.push_back("osmesa");
#endif
#ifdef CGLAB_HAVE_EGL
  names.push_back("egl");
#endif
#ifdef CGLAB_HAVE_WINDOW
  names.push_back("window");
#endif
  return names;
}

bool is_headless(const std::string& backend) { return backend != "window"; }

void* load_module_symbol(const std::string& file, const char* symbol) {
  char exe[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  std::string dir = n > 0 ? std::string(exe, n) : std::string(".");
  dir = dir.substr(0, dir.find_last_of('/'));
  const std::string path = dir + "/../lib/" + file;
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) throw RuntimeError("cannot load " + path + ": " + dlerror());
  void* sym = dlsym(lib, symbol);
  if (!sym) throw RuntimeError(path + " lacks " + symbol);
  return sym;
}

std::unique_ptr<Backend> create_backend(const std::string& name, const ContextRequest& request) {
#ifdef CGLAB_HAVE_OSMESA
  if (name == "osmesa") return create_osmesa_backend(request);
#endif
#ifdef CGLAB_HAVE_EGL
  if (name == "egl") return create_egl_backend(request);
#endif
#ifdef CGLAB_HAVE_WINDOW
  if (name == "window") {
    using Create = WindowBackend* (*)(const ContextRequest*);
    auto create = reinterpret_cast<Create>(load_module_symbol("libcglab_window.so", "cglab_create_window_backend"));
    return std::unique_ptr<Backend>(create(&request));
  }
#endif
  throw RuntimeError("backend " + name + " was not built (its headers were missing at configure time)");
}

}  // namespace cglab

namespace cglab {

std::unique_ptr<Backend> create_fitting_headless_backend(const ContextRequest& request) {
  std::string reasons;
  for (const auto& name : built_backends()) {
    if (!is_headless(name)) continue;
    try {
      auto backend = create_backend(name, request);
      load_gl(*backend, request.needs);
      return backend;
    } catch (const RuntimeError& e) {
      reasons += std::string(reasons.empty() ? "" : "; ") + e.what();
    }
  }
  throw RuntimeError("no headless backend has this framebuffer: " + reasons);
}

}  // namespace cglab
