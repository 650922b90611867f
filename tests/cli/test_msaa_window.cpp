// msaa in a window with a multisampled default framebuffer (--set target=default, the slide's
// glutInitDisplayMode(GLUT_MULTISAMPLE)): the window gets the samples, the rasteriser covers four
// samples per polygon pixel, and the frame read back (--out, the error metrics) is the resolve: as
// close to the exact box filter as the multisampled framebuffer object, far closer than one sample
// per pixel. It needs a display: ctest runs it under xvfb-run as window.msaa_default_framebuffer;
// without one (the cli label's own run) it is skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "process.h"

namespace {

nlohmann::json window_json(const std::string& settings) {
  std::vector<std::string> argv = {std::string(CGLAB_BIN_DIR) + "/msaa",
                                   "--backend",
                                   "window",
                                   "--frames",
                                   "2",
                                   "--size",
                                   "128x128",
                                   "--variant",
                                   "msaa_4",
                                   "--set",
                                   "labels=off",
                                   "--json"};
  argv.push_back("--set");
  argv.push_back(settings);
  const cglab::ProcessResult r = cglab::run_process(argv, {});
  EXPECT_EQ(r.exit_code, 0) << settings << ": " << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

TEST(MsaaWindow, DefaultFramebufferReadsBackTheResolve) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no display (window.msaa_default_framebuffer runs it)";
  const nlohmann::json window = window_json("target=default");
  const nlohmann::json fbo = window_json("target=fbo");
  const nlohmann::json none = window_json("samples=1");
  ASSERT_FALSE(window.empty() || fbo.empty() || none.empty());
  EXPECT_GE(window["framebuffer"]["samples"].get<int>(), 4);
  EXPECT_NEAR(window["metrics"]["samples_per_polygon_pixel"].get<double>(), 4.0, 0.05);
  const double rmse = window["metrics"]["rmse_lsb"].get<double>();
  const double fbo_rmse = fbo["metrics"]["rmse_lsb"].get<double>();
  EXPECT_NEAR(rmse, fbo_rmse, 0.1 * fbo_rmse);
  EXPECT_LT(rmse, 0.5 * none["metrics"]["rmse_lsb"].get<double>());
}

}  // namespace
