// What a demo run does once its command line is parsed: a listing, one render (headless or in a
// window) with its PNG, golden comparison and --json, the --bench sweep, or a --batch of renders
// in one process, reusing one context per framebuffer configuration.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/frame_runner.h"
#include "app/selection.h"
#include "compare/compare.h"

namespace cglab {

class Program {
 public:
  // Throws UsageError for a malformed --set.
  Program(const DemoFactory& factory, Options options);
  // The exit code: 0, or 1 when a comparison failed (or a render of a batch). Throws UsageError
  // and RuntimeError (InternalError for the demo's own mistakes) for one-line failures.
  int run();

 private:
  // One render: from the command line, or one line of a batch.
  struct Request {
    int line;  // in the batch file; 0 for the command line
    int variant;
    ParamValues params;
    double time;
    int width, height;
    std::string out, compare, diff;
    bool fresh;         // batch: a new context even where the last one fits
    std::string error;  // batch: why this line cannot render (the demo's own mistake in its preset)
  };
  struct Rendered {
    Image frame;
    Metrics metrics;
    double render_ms;
  };

  int render();
  int batch();
  std::vector<Request> batch_requests() const;  // every line checked before the first render
  std::unique_ptr<FrameRunner> open_context(const Request& request) const;
  Rendered draw(FrameRunner& runner, const Request& request);
  // Writes the PNG, compares, prints the JSON line; returns 1 when the comparison failed.
  int finish(const FrameRunner& runner, const Request& request, const Rendered& rendered, double setup_ms, int context);
  CompareResult compare(const Request& request, const Image& frame) const;
  void print_json(const FrameRunner& runner, const Request& request, const Rendered& rendered, double setup_ms,
                  int context, const std::optional<CompareResult>& compared) const;
  void print_failure(const Request& request, const std::string& error) const;

  Options options_;
  Selection selection_;
  std::string backend_;
};

}  // namespace cglab
