// The order of the per-fragment operations (lecture 6 "Abfolge der Testoperationen": scissor,
// alpha, stencil, depth, blending, dithering), checked on real GL pixels: a stage never sees a
// fragment an earlier stage rejected, and it does see those a later stage will reject.
//
// Each test draws into 64 x 4 pixels, split into a left and a right half that differ in one
// respect only, and reads the stencil, depth and colour buffers back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "support/gl_test_context.h"
#include "toolkit/readback.h"

namespace {

constexpr int kWidth = 64, kHeight = 4, kHalf = kWidth / 2;
constexpr double kDepthStep = 1.0 / 16777215;  // of the 24-bit depth buffer

class FragmentOrder : public ::testing::Test {
 protected:
  FragmentOrder() : ctx_(kWidth, kHeight, cglab::FramebufferNeeds{.depth_bits = 24, .stencil_bits = 8}) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kWidth, 0, kHeight, -1, 1);  // looks down -z: a larger z is nearer
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.4f, 0.6f, 1);
    glClearDepth(1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  // A quad over columns [x0, x1) at eye z (window depth (1 - z) / 2).
  static void quad(int x0, int x1, float z) {
    glBegin(GL_QUADS);
    glVertex3f(float(x0), 0, z);
    glVertex3f(float(x1), 0, z);
    glVertex3f(float(x1), kHeight, z);
    glVertex3f(float(x0), kHeight, z);
    glEnd();
  }

  // Row 1 of column x (every row is alike).
  static int stencil_at(int x) { return cglab::stencil_at(x, 1); }
  static double depth_at(int x) { return cglab::depth_at(x, 1); }
  static std::vector<int> colour_at(int x) {
    const cglab::Image frame = cglab::read_frame(kWidth, kHeight);
    const std::uint8_t* c = frame.pixel(x, kHeight - 2);
    return {c[0], c[1], c[2]};
  }
  static std::vector<int> bytes(float r, float g, float b) {
    return {int(std::lround(r * 255)), int(std::lround(g * 255)), int(std::lround(b * 255))};
  }
  static void expect_near(const std::vector<int>& got, const std::vector<int>& expected, const char* where) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1) << where << ", channel " << i;
  }

  // Every fragment that reaches the stencil test increments the stencil, whatever the outcome.
  static void count_stencil_arrivals() {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
  }

  cglab::testing::GLTestContext ctx_;
};

// 2 before 3: fragments the alpha test rejects never reach the stencil test.
TEST_F(FragmentOrder, AlphaTestRejectsBeforeTheStencilOperation) {
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  count_stencil_arrivals();
  glColor4f(1, 1, 1, 0.2f);  // left: rejected by the alpha test
  quad(0, kHalf, 0);
  glColor4f(1, 1, 1, 0.8f);  // right: passes
  quad(kHalf, kWidth, 0);
  EXPECT_EQ(stencil_at(kHalf / 2), 0);
  EXPECT_EQ(stencil_at(kHalf + kHalf / 2), 1);

  glDisable(GL_ALPHA_TEST);  // the same fragments without the alpha test: both halves count
  glColor4f(1, 1, 1, 0.2f);
  quad(0, kHalf, 0);
  EXPECT_EQ(stencil_at(kHalf / 2), 1);
}

// 3 before 4, 4 before 5: a fragment that fails the depth test has passed the stencil test
// (dpfail runs), and it is not blended.
TEST_F(FragmentOrder, DepthFailingFragmentsReachTheStencilButAreNotBlended) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(0.9f, 0.1f, 0.1f);  // the occluder: nearer, left half only
  quad(0, kHalf, 0.5f);

  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 7, 0xFF);
  glStencilOp(GL_KEEP, GL_REPLACE, GL_INCR);  // dpfail writes 7, dppass counts 1
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1.0f, 1.0f, 0.0f, 0.5f);  // the probe, farther, over both halves
  quad(0, kWidth, 0.0f);

  EXPECT_EQ(stencil_at(kHalf / 2), 7);          // depth failed after the stencil test passed
  EXPECT_EQ(stencil_at(kHalf + kHalf / 2), 1);  // both passed
  expect_near(colour_at(kHalf / 2), bytes(0.9f, 0.1f, 0.1f), "behind the occluder: no blending");
  expect_near(colour_at(kHalf + kHalf / 2), bytes(0.5f * 1.0f + 0.5f * 0.2f, 0.5f * 1.0f + 0.5f * 0.4f, 0.5f * 0.6f),
              "in front of the background: src * 0.5 + dst * 0.5");
}

// 1 before everything: outside the scissor box no buffer changes, inside all do.
TEST_F(FragmentOrder, ScissorTestRejectsBeforeEveryOtherStage) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, kHalf, kHeight);
  glEnable(GL_DEPTH_TEST);
  count_stencil_arrivals();
  glColor3f(1, 1, 1);
  quad(0, kWidth, 0.0f);
  glDisable(GL_SCISSOR_TEST);

  EXPECT_EQ(stencil_at(kHalf / 2), 1);
  EXPECT_NEAR(depth_at(kHalf / 2), 0.5, kDepthStep);
  expect_near(colour_at(kHalf / 2), bytes(1, 1, 1), "inside the box");
  EXPECT_EQ(stencil_at(kHalf + kHalf / 2), 0);
  EXPECT_NEAR(depth_at(kHalf + kHalf / 2), 1.0, kDepthStep);
  expect_near(colour_at(kHalf + kHalf / 2), bytes(0.2f, 0.4f, 0.6f), "outside the box: the clear colour");
}

// 3 before 4: a fragment that fails the stencil test never gets to the depth test, so it writes
// no depth (and no colour); sfail still runs.
TEST_F(FragmentOrder, StencilFailingFragmentsNeverWriteDepth) {
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  quad(0, kHalf, 0.0f);  // stencil 1 in the left half
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  glEnable(GL_DEPTH_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_INCR, GL_KEEP, GL_KEEP);  // sfail counts the rejected fragments
  glColor3f(1, 1, 1);
  quad(0, kWidth, 0.0f);

  EXPECT_EQ(stencil_at(kHalf / 2), 2);
  EXPECT_NEAR(depth_at(kHalf / 2), 1.0, kDepthStep);
  expect_near(colour_at(kHalf / 2), bytes(0.2f, 0.4f, 0.6f), "stencil failed");
  EXPECT_EQ(stencil_at(kHalf + kHalf / 2), 0);
  EXPECT_NEAR(depth_at(kHalf + kHalf / 2), 0.5, kDepthStep);
  expect_near(colour_at(kHalf + kHalf / 2), bytes(1, 1, 1), "stencil passed");
}

}  // namespace
