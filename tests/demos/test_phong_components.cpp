// phong_components on real GL pixels: the component spheres add up to the summed ones, the
// ambient and emissive spheres are flat, the specular sphere is Blinn's (h.N)^S (the lecture's
// (r.a)^S only in phong_term) with its peak where N = h, each light adds its own terms, and the
// highlight takes the light's colour; no sum clips to white.
#include <gtest/gtest.h>

#include "support/lit_demo_test.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using PhongComponentsDemo = DemoClass;
#include "phong_components.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::lit_scene;
using cglab::testing::sphere_pixel;
using Term = cglab::lighting::SpecularTerm;

// 258 x 256: the components' centres lie whole pixels apart (2/3 of the half-width, 86 pixels).
constexpr int kWidth = 258, kHeight = 256;

// Pixel offsets from a sphere's centre pixel that lie within 90% of its radius.
std::vector<std::pair<int, int>> inner_offsets(double radius_px) {
  std::vector<std::pair<int, int>> offsets;
  const int r = int(radius_px * 0.9);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy <= r * r) offsets.emplace_back(dx, dy);
    }
  }
  return offsets;
}

// The pixel at a sphere's centre plus an offset in pixels.
const std::uint8_t* offset_pixel(const cglab::Image& frame, const cglab::SphereProbe& sphere, int dx, int dy) {
  const int cx = int(std::lround((sphere.centre.x + double(kWidth) / kHeight) / 2 * kHeight - 0.5));
  const int cy = int(std::lround((1 - sphere.centre.y) / 2 * kHeight - 0.5));
  return frame.pixel(cx + dx, cy + dy);
}

// Per pixel: per vertex GL clamps each vertex's sum to white before Gouraud interpolates it, so
// near a highlight the interpolated sum is not the sum of the interpolated components.
TEST(PhongComponents, TheComponentsAddUpToTheSummedSpheres) {
  DemoHarness h(std::make_unique<PhongComponentsDemo>(), "components", {{"shading", "per_pixel"}}, kWidth, kHeight);
  const cglab::Image frame = h.draw();
  const auto& s = lit_scene(h).spheres();
  ASSERT_EQ(s.size(), 6u);
  long compared = 0;
  for (const auto& [dx, dy] : inner_offsets(s[0].radius * kHeight / 2)) {
    const std::uint8_t *ambient = offset_pixel(frame, s[0], dx, dy), *diffuse = offset_pixel(frame, s[1], dx, dy);
    const std::uint8_t *specular = offset_pixel(frame, s[2], dx, dy), *emission = offset_pixel(frame, s[3], dx, dy);
    const std::uint8_t *three = offset_pixel(frame, s[4], dx, dy), *four = offset_pixel(frame, s[5], dx, dy);
    for (int c = 0; c < 3; ++c) {
      const int sum = ambient[c] + diffuse[c] + specular[c];
      if (sum + emission[c] >= 254) continue;  // clamped at white
      ASSERT_NEAR(three[c], sum, 2) << "a+d+s at (" << dx << ", " << dy << ") channel " << c;
      ASSERT_NEAR(four[c], three[c] + emission[c], 2) << "a+d+s+e at (" << dx << ", " << dy << ") channel " << c;
      ++compared;
    }
  }
  EXPECT_GT(compared, 5000);
}

TEST(PhongComponents, AmbientAndEmissionAreTheSameEverywhere) {
  DemoHarness h(std::make_unique<PhongComponentsDemo>(), "components", {}, kWidth, kHeight);
  const cglab::Image frame = h.draw();
  const cglab::ParamValues& p = h.params();
  const auto& s = lit_scene(h).spheres();
  for (const auto& [dx, dy] : inner_offsets(s[0].radius * kHeight / 2)) {
    const std::uint8_t *ambient = offset_pixel(frame, s[0], dx, dy), *emission = offset_pixel(frame, s[3], dx, dy);
    int c = 0;
    for (const char* channel : {"_r", "_g", "_b"}) {
      ASSERT_NEAR(ambient[c], p.num("ambient_light") * p.num(std::string("ka") + channel) * 255, 1) << "I_a k_a";
      ASSERT_NEAR(emission[c], p.num(std::string("ke") + channel) * 255, 1) << "the emissive colour";
      ++c;
    }
  }
}

// The specular sphere against the reference with the term the text names, and with the other.
double specular_error(DemoHarness& h, const cglab::Image& frame, Term term) {
  cglab::SphereProbe specular = lit_scene(h).spheres()[2];
  specular.state.specular_term = term;
  return cglab::sphere_reference_error(frame, lit_scene(h).view(), {specular}, 0.9).max_lsb;
}

TEST(PhongComponents, TheSpecularTermIsBlinnsUnlessReflectionIsPhong) {
  const cglab::Settings fine{{"shading", "per_pixel"}, {"slices", "256"}};
  DemoHarness blinn(std::make_unique<PhongComponentsDemo>(), "components", fine, kWidth, kHeight);
  const cglab::Image blinn_frame = blinn.draw();
  EXPECT_LE(specular_error(blinn, blinn_frame, Term::blinn), 2);
  EXPECT_GT(specular_error(blinn, blinn_frame, Term::phong), 20);
  DemoHarness phong(std::make_unique<PhongComponentsDemo>(), "phong_term", {{"slices", "256"}}, kWidth, kHeight);
  const cglab::Image phong_frame = phong.draw();
  EXPECT_LE(specular_error(phong, phong_frame, Term::phong), 2);
  EXPECT_GT(specular_error(phong, phong_frame, Term::blinn), 20);
}

