// materials on real GL pixels: with GL_LIGHT_MODEL_TWO_SIDE the bowl's inside has the back
// material, without it the front material; the metrics check the bowl inside and out; plastic's
// highlight is white and metal's coloured; GL_EMISSION adds its colour and lights nothing else;
// glColor reaches the material only through GL_COLOR_MATERIAL; no highlight clips to white, and
// every sphere is labelled.
#include <gtest/gtest.h>

#include "support/lit_demo_test.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using MaterialsDemo = DemoClass;
#include "materials.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::lit_scene;
using cglab::testing::pixel_at;
using cglab::testing::sphere_pixel;
constexpr int kSize = 256;

// A point of the bowl's opening (tilt 55, opening 65): the inside of its far side shows there,
// its inward normal 50 degrees from the light.
constexpr double kInsideX = 0, kInsideY = 0;

TEST(Materials, TwoSidedLightingGivesTheInsideTheBackMaterial) {
  DemoHarness two(std::make_unique<MaterialsDemo>(), "two_side", {}, kSize, kSize);
  const cglab::Image lit = two.draw();
  const std::uint8_t* inside = pixel_at(lit, lit_scene(two).view(), kInsideX, kInsideY);
  EXPECT_GT(inside[0], 150) << "the back material is orange and faces the light";
  EXPECT_GT(inside[0], inside[1]);
  EXPECT_GT(inside[1], inside[2]);

  DemoHarness one(std::make_unique<MaterialsDemo>(), "one_side", {}, kSize, kSize);
  const cglab::Image dark = one.draw();
  const std::uint8_t* wrong = pixel_at(dark, lit_scene(one).view(), kInsideX, kInsideY);
  EXPECT_GT(wrong[2], wrong[0]) << "one-sided: the front material (blue)";
  // The outward normal faces away from the light: only GL's default scene ambient 0.2 times the
  // front material's k_a (0.2, 0.4, 0.9) is left.
  const double front[3] = {0.2, 0.4, 0.9};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(wrong[c], 0.2 * front[c] * 255, 2) << "channel " << c;
}

// The metric covers the bowl: its outside and, through the opening, its back faces; and it fails
// when the reference assumes the other light model.
TEST(Materials, TheMetricsCheckTheBowlInsideAndOut) {
  for (const char* variant : {"two_side", "one_side"}) {
    DemoHarness h(std::make_unique<MaterialsDemo>(), variant, {{"shading", "per_pixel"}, {"slices", "256"}}, kSize,
                  kSize);
    const cglab::Image frame = h.draw();
    EXPECT_GT(h.metric("reference_pixels"), 15000) << variant;
    EXPECT_LE(h.metric("reference_max_error_lsb"), 2) << variant;
    std::vector<cglab::SphereProbe> other = lit_scene(h).spheres();
    ASSERT_EQ(other.size(), 1u);
    EXPECT_GT(other[0].open_degrees, 0);
    other[0].state.model.two_side = !other[0].state.model.two_side;
    EXPECT_GT(cglab::sphere_reference_error(frame, lit_scene(h).view(), other, 0.9).max_lsb, 50) << variant;
  }
}

// The light's 0.6 keeps every material's sum below 1: no checked pixel of any variant has a channel
// at 255, per vertex or per pixel.
TEST(Materials, NoHighlightClipsToWhite) {
  cglab::testing::expect_nothing_clips<MaterialsDemo>(
      {"two_side", "one_side", "kinds", "emission", "color_material", "color_ignored"}, {"gouraud", "per_pixel"}, kSize,
      kSize);
}

// Under each sphere of the rows what it is (matte/plastic/metal, its GL_EMISSION, its glColor), in
// light text on the black background outside the checked pixels (per pixel within 2 LSB).
TEST(Materials, EverySphereIsLabelled) {
  for (const char* variant : {"kinds", "emission", "color_material", "color_ignored"}) {
    DemoHarness h(std::make_unique<MaterialsDemo>(), variant, {{"shading", "per_pixel"}}, kSize, kSize);
    const cglab::Image frame = h.draw();
    ASSERT_EQ(lit_scene(h).spheres().size(), 3u) << variant;
    for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
      EXPECT_GT(cglab::testing::label_pixels_below(frame, lit_scene(h).view(), sphere), 40)
          << variant << ": a label under the sphere at x = " << sphere.centre.x;
    }
    EXPECT_LE(h.metric("reference_max_error_lsb"), 2) << variant;
  }
}

