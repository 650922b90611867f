// The soak test: a lit demo (phong_components, fixed-function lighting) drawn frame after frame in
// a GLX window under Xvfb through the same FrameRunner and window session as the demo's own
// window. Its resident memory after 2000 frames must be within 1 MiB of what it was after 200: the
// frame loop keeps nothing per frame. (A counted run draws no panel, as the window golden test.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "app/demo.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using TheDemo = DemoClass;
#include "phong_components.cpp"

#include "app/frame_runner.h"
#include "app/selection.h"
#include "app/window_session.h"
#include "backends/backend.h"

namespace cglab {
namespace {

long resident_kib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(Soak, TwoThousandLitFramesInAWindowHoldTheirMemory) {
  Selection selection([] { return std::unique_ptr<Demo>(std::make_unique<TheDemo>()); }, {});
  const FramebufferNeeds needs = selection.needs();
  FrameRunner runner(selection.new_demo(), selection.params(), needs,
                     create_backend("window", ContextRequest{256, 256, needs, "cglab soak"}), 256, 256, 0,
                     selection.where());
  DemoWindowSession session(selection, runner);
  session.run(200, 0);
  const long after_200 = resident_kib();
  session.run(1800, 0);
  const long after_2000 = resident_kib();
  std::cout << "VmRSS after 200 frames " << after_200 << " KiB, after 2000 frames " << after_2000 << " KiB\n";
  ASSERT_GT(after_200, 0);
  EXPECT_LE(std::labs(after_2000 - after_200), 1024)
      << "the frame loop changed memory by " << after_2000 - after_200 << " KiB";
  ASSERT_TRUE(session.captured());
}

}  // namespace
}  // namespace cglab
