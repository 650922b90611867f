// accum/jitter_view.h: the matrices GL holds after jittered_frustum, applied to points on the CPU
// (window coordinates as GL computes them, to float precision): a pixel jitter moves every depth by exactly that many
// pixels; an eye jitter leaves the focus plane in place and moves a point at eye distance z by
// eye_dx·(1 - focus/z) scene units measured on the focus plane (the accFrustum idea of dof.c).
#include <gtest/gtest.h>
#include <numbers>

#include <array>
#include <cmath>

#include "accum/jitter_view.h"
#include "support/gl_test_context.h"

namespace cglab::accum {
namespace {

constexpr int kWidth = 200, kHeight = 100;
constexpr double kFovY = 40;

// Window x of the eye-space point (x, 0, -z) as GL maps it with the current matrices.
double window_x(double x, double z) {
  std::array<GLdouble, 16> p{}, m{};
  glGetDoublev(GL_PROJECTION_MATRIX, p.data());
  glGetDoublev(GL_MODELVIEW_MATRIX, m.data());
  const double v[4] = {x, 0, -z, 1};
  double eye[4] = {0, 0, 0, 0}, clip[4] = {0, 0, 0, 0};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) eye[r] += m[c * 4 + r] * v[c];
  }
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) clip[r] += p[c * 4 + r] * eye[c];
  }
  return (clip[0] / clip[3] + 1) / 2 * kWidth;
}

TEST(JitterView, PixelJitterMovesEveryDepthByThatManyPixels) {
  testing::GLTestContext context(kWidth, kHeight, FramebufferNeeds{});
  jittered_perspective(kFovY, 0.5, 50, kWidth, kHeight, {});
  const double x3 = window_x(0.4, 3), x20 = window_x(0.4, 20);
  jittered_perspective(kFovY, 0.5, 50, kWidth, kHeight, {.pixel_dx = 0.375});
  EXPECT_NEAR(window_x(0.4, 3) - x3, 0.375, 1e-5);
  EXPECT_NEAR(window_x(0.4, 20) - x20, 0.375, 1e-5);
}

TEST(JitterView, EyeJitterKeepsTheFocusPlaneAndMovesOtherDepths) {
  testing::GLTestContext context(kWidth, kHeight, FramebufferNeeds{});
  const double focus = 6, eye_dx = 0.2;
  const double focus_plane_width = 2 * focus * std::tan(kFovY * std::numbers::pi / 360) * kWidth / kHeight;
  for (const double z : {2.0, 6.0, 15.0}) {
    jittered_perspective(kFovY, 0.5, 50, kWidth, kHeight, {.focus = focus});
    const double still = window_x(0.3, z);
    jittered_perspective(kFovY, 0.5, 50, kWidth, kHeight, {.eye_dx = eye_dx, .focus = focus});
    const double want_px = eye_dx * (1 - focus / z) / focus_plane_width * kWidth;
    EXPECT_NEAR(window_x(0.3, z) - still, want_px, 1e-5) << "z " << z;
  }
}

}  // namespace
}  // namespace cglab::accum
