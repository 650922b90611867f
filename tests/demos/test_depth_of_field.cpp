// depth_of_field on real pixels. Each image sees the scene from an eye moved across the lens
// through a frustum that keeps the focal plane in place (accFrustum), so
// - a pixel beside a pole (white over the sky) holds ((n - k)·sky + k·pole)/n with k the number of
//   eye positions from which its centre sees the pole (the demo's own camera, read back from GL);
// - the pole in the focal plane is as sharp as through a pinhole;
// - a pole at distance z is spread over lens·|1 - focus/z| scene units of the focal plane (the
//   eye offsets' extent times that factor), converted to pixels there.
// Checked on the context's own accumulation buffer and on the emulation.
#include <gtest/gtest.h>
#include <numbers>

#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using DepthOfFieldDemo = DemoClass;
#include "depth_of_field.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;
constexpr int kSky = 20, kPoleRed = 255;  // red of glClearColor(0.08, ...) and of the white poles

// Window x of the vertical line (x, ·, -z) seen through the camera of one image.
double window_x(double x, double z, const cglab::accum::Jitter& jitter) {
  cglab::accum::jittered_perspective(kFovY, kNear, kFar, kSize, kSize, jitter);
  glm::dmat4 projection, modelview;
  glGetDoublev(GL_PROJECTION_MATRIX, &projection[0][0]);
  glGetDoublev(GL_MODELVIEW_MATRIX, &modelview[0][0]);
  const glm::dvec4 clip = projection * modelview * glm::dvec4(x, 0, -z, 1);
  return (clip.x / clip.w + 1) / 2 * kSize;
}

// Rows (window y, up) where every pole stands in front of the sky.
constexpr int kRowFirst = kSize * 61 / 100, kRowLast = kSize * 64 / 100;

struct Profile {
  int partial = 0;                    // pixels between sky and pole in the checked row
  int first_lit = -1, last_lit = -1;  // the outermost pixels brighter than the sky there
  int extent() const { return last_lit - first_lit + 1; }
};

Profile expect_lens_average(DemoHarness& h, const cglab::Image& image, const Pole& pole) {
  const cglab::ParamValues& p = h.params();
  const int n = DepthOfFieldDemo::passes(p);
  const double lens = 2 * p.num("aperture"), focus = p.num("focus");
  std::vector<std::pair<double, double>> spans;  // the pole's window x interval in each image
  for (const cglab::accum::JitterPoint& j : cglab::accum::jitter_offsets(n)) {
    const cglab::accum::Jitter jitter{.eye_dx = lens * j.x, .eye_dy = lens * j.y, .focus = focus};
    spans.emplace_back(window_x(pole.x - kPoleHalfWidth, pole.z, jitter),
                       window_x(pole.x + kPoleHalfWidth, pole.z, jitter));
  }
  const int centre = int(window_x(pole.x, pole.z, {.focus = focus}));
  double reach = 0;  // how far the copies spread from the centre, in pixels
  for (const auto& [left, right] : spans) reach = std::max({reach, centre - left, right - centre});
  Profile profile;
  for (int y = kRowFirst; y <= kRowLast; ++y) {
    for (int x = centre - int(reach) - 6; x <= centre + int(reach) + 6; ++x) {
      int k = 0;
      for (const auto& [left, right] : spans) k += left < x + 0.5 && x + 0.5 < right;
      const double want = (double(n - k) * kSky + double(k) * kPoleRed) / n;
      const int got = image.pixel(x, kSize - 1 - y)[0];
      EXPECT_NEAR(got, want, 1.0) << "pole at " << pole.z << ", pixel " << x << "," << y << ": " << k << " of " << n;
      if (y == kRowFirst) {
        profile.partial += got > kSky + 1 && got < kPoleRed - 1;
        if (got > kSky + 1) {
          if (profile.first_lit < 0) profile.first_lit = x;
          profile.last_lit = x;
        }
      }
    }
  }
  return profile;
}

TEST(DepthOfField, PixelsAverageTheImagesFromTheLens) {
  for (const char* accum : {"auto", "emulated"}) {
    DemoHarness h(std::make_unique<DepthOfFieldDemo>(), "focus_middle", {{"labels", "off"}, {"accum", accum}}, kSize,
                  kSize);
    const cglab::Image image = h.draw();
    for (const Pole& pole : kPoles) expect_lens_average(h, image, pole);
    EXPECT_EQ(h.metric("passes_rendered"), 24);
  }
}

TEST(DepthOfField, BlurGrowsWithDistanceFromTheFocalPlane) {
  DemoHarness pinhole(std::make_unique<DepthOfFieldDemo>(), "pinhole", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image sharp = pinhole.draw();
  DemoHarness h(std::make_unique<DepthOfFieldDemo>(), "wide_aperture", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const double focus = h.params().num("focus"), lens = 2 * h.params().num("aperture");
  double jx_min = 1, jx_max = -1;
  for (const auto& j : cglab::accum::jitter_offsets(DepthOfFieldDemo::passes(h.params()))) {
    jx_min = std::min<double>(jx_min, j.x);
    jx_max = std::max<double>(jx_max, j.x);
  }
  const double pixels_per_unit = kSize / 2.0 / (focus * std::tan(kFovY / 2 * std::numbers::pi / 180));
  for (const Pole& pole : kPoles) {
    const Profile blurred = expect_lens_average(h, image, pole);
    const Profile pin = expect_lens_average(pinhole, sharp, pole);
    const double spread = lens * (jx_max - jx_min) * std::abs(1 - focus / pole.z) * pixels_per_unit;
    // From the first to the last lit pixel: the pole's own width plus the spread of its copies, to
    // a pixel each side (a copy narrower than a pixel may miss the pixel centres at the ends).
    EXPECT_NEAR(blurred.extent(), pin.extent() + spread, 2.0) << "pole at " << pole.z << ": spread " << spread << " px";
    if (pole.z == focus) {
      EXPECT_EQ(blurred.partial, pin.partial) << "the focal plane is as sharp as a pinhole";
    }
  }
}

TEST(DepthOfField, APinholeIsOneImageWithoutAccumulationBuffer) {
  DemoHarness h(std::make_unique<DepthOfFieldDemo>(), "pinhole", {}, 64, 64);
  EXPECT_EQ(h.framebuffer().accum_bits, 0);
  h.draw();
  EXPECT_EQ(h.metric("passes_rendered"), 1);
  EXPECT_EQ(h.metric("accum_bits"), 0);
  DemoHarness lens(std::make_unique<DepthOfFieldDemo>(), "focus_middle", {}, 64, 64);
  EXPECT_EQ(lens.framebuffer().accum_bits, 16) << "OSMesa offers one";
}

}  // namespace