TEST(Materials, PlasticHasAWhiteHighlightAndMetalAColouredOne) {
  DemoHarness h(std::make_unique<MaterialsDemo>(), "kinds", {{"shading", "per_pixel"}}, kSize, kSize);
  const cglab::Image frame = h.draw();
  const auto& spheres = lit_scene(h).spheres();
  ASSERT_EQ(spheres.size(), 3u);
  const auto plastic = cglab::testing::brightest_pixel(frame, lit_scene(h).view(), spheres[1]);
  const auto metal = cglab::testing::brightest_pixel(frame, lit_scene(h).view(), spheres[2]);
  // White k_s 0.9 under I_in 0.6 adds 0.54 to every channel: the green plastic's red and blue,
  // which k_d alone keeps below 0.2 (51), rise above 150 at the highlight.
  EXPECT_GT(plastic[0], 150) << "the green plastic's highlight is white";
  EXPECT_GT(plastic[2], 150);
  EXPECT_LT(metal[2], metal[0] * 0.6) << "the metal's highlight has its own colour";
}

// Points on the sides that face away from the light (-0.4, 0.8, 1): only ambient and emission.
TEST(Materials, EmissionAddsItsColourAndLightsNothingElse) {
  DemoHarness h(std::make_unique<MaterialsDemo>(), "emission", {}, kSize, kSize);
  const cglab::Image frame = h.draw();
  const cglab::OrthoView& view = lit_scene(h).view();
  const auto& spheres = lit_scene(h).spheres();
  ASSERT_EQ(spheres.size(), 3u);
  const int unlit_red = sphere_pixel(frame, view, spheres[0], 0.6, -0.6)[0];
  for (int i = 1; i < 3; ++i) {
    const double emission = h.params().num("emission") * i / 2;
    EXPECT_NEAR(sphere_pixel(frame, view, spheres[i], 0.6, -0.6)[0] - unlit_red, emission * 255, 2) << i;
  }
  const std::uint8_t* between = pixel_at(frame, view, (spheres[1].centre.x + spheres[2].centre.x) / 2, 0);
  EXPECT_EQ(between[0] + between[1] + between[2], 0) << "an emissive sphere lights nothing else";
}

TEST(Materials, GlColorReachesTheMaterialOnlyThroughColorMaterial) {
  DemoHarness tracked(std::make_unique<MaterialsDemo>(), "color_material", {}, kSize, kSize);
  const cglab::Image coloured = tracked.draw();
  const auto& spheres = lit_scene(tracked).spheres();
  ASSERT_EQ(spheres.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const std::uint8_t* p = sphere_pixel(coloured, lit_scene(tracked).view(), spheres[i], -0.3, 0.3);
    EXPECT_EQ(std::max_element(p, p + 3) - p, i) << "sphere " << i << " takes its glColor (red, green, blue)";
  }
  DemoHarness ignored(std::make_unique<MaterialsDemo>(), "color_ignored", {}, kSize, kSize);
  const cglab::Image grey = ignored.draw();
  std::vector<std::array<double, 3>> means;
  for (const cglab::SphereProbe& sphere : lit_scene(ignored).spheres()) {
    std::array<double, 3> sum{0, 0, 0};
    long n = 0;
    cglab::testing::for_each_sphere_pixel(grey, lit_scene(ignored).view(), sphere, 0.9, [&](const std::uint8_t* p) {
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
      ++n;
    });
    means.push_back({sum[0] / n, sum[1] / n, sum[2] / n});
  }
  ASSERT_EQ(means.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(means[i][0], means[i][2], 0.5) << "sphere " << i << " stays grey: lighting ignores glColor";
    EXPECT_NEAR(means[i][0], means[0][0], 0.5) << "sphere " << i;
  }
}

}  // namespace
