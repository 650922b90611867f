// EGL backend on Mesa's surfaceless platform: no display server, a pbuffer surface whose config
// has exactly the depth, stencil and sample counts the scene asks for (or the smallest superset).
// libEGL is loaded at run time. EGL configs never have an accumulation buffer (accum_if_offered
// gets none).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "backends/backend.h"
#include "core/errors.h"

namespace cglab {

namespace {

struct EGLApi {
  PFNEGLGETPROCADDRESSPROC get_proc_address;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display;
  PFNEGLINITIALIZEPROC initialize;
  PFNEGLGETCONFIGSPROC get_configs;
  PFNEGLGETCONFIGATTRIBPROC get_config_attrib;
  PFNEGLBINDAPIPROC bind_api;
  PFNEGLCREATEPBUFFERSURFACEPROC create_pbuffer_surface;
  PFNEGLCREATECONTEXTPROC create_context;
  PFNEGLMAKECURRENTPROC make_current;
  PFNEGLDESTROYCONTEXTPROC destroy_context;
  PFNEGLDESTROYSURFACEPROC destroy_surface;
  PFNEGLGETCURRENTCONTEXTPROC get_current_context;
  PFNEGLGETCURRENTSURFACEPROC get_current_surface;
  PFNEGLGETCURRENTDISPLAYPROC get_current_display;
  PFNEGLGETERRORPROC get_error;
  EGLDisplay display;
};

[[noreturn]] void fail(const std::string& what) { throw RuntimeError("egl backend: " + what); }

const EGLApi& egl_api() {
  static const EGLApi api = [] {
    // Mesa's warnings would be a second line before ours; EGL_LOG_LEVEL set by the user still counts.
    setenv("EGL_LOG_LEVEL", "fatal", 0);
    void* lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!lib) fail(std::string("cannot load libEGL.so.1 (install libegl1 and libegl-mesa0): ") + dlerror());
    EGLApi a{};
    auto need = [lib](const char* name) {
      void* f = dlsym(lib, name);
      if (!f) fail(std::string("libEGL lacks ") + name);
      return f;
    };
    a.get_proc_address = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(need("eglGetProcAddress"));
    a.initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(need("eglInitialize"));
    a.get_configs = reinterpret_cast<PFNEGLGETCONFIGSPROC>(need("eglGetConfigs"));
    a.get_config_attrib = reinterpret_cast<PFNEGLGETCONFIGATTRIBPROC>(need("eglGetConfigAttrib"));
    a.bind_api = reinterpret_cast<PFNEGLBINDAPIPROC>(need("eglBindAPI"));
    a.create_pbuffer_surface = reinterpret_cast<PFNEGLCREATEPBUFFERSURFACEPROC>(need("eglCreatePbufferSurface"));
    a.create_context = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(need("eglCreateContext"));
    a.make_current = reinterpret_cast<PFNEGLMAKECURRENTPROC>(need("eglMakeCurrent"));
    a.destroy_context = reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(need("eglDestroyContext"));
    a.destroy_surface = reinterpret_cast<PFNEGLDESTROYSURFACEPROC>(need("eglDestroySurface"));
    a.get_current_context = reinterpret_cast<PFNEGLGETCURRENTCONTEXTPROC>(need("eglGetCurrentContext"));
    a.get_current_surface = reinterpret_cast<PFNEGLGETCURRENTSURFACEPROC>(need("eglGetCurrentSurface"));
    a.get_current_display = reinterpret_cast<PFNEGLGETCURRENTDISPLAYPROC>(need("eglGetCurrentDisplay"));
    a.get_error = reinterpret_cast<PFNEGLGETERRORPROC>(need("eglGetError"));
    a.get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(a.get_proc_address("eglGetPlatformDisplayEXT"));
    if (!a.get_platform_display) fail("eglGetPlatformDisplayEXT is missing");
    a.display = a.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (a.display == EGL_NO_DISPLAY || !a.initialize(a.display, &major, &minor)) {
      const char* driver = std::getenv("GALLIUM_DRIVER");
      fail("the surfaceless platform (EGL_MESA_platform_surfaceless) is not available" +
           (driver && *driver ? " with GALLIUM_DRIVER=" + std::string(driver) : std::string()));
    }
    return a;
  }();
  return api;
}

GLProc egl_proc(const char* name) { return egl_api().get_proc_address(name); }

// The RGBA8 pbuffer config with the fewest extra bits that still holds what the scene needs.
EGLConfig choose_config(const EGLApi& egl, const FramebufferNeeds& needs) {
  EGLint count = 0;
  egl.get_configs(egl.display, nullptr, 0, &count);
  std::vector<EGLConfig> configs(count);
  egl.get_configs(egl.display, configs.data(), count, &count);
  EGLConfig best = nullptr;
  int best_waste = 1 << 30;
  for (EGLConfig c : configs) {
    auto attrib = [&](EGLint name) {
      EGLint v = 0;
      egl.get_config_attrib(egl.display, c, name, &v);
      return v;
    };
    if (attrib(EGL_RED_SIZE) != 8 || attrib(EGL_GREEN_SIZE) != 8 || attrib(EGL_BLUE_SIZE) != 8 ||
        attrib(EGL_ALPHA_SIZE) != 8)
      continue;
    if (!(attrib(EGL_SURFACE_TYPE) & EGL_PBUFFER_BIT) || !(attrib(EGL_RENDERABLE_TYPE) & EGL_OPENGL_BIT)) continue;
    const int depth = attrib(EGL_DEPTH_SIZE), stencil = attrib(EGL_STENCIL_SIZE), samples = attrib(EGL_SAMPLES);
    if (depth < needs.depth_bits || stencil < needs.stencil_bits || samples != needs.samples) continue;
    const int waste = (depth - needs.depth_bits) + (stencil - needs.stencil_bits);
    if (waste < best_waste) {
      best = c;
      best_waste = waste;
    }
  }
  return best;
}

class EGLBackend final : public Backend {
 public:
  explicit EGLBackend(const ContextRequest& request)
      : egl_(egl_api()),
        previous_display_(egl_.get_current_display()),
        previous_draw_(egl_.get_current_surface(EGL_DRAW)),
        previous_read_(egl_.get_current_surface(EGL_READ)),
        previous_context_(egl_.get_current_context()) {
    if (request.needs.accum_bits > 0) fail("EGL configs have no accumulation buffer; use --backend osmesa or window");
    EGLConfig config = choose_config(egl_, request.needs);
    if (!config) {
      fail("no pbuffer config with depth " + std::to_string(request.needs.depth_bits) + ", stencil " +
           std::to_string(request.needs.stencil_bits) + ", samples " + std::to_string(request.needs.samples));
    }
    const EGLint surface_attribs[] = {EGL_WIDTH, request.width, EGL_HEIGHT, request.height, EGL_NONE};
    surface_ = egl_.create_pbuffer_surface(egl_.display, config, surface_attribs);
    if (surface_ == EGL_NO_SURFACE) fail("eglCreatePbufferSurface failed (" + std::to_string(egl_.get_error()) + ")");
    egl_.bind_api(EGL_OPENGL_API);
    // No version or profile: Mesa then gives the highest compatibility-profile context.
    context_ = egl_.create_context(egl_.display, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT || !egl_.make_current(egl_.display, surface_, surface_, context_)) {
      release();
      fail("cannot create a current OpenGL context");
    }
  }

  ~EGLBackend() override { release(); }

  ProcLoader proc_loader() const override { return egl_proc; }

 private:
  void release() {
    if (previous_context_ != EGL_NO_CONTEXT) {
      egl_.make_current(previous_display_, previous_draw_, previous_read_, previous_context_);
    } else {
      egl_.make_current(egl_.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (context_ != EGL_NO_CONTEXT) egl_.destroy_context(egl_.display, context_);
    if (surface_ != EGL_NO_SURFACE) egl_.destroy_surface(egl_.display, surface_);
    context_ = EGL_NO_CONTEXT;
    surface_ = EGL_NO_SURFACE;
  }

  const EGLApi& egl_;
  EGLDisplay previous_display_;
  EGLSurface previous_draw_, previous_read_;
  EGLContext previous_context_;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Backend> create_egl_backend(const ContextRequest& request) {
  return std::make_unique<EGLBackend>(request);
}

}  // namespace cglab
