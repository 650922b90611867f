// OSMesa backend: Mesa's off-screen renderer draws into memory we own. libOSMesa is loaded at run
// time, so EGL and window runs never pay for it. (Mesa 25.1 removed OSMesa; EGL stands alone.)
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <vector>

#include "backends/backend.h"
#include "backends/crash_guard.h"
#include "core/errors.h"

namespace cglab {

namespace {

struct OSMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs;
  decltype(&OSMesaMakeCurrent) make_current;
  decltype(&OSMesaDestroyContext) destroy_context;
  decltype(&OSMesaGetCurrentContext) get_current_context;
  decltype(&OSMesaGetProcAddress) get_proc_address;
};

const OSMesaApi& osmesa_api() {
  static const OSMesaApi api = [] {
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib)
      throw RuntimeError(std::string("osmesa backend: cannot load libOSMesa.so.8 (install libosmesa6): ") + dlerror());
    auto need = [lib](const char* name) {
      void* f = dlsym(lib, name);
      if (!f) throw RuntimeError(std::string("osmesa backend: libOSMesa lacks ") + name);
      return f;
    };
    OSMesaApi a;
    a.create_context_attribs = reinterpret_cast<decltype(a.create_context_attribs)>(need("OSMesaCreateContextAttribs"));
    a.make_current = reinterpret_cast<decltype(a.make_current)>(need("OSMesaMakeCurrent"));
    a.destroy_context = reinterpret_cast<decltype(a.destroy_context)>(need("OSMesaDestroyContext"));
    a.get_current_context = reinterpret_cast<decltype(a.get_current_context)>(need("OSMesaGetCurrentContext"));
    a.get_proc_address = reinterpret_cast<decltype(a.get_proc_address)>(need("OSMesaGetProcAddress"));
    return a;
  }();
  return api;
}

GLProc osmesa_proc(const char* name) { return reinterpret_cast<GLProc>(osmesa_api().get_proc_address(name)); }

class OSMesaBackend final : public Backend {
 public:
  explicit OSMesaBackend(const ContextRequest& request)
      : api_(osmesa_api()), pixels_(static_cast<size_t>(request.width) * request.height * 4) {
    if (request.needs.samples > 0) {
      throw RuntimeError("osmesa backend: OSMesa has no multisample framebuffer; use --backend egl");
    }
    // OSMesa always has a 16-bit accumulation buffer to offer.
    const int accum_bits =
        request.needs.accum_if_offered ? std::max(request.needs.accum_bits, 16) : request.needs.accum_bits;
    // Name/value pairs, one per line.
    // clang-format off
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, request.needs.depth_bits,
                           OSMESA_STENCIL_BITS, request.needs.stencil_bits,
                           OSMESA_ACCUM_BITS, accum_bits,
                           OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                           0};
    // clang-format on
    bool current = false;
    run_crash_guarded("osmesa backend: libOSMesa", [&] {
      context_ = api_.create_context_attribs(attribs, nullptr);
      current =
          context_ && api_.make_current(context_, pixels_.data(), GL_UNSIGNED_BYTE, request.width, request.height);
    });
    if (!context_) throw RuntimeError("osmesa backend: OSMesaCreateContextAttribs refused this framebuffer");
    if (!current) {
      api_.destroy_context(context_);
      throw RuntimeError("osmesa backend: OSMesaMakeCurrent failed");
    }
  }

  ~OSMesaBackend() override {
    // OSMesa cannot rebind an earlier context without its buffer, so it unbinds its own.
    if (api_.get_current_context() == context_) api_.make_current(nullptr, nullptr, 0, 0, 0);
    api_.destroy_context(context_);
  }

  ProcLoader proc_loader() const override { return osmesa_proc; }

 private:
  const OSMesaApi& api_;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> pixels_;
};

}  // namespace

std::unique_ptr<Backend> create_osmesa_backend(const ContextRequest& request) {
  return std::make_unique<OSMesaBackend>(request);
}

}  // namespace cglab
