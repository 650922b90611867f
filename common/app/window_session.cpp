#include "app/window_session.h"

#include <filesystem>
#include <iostream>

#include "app/clock.h"
#include "core/errors.h"

namespace cglab {

void DemoWindowSession::run(int frames, double time) {
  static_cast<WindowBackend&>(runner_.backend()).run(*this, frames, time);
}

void DemoWindowSession::draw(double time) {
  const auto t0 = Clock::now();
  runner_.draw(time);
  glFinish();
  last_render_ms_ = ms_since(t0);
}

void DemoWindowSession::capture() {
  captured_ = runner_.read();
  captured_metrics_ = runner_.metrics();
}

void DemoWindowSession::screenshot() {
  const std::string stem = selection_.info().name + "-" + selection_.variant_name() + "-";
  std::string path;
  do {  // the next number not taken, so an earlier run's screenshots stay
    path = stem + std::to_string(++shots_) + ".png";
  } while (std::filesystem::exists(path));
  write_png_atomic(runner_.read(), path);
  std::cout << "saved " << path << "\n";
}

void DemoWindowSession::check_gl(const char* where) { check_gl_errors(where); }

void DemoWindowSession::select_variant(int index) {
  const ParamValues next = selection_.configured(index);
  check_fits(next);
  selection_.select(index, next);
  runner_.relabel(selection_.where());
}

void DemoWindowSession::params_changed() {
  selection_.validate();
  check_fits(selection_.params());
}

void DemoWindowSession::check_fits(const ParamValues& params) const {
  if (selection_.needs(params) != runner_.needs()) {
    throw UsageError("this needs other buffers than the window was created with; restart with --variant/--set");
  }
}

}  // namespace cglab
