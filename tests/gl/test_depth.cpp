// The depth buffer under glFrustum, read back with glReadPixels(GL_DEPTH_COMPONENT), against the
// projection formula of reference/depth_precision.h,
//   z_w = (f+n)/(2(f-n)) + fn/((f-n) z_e) + 1/2,
// within the quantisation of a 16- and a 24-bit depth buffer (and 32 bits where the backend has
// them): one step of the buffer plus the float precision llvmpipe interpolates depth in.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/errors.h"
#include "reference/depth_precision.h"
#include "support/gl_test_context.h"
#include "toolkit/readback.h"

namespace {

namespace dp = cglab::depth;

constexpr int kSize = 64;
constexpr double kTop = 0.5;  // the frustum's half height (and width) at distance 1

// A context with `bits` of depth, or nullptr when the backend has no such buffer.
std::unique_ptr<cglab::testing::GLTestContext> context_with_depth(int bits) {
  try {
    auto ctx =
        std::make_unique<cglab::testing::GLTestContext>(kSize, kSize, cglab::FramebufferNeeds{.depth_bits = bits});
    GLint got = 0;
    glGetIntegerv(GL_DEPTH_BITS, &got);
    return got == bits ? std::move(ctx) : nullptr;
  } catch (const cglab::RuntimeError&) {
    return nullptr;
  }
}

void set_frustum(double n, double f) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-kTop * n, kTop * n, -kTop * n, kTop * n, n, f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClearDepth(1);
  glClear(GL_DEPTH_BUFFER_BIT);
}

// One step of the buffer, plus the float rounding of the interpolated depth.
double tolerance(int bits) { return 1.0 / (std::ldexp(1.0, bits) - 1) + std::ldexp(1.0, -23); }

class DepthBufferBits : public ::testing::TestWithParam<int> {};

// Planes facing the eye, one per column band, at distances from just beyond near to just
// before far: the depth read back is the formula's z_w.
TEST_P(DepthBufferBits, PlanesFacingTheEyeStoreTheFormulasWindowDepth) {
  const int bits = GetParam();
  auto ctx = context_with_depth(bits);
  if (!ctx) GTEST_SKIP() << "this backend has no " << bits << "-bit depth buffer";
  const struct { double n, f; } ranges[] = {{1, 10}, {0.1, 100}, {2, 3}, {0.5, 5000}};
  constexpr int kPlanes = 8, kBand = kSize / kPlanes;
  for (const auto& r : ranges) {
    set_frustum(r.n, r.f);
    std::vector<double> distance(kPlanes);
    for (int i = 0; i < kPlanes; ++i) {
      distance[i] = r.n + (i + 0.5) * (r.f - r.n) / kPlanes;
      const double d = distance[i], x0 = (-1 + 2.0 * i / kPlanes) * kTop * d,
                   x1 = (-1 + 2.0 * (i + 1) / kPlanes) * kTop * d;
      glBegin(GL_QUADS);
      glVertex3d(x0, -kTop * d, -d);
      glVertex3d(x1, -kTop * d, -d);
      glVertex3d(x1, kTop * d, -d);
      glVertex3d(x0, kTop * d, -d);
      glEnd();
    }
    for (int i = 0; i < kPlanes; ++i) {
      const double expected = dp::window_depth(-distance[i], r.n, r.f);
      for (int x : {i * kBand + 1, i * kBand + kBand / 2}) {
        for (int y : {1, kSize / 2, kSize - 2}) {
          EXPECT_NEAR(cglab::depth_at(x, y), expected, tolerance(bits))
              << "near " << r.n << ", far " << r.f << ", plane at " << distance[i] << ", pixel " << x << "," << y;
        }
      }
    }
  }
}

// A floor one unit below the eye: each pixel's depth is the formula's z_w at the eye-space z
// where that pixel's ray meets the floor (z interpolated per pixel, as the lecture says).
TEST_P(DepthBufferBits, TiltedFloorStoresTheWindowDepthOfEachPixelsRay) {
  const int bits = GetParam();
  auto ctx = context_with_depth(bits);
  if (!ctx) GTEST_SKIP() << "this backend has no " << bits << "-bit depth buffer";
  const double n = 1, f = 20;
  set_frustum(n, f);
  glBegin(GL_QUADS);
  glVertex3d(-50, -1, -n);
  glVertex3d(50, -1, -n);
  glVertex3d(50, -1, -0.999 * f);
  glVertex3d(-50, -1, -0.999 * f);
  glEnd();
  for (int y = 0; y < kSize / 2 - 2; y += 3) {
    // The pixel centre's ray through the near plane at height y_n meets y = -1 at z_e = n / y_n.
    const double y_near = (-1 + 2 * (y + 0.5) / kSize) * kTop * n;
    const double z_e = n / y_near;
    if (-z_e >= 0.999 * f) continue;
    for (int x : {0, kSize / 2, kSize - 1}) {
      EXPECT_NEAR(cglab::depth_at(x, y), dp::window_depth(z_e, n, f), tolerance(bits))
          << "row " << y << ", column " << x;
    }
  }
}

// Linearised back from the buffer, the distance is right within what one depth step spans
// there: d^2 (f-n) / (f n) per unit of z_w.
TEST_P(DepthBufferBits, EyeDistanceRecoversThePlaneDistanceWithinOneDepthStep) {
  const int bits = GetParam();
  auto ctx = context_with_depth(bits);
  if (!ctx) GTEST_SKIP() << "this backend has no " << bits << "-bit depth buffer";
  const double n = 0.5, f = 50;
  set_frustum(n, f);
  for (double d : {0.6, 1.0, 5.0, 20.0, 49.0}) {
    glClear(GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    glVertex3d(-kTop * d, -kTop * d, -d);
    glVertex3d(kTop * d, -kTop * d, -d);
    glVertex3d(kTop * d, kTop * d, -d);
    glVertex3d(-kTop * d, kTop * d, -d);
    glEnd();
    const double spread = d * d * (f - n) / (f * n) * tolerance(bits);
    EXPECT_NEAR(dp::eye_distance(cglab::depth_at(kSize / 2, kSize / 2), n, f), d, spread) << "distance " << d;
  }
}

INSTANTIATE_TEST_SUITE_P(Bits, DepthBufferBits, ::testing::Values(16, 24, 32),
                         [](const ::testing::TestParamInfo<int>& info) { return std::to_string(info.param) + "bit"; });

}  // namespace
