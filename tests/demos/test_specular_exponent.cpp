// specular_exponent on real GL pixels: no S clips to white (the brightest point stays below the
// bound I_a k_a + I_in |k_d l + k_s h| the demo's comment states), the highlight shrinks as S grows,
// the lecture's (r.a)^S gives smaller highlights than Blinn's (h.N)^S at the same S, and per vertex
// the sharp highlights are lost between the vertices.
#include <gtest/gtest.h>

#include "support/lit_demo_test.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using SpecularExponentDemo = DemoClass;
#include "specular_exponent.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::lit_scene;
constexpr int kSize = 256;

const char* const kVariants[] = {"gouraud", "per_pixel", "phong_term", "specular_only"};

TEST(SpecularExponent, NoSphereClipsToWhite) {
  for (const char* variant : kVariants) {
    DemoHarness h(std::make_unique<SpecularExponentDemo>(), variant, {}, kSize, kSize);
    const cglab::Image frame = h.draw();
    EXPECT_EQ(h.metric("saturated_pixels"), 0) << variant;
    EXPECT_EQ(*std::max_element(frame.rgb.begin(), frame.rgb.end()) < 255, true) << variant;
  }
}

// The bound of the comment, from the parameters: GL's default scene ambient 0.2 times k_a = k_d.
TEST(SpecularExponent, TheBrightestPointStaysBelowTheBound) {
  DemoHarness h(std::make_unique<SpecularExponentDemo>(), "per_pixel", {}, kSize, kSize);
  const cglab::Image frame = h.draw();
  const cglab::ParamValues& p = h.params();
  const glm::dvec3 l = glm::normalize(glm::dvec3(p.num("light_x"), p.num("light_y"), 1));
  const glm::dvec3 halfway = glm::normalize(l + glm::dvec3(0, 0, 1));
  const double bound =
      0.2 * p.num("diffuse") + p.num("light") * glm::length(p.num("diffuse") * l + p.num("specular") * halfway);
  EXPECT_NEAR(bound, 0.95, 0.005) << "the number in the comment";
  const auto& spheres = lit_scene(h).spheres();
  ASSERT_EQ(spheres.size(), 8u);
  for (const cglab::SphereProbe& sphere : spheres) {
    EXPECT_LE(cglab::testing::brightest_pixel(frame, lit_scene(h).view(), sphere)[0], bound * 255 + 1);
  }
  // S = 1 reaches it: its brightest normal, along k_d l + k_s h, lies inside the sphere's disc.
  EXPECT_GE(cglab::testing::brightest_pixel(frame, lit_scene(h).view(), spheres[0])[0], bound * 255 - 3);
}

// Pixels of a sphere at least half as bright as its brightest: the highlight's area.
long highlight_area(const cglab::Image& frame, const cglab::OrthoView& view, const cglab::SphereProbe& sphere) {
  const int peak = cglab::testing::brightest_pixel(frame, view, sphere)[1];
  long area = 0;
  cglab::testing::for_each_sphere_pixel(frame, view, sphere, 1.0,
                                        [&](const std::uint8_t* p) { area += 2 * p[1] >= peak; });
  return area;
}

TEST(SpecularExponent, TheHighlightShrinksAsSGrows) {
  DemoHarness h(std::make_unique<SpecularExponentDemo>(), "specular_only", {}, kSize, kSize);
  const cglab::Image frame = h.draw();
  const auto& spheres = lit_scene(h).spheres();
  long previous = 1 << 30;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const long area = highlight_area(frame, lit_scene(h).view(), spheres[i]);
    EXPECT_LT(area, previous) << "S = " << kExponents[i];
    previous = area;
  }
  EXPECT_LT(previous, 30) << "S = 128: a point-like highlight";
}

TEST(SpecularExponent, ThePhongTermGivesSmallerHighlightsAtTheSameS) {
  const cglab::Settings specular_only{{"diffuse", "0"}};
  DemoHarness blinn(std::make_unique<SpecularExponentDemo>(), "per_pixel", specular_only, kSize, kSize);
  const cglab::Image blinn_frame = blinn.draw();
  DemoHarness phong(std::make_unique<SpecularExponentDemo>(), "phong_term", specular_only, kSize, kSize);
  const cglab::Image phong_frame = phong.draw();
  for (size_t i = 1; i < 8; ++i) {  // at S = 1 both fill the lit half
    EXPECT_LT(highlight_area(phong_frame, lit_scene(phong).view(), lit_scene(phong).spheres()[i]),
              highlight_area(blinn_frame, lit_scene(blinn).view(), lit_scene(blinn).spheres()[i]))
        << "S = " << kExponents[i];
  }
}

// Per vertex the S = 128 highlight falls between the vertices: far from the reference, and dimmer
// than per pixel.
TEST(SpecularExponent, GouraudLosesTheSharpHighlights) {
  DemoHarness gouraud(std::make_unique<SpecularExponentDemo>(), "gouraud", {}, kSize, kSize);
  const cglab::Image faceted = gouraud.draw();
  const cglab::SphereProbe& sharp = lit_scene(gouraud).spheres()[7];
  EXPECT_GT(cglab::sphere_reference_error(faceted, lit_scene(gouraud).view(), {sharp}, 0.9).max_lsb, 40);
  DemoHarness per_pixel(std::make_unique<SpecularExponentDemo>(), "per_pixel", {}, kSize, kSize);
  const cglab::Image round = per_pixel.draw();
  EXPECT_LT(cglab::testing::brightest_pixel(faceted, lit_scene(gouraud).view(), sharp)[1] + 20,
            cglab::testing::brightest_pixel(round, lit_scene(per_pixel).view(), lit_scene(per_pixel).spheres()[7])[1]);
}

// Under each sphere its S, outside the pixels the metrics check.
TEST(SpecularExponent, EverySphereIsLabelledWithItsS) {
  DemoHarness h(std::make_unique<SpecularExponentDemo>(), "per_pixel", {{"slices", "256"}}, kSize, kSize);
  const cglab::Image frame = h.draw();
  for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
    EXPECT_GT(cglab::testing::label_pixels_below(frame, lit_scene(h).view(), sphere), 20)
        << "S = " << sphere.state.front.shininess;
  }
  EXPECT_LE(h.metric("reference_max_error_lsb"), 2);
}

}  // namespace
