// toolkit/view.h's frustum_error against GL itself: what it refuses, glFrustum refuses
// (GL_INVALID_VALUE) or turns into a matrix with an infinite or a vanished entry; what it accepts,
// glFrustum takes without an error and with a usable matrix, down to the extremes that still hold.
#include <gtest/gtest.h>

#include <cmath>

#include "support/gl_test_context.h"
#include "toolkit/view.h"

namespace cglab {
namespace {

struct Frustum {
  double l, r, b, t, n, f;
};

// What GL makes of glFrustum(fr): its error, and whether the projection matrix it holds is usable:
// finite, with the non-zero scales 2n/(r-l), 2n/(t-b) and depth term 2fn/(f-n) a perspective needs.
struct GlTakes {
  GLenum error;
  bool usable;
};

GlTakes gl_frustum(const Frustum& fr) {
  while (glGetError() != GL_NO_ERROR) {
  }
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(fr.l, fr.r, fr.b, fr.t, fr.n, fr.f);
  const GLenum error = glGetError();
  float m[16];
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  bool usable = m[0] != 0 && m[5] != 0 && m[14] != 0;
  for (float v : m) usable = usable && std::isfinite(v);
  glLoadIdentity();
  return {error, usable};
}

class ViewTest : public ::testing::Test {
 protected:
  ViewTest() : context_(8, 8, FramebufferNeeds{}) {}
  testing::GLTestContext context_;
};

TEST_F(ViewTest, WhatFrustumErrorRefusesGlRefusesOrCannotHold) {
  const Frustum refused[] = {
      {-1, 1, -1, 1, 1e-46, 10},        // near is 0 as a float: GL_INVALID_VALUE
      {-1, 1, -1, 1, -1, 10},           // near < 0: GL_INVALID_VALUE
      {-1, 1, -1, 1, 5, 5},             // near == far: GL_INVALID_VALUE
      {-1, 1, -1, 1, 100, 100.000001},  // the same float: GL_INVALID_VALUE
      {-1e-46, 1e-46, -1, 1, 1, 10},    // l == r as floats: GL_INVALID_VALUE
      {-1, 1, -1, 1, 1, 1e39},          // far is infinite as a float
  };
  for (const Frustum& fr : refused) {
    EXPECT_NE(frustum_error(fr.l, fr.r, fr.b, fr.t, fr.n, fr.f), "") << "near " << fr.n << " far " << fr.f;
    const GlTakes gl = gl_frustum(fr);
    EXPECT_TRUE(gl.error == GL_INVALID_VALUE || !gl.usable) << "near " << fr.n << " far " << fr.f;
  }
}

TEST_F(ViewTest, WhatFrustumErrorAcceptsGlTakesWithAUsableMatrix) {
  const Frustum accepted[] = {
      {-1, 1, -1, 1, 1, 10},
      {-1e-30, 1e-30, -1e-30, 1e-30, 1e-30, 10},  // tiny but normal floats
      {-1e-3, 1e-3, -1e-3, 1e-3, 1e-3, 1e6},
  };
  for (const Frustum& fr : accepted) {
    EXPECT_EQ(frustum_error(fr.l, fr.r, fr.b, fr.t, fr.n, fr.f), "") << "near " << fr.n << " far " << fr.f;
    const GlTakes gl = gl_frustum(fr);
    EXPECT_EQ(gl.error, GLenum(GL_NO_ERROR)) << "near " << fr.n;
    EXPECT_TRUE(gl.usable) << "near " << fr.n;
  }
}

TEST(View, PerspectiveErrorChecksEveryAspectASizeCanGive) {
  EXPECT_EQ(perspective_error(1, 100, std::tan(0.4)), "");
  // 1e-35 · tan(5°) is a normal float, but a frame 1 pixel wide and 8192 tall makes the width
  // 8192 times smaller: below the smallest normal float.
  EXPECT_NE(perspective_error(1e-35, 10, std::tan(5 * 3.14159265358979 / 180)), "");
  EXPECT_EQ(frustum_error(-1e-35 * 0.0875, 1e-35 * 0.0875, -1e-35 * 0.0875, 1e-35 * 0.0875, 1e-35, 10), "");
}

}  // namespace
}  // namespace cglab