// Both terms peak where N = h = (l + a)/|l + a|: there r = a as well.
TEST(PhongComponents, TheHighlightPeaksWhereTheNormalIsTheHalfwayVector) {
  for (const char* variant : {"components", "phong_term"}) {
    DemoHarness h(std::make_unique<PhongComponentsDemo>(), variant, {{"shading", "per_pixel"}}, kWidth, kHeight);
    const cglab::Image frame = h.draw();
    const cglab::SphereProbe& specular = lit_scene(h).spheres()[2];
    const glm::dvec3 l = glm::normalize(glm::dvec3(h.params().num("light_x"), h.params().num("light_y"), 1));
    const glm::dvec3 halfway = glm::normalize(l + glm::dvec3(0, 0, 1));
    int best = -1;
    double best_x = 0, best_y = 0;
    const cglab::OrthoView& view = lit_scene(h).view();
    for (int py = 0; py < frame.height; ++py) {
      for (int px = 0; px < frame.width; ++px) {
        const double x = view.left + (px + 0.5) / frame.width * (view.right - view.left);
        const double y = view.top - (py + 0.5) / frame.height * (view.top - view.bottom);
        if (std::hypot(x - specular.centre.x, y - specular.centre.y) > 0.9 * specular.radius) continue;
        if (frame.pixel(px, py)[1] > best) {
          best = frame.pixel(px, py)[1];
          best_x = x;
          best_y = y;
        }
      }
    }
    const double pixel = 2.0 / kHeight;
    EXPECT_NEAR(best_x, specular.centre.x + specular.radius * halfway.x, 2 * pixel) << variant;
    EXPECT_NEAR(best_y, specular.centre.y + specular.radius * halfway.y, 2 * pixel) << variant;
  }
}

// lights=3 adds the orange light from below (0.3, -1, 0.5) to lights=2: no sphere pixel gets darker, and
// where that light falls the red channel gains most, then green, then blue (its colour 1, .55, .15).
TEST(PhongComponents, EachLightAddsItsOwnTerms) {
  DemoHarness three(std::make_unique<PhongComponentsDemo>(), "several_lights", {}, kWidth, kHeight);
  const cglab::Image with = three.draw();
  DemoHarness two(std::make_unique<PhongComponentsDemo>(), "several_lights", {{"lights", "2"}}, kWidth, kHeight);
  const cglab::Image without = two.draw();
  const cglab::SphereProbe& sphere = lit_scene(three).spheres()[0];
  for (const auto& [dx, dy] : inner_offsets(sphere.radius * kHeight / 2)) {
    for (int c = 0; c < 3; ++c) {
      ASSERT_GE(offset_pixel(with, sphere, dx, dy)[c] + 1, offset_pixel(without, sphere, dx, dy)[c])
          << "(" << dx << ", " << dy << ") channel " << c;
    }
  }
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -1, 0.5));
  const std::uint8_t* a = sphere_pixel(with, lit_scene(three).view(), sphere, 0.8 * n.x, 0.8 * n.y);
  const std::uint8_t* b = sphere_pixel(without, lit_scene(two).view(), sphere, 0.8 * n.x, 0.8 * n.y);
  const int red = a[0] - b[0], green = a[1] - b[1], blue = a[2] - b[2];
  EXPECT_GT(red, 40);
  EXPECT_GT(red, green);
  EXPECT_GT(green, blue);
}

// k_d bluish, the light yellow (1, 0.9, 0.2), k_s white: the highlight is yellow, the rest blue.
TEST(PhongComponents, TheHighlightHasTheLightsColour) {
  DemoHarness h(std::make_unique<PhongComponentsDemo>(), "per_channel", {{"shading", "per_pixel"}}, kWidth, kHeight);
  const cglab::Image frame = h.draw();
  const cglab::SphereProbe& sphere = lit_scene(h).spheres()[0];
  const auto highlight = cglab::testing::brightest_pixel(frame, lit_scene(h).view(), sphere);
  EXPECT_GT(highlight[0], highlight[2] + 60) << "yellow";
  EXPECT_GT(highlight[1], highlight[2] + 60);
  const std::uint8_t* diffuse = sphere_pixel(frame, lit_scene(h).view(), sphere, 0.5, -0.5);
  EXPECT_GT(diffuse[2], diffuse[0] + 30) << "the diffuse colour k_d I_in stays blue";
}

// The constants keep every sum below 1: no sphere pixel of any variant, per vertex or per pixel, has a
// channel at 255, so the summed spheres show their sums.
TEST(PhongComponents, NoSphereClipsToWhite) {
  cglab::testing::expect_nothing_clips<PhongComponentsDemo>({"components", "sum", "several_lights", "per_channel"},
                                                            {"gouraud", "per_pixel"}, kWidth, kHeight, 10000);
  // The lecture's (r.a)^S needs the shader: per pixel only.
  cglab::testing::expect_nothing_clips<PhongComponentsDemo>({"phong_term"}, {"per_pixel"}, kWidth, kHeight, 10000);
}

// Under each sphere its name: light text pixels on the black background, none of them inside the
// spheres the metrics check (the reference error stays within 2 LSB).
TEST(PhongComponents, EverySphereIsLabelled) {
  DemoHarness h(std::make_unique<PhongComponentsDemo>(), "components", {{"shading", "per_pixel"}}, kWidth, kHeight);
  const cglab::Image frame = h.draw();
  for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
    EXPECT_GT(cglab::testing::label_pixels_below(frame, lit_scene(h).view(), sphere), 40)
        << "a label under the sphere at x = " << sphere.centre.x << ", y = " << sphere.centre.y;
  }
  EXPECT_LE(h.metric("reference_max_error_lsb"), 2);
}

}  // namespace
