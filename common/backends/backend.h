// A backend makes a GL context current with exactly the framebuffer a scene needs, and hands out
// the GetProcAddress that glad loads the GL entry points through. One file per backend:
// backend_osmesa.cpp, backend_egl.cpp (surfaceless platform), backend_glfw.cpp (a window).
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/framebuffer.h"
#include "core/params.h"

namespace cglab {

using GLProc = void (*)();
using ProcLoader = GLProc (*)(const char* name);

struct ContextRequest {
  int width;
  int height;
  FramebufferNeeds needs;
  std::string title;  // window title
};

class Backend {
 public:
  virtual ~Backend() = default;  // destroys the context and restores what was current before
  virtual ProcLoader proc_loader() const = 0;
};

// What the window backend drives: implemented by app/window_session, one frame at a time.
class WindowSession {
 public:
  virtual ~WindowSession() = default;
  virtual void draw(double time) = 0;            // the demo's frame into the back buffer; throws on GL error
  virtual void capture() = 0;                    // keeps the frame just drawn (before the panel covers it)
  virtual void screenshot() = 0;                 // the frame just drawn to a new numbered PNG; throws RuntimeError
  virtual void check_gl(const char* where) = 0;  // throws RuntimeError naming pending GL errors
  virtual const std::vector<Variant>& variants() const = 0;
  virtual int variant() const = 0;
  virtual void select_variant(int index) = 0;  // throws UsageError (and keeps the old one)
  virtual ParamValues& params() = 0;
  virtual void params_changed() = 0;  // after the panel edited params(); throws UsageError
  virtual int swap_interval() const = 0;
  // The demo's --json metrics of the frame just drawn (read from GL before the panel is drawn).
  virtual std::vector<std::pair<std::string, double>> metrics() = 0;
};

class WindowBackend : public Backend {
 public:
  // Runs the event loop: `frames` frames, or until closed when 0. Starts at animation `time`.
  // May be called again on the same window (a batch of renders).
  virtual void run(WindowSession& session, int frames, double time) = 0;
};

// The backends this build has, in the order --headless prefers them.
std::vector<std::string> built_backends();
bool is_headless(const std::string& backend);
// Creates the named backend's context and makes it current. Throws RuntimeError with one clear
// line when the library, the display or the configuration is not to be had.
std::unique_ptr<Backend> create_backend(const std::string& name, const ContextRequest& request);

// The first headless backend (osmesa, then egl) whose context really holds request.needs, GL
// loaded (OSMesa makes 24 bits of a 32-bit depth request; EGL has a 32-bit config).
std::unique_ptr<Backend> create_fitting_headless_backend(const ContextRequest& request);

std::unique_ptr<Backend> create_osmesa_backend(const ContextRequest& request);
std::unique_ptr<Backend> create_egl_backend(const ContextRequest& request);

// Loads build/lib/<file> beside the executable and returns the named symbol.
void* load_module_symbol(const std::string& file, const char* symbol);

}  // namespace cglab
