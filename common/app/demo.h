// The base every demo plugs into. A demo declares its name, lecture section, variants, parameters
// and framebuffer needs, and draws one frame with the GL calls of its lesson in plain sight.
// One line registers it: CGLAB_DEMO(ClassName) at the end of demos/<name>.cpp.
#pragma once
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backends/gl.h"
#include "core/framebuffer.h"
#include "core/image.h"
#include "core/params.h"

namespace cglab {

struct DemoInfo {
  std::string name;     // the executable's name
  std::string section;  // lecture section, e.g. "6.3 Stencil Buffer"
  std::string summary;
  std::vector<Variant> variants;
  std::vector<ParamSpec> params;
};

struct Frame {
  const ParamValues& params;
  int width;
  int height;
  double time;  // seconds of animation
  FramebufferGot framebuffer;
};

using Metrics = std::vector<std::pair<std::string, double>>;

struct BenchSample {
  double ms_per_frame;  // median over the timed frames, glFinish after each
  Image image;          // the last frame
  Metrics metrics;      // the demo's metrics() after the last frame
};

// Given to Demo::bench: renders a setting in a fresh context and records CSV rows.
class BenchRunner {
 public:
  virtual ~BenchRunner() = default;
  // Renders the demo with `settings` over the current variant; `needs` replaces the demo's own.
  virtual BenchSample measure(const Settings& settings, const FramebufferNeeds* needs = nullptr) = 0;
  // Whether this run's backend can create `needs` (OSMesa has no samples, EGL no accumulation).
  virtual bool backend_offers(const FramebufferNeeds& needs) = 0;
  // One CSV row: the knob, its value, ms per frame, the error against the reference frame, then
  // `extra` named columns (e.g. a measured and a predicted quantity). The first row of a sweep
  // names the extra columns in the header; every later row must bring the same names in the
  // same order (else InternalError: a programming error of the demo).
  virtual void row(const std::string& knob, const std::string& value, const BenchSample& sample, const Image& reference,
                   const Metrics& extra = {}) = 0;
};

// An action of the demo's own besides rendering, offered as a command-line option, e.g.
// `color_models --convert hsv=60,1,0.5`. run() prints its result to `out`, or throws UsageError
// for a bad value; the program then exits without rendering.
struct DemoCommand {
  std::string option;      // "--convert"
  std::string value_name;  // "MODEL=a,b,c", shown in --help
  std::string help;
  std::function<void(const std::string& value, std::ostream& out)> run;
};

class Demo {
 public:
  virtual ~Demo() = default;
  virtual DemoInfo info() const = 0;
  // The buffers this scene needs with these parameters.
  virtual FramebufferNeeds needs(const ParamValues& params) const = 0;
  // Checks combinations of values that each lie in range (e.g. far > near); throws UsageError.
  virtual void validate(const ParamValues&) const {}
  // Window: the swap interval (0 = no VSYNC, 1 = wait for one vertical blank).
  virtual int swap_interval(const ParamValues&) const { return 1; }
  // Once per context, before the first frame: shaders, display lists. GL state set here holds at
  // the start of every frame.
  virtual void init(const Frame&) {}
  // One frame. The base has set the viewport and cleared the buffers in use. It saves the GL state
  // before and restores it after (app/state_bracket.h: attribute and matrix stacks, program,
  // buffer, framebuffer and texture bindings), so draw() need not undo what it changes: the next
  // frame, of this variant or another one in the same context, starts from the same state.
  virtual void draw(const Frame& frame) = 0;
  // Numbers for --json, read from GL after the frame (bracketed the same way).
  virtual Metrics metrics(const Frame&) { return {}; }
  // The quality sweep of --bench. The default has none (--bench is then a usage error).
  virtual void bench(BenchRunner& runner);
  // Command-line actions of the demo's own (none by default).
  virtual std::vector<DemoCommand> commands() const { return {}; }
};

using DemoFactory = std::function<std::unique_ptr<Demo>()>;

// The whole program (app/cli.cpp): CLI, backend, frame, output. Returns the exit code.
int run_demo(int argc, char** argv, const DemoFactory& factory);

}  // namespace cglab

#define CGLAB_DEMO(DemoClass)                                                         \
  int main(int argc, char** argv) {                                                   \
    return cglab::run_demo(argc, argv, [] { return std::make_unique<DemoClass>(); }); \
  }
