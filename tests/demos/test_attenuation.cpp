// attenuation on real GL pixels: every variant has the same light and none clips; each wall pixel
// of the lecture's and of the quadratic picture is the unattenuated one times 1/(kc + kl d + kq d^2)
// with d the distance to the light; no pixel is brighter than unattenuated and the factors fall
// with distance; every sphere is labelled; per vertex the close light's bright spot is lost.
#include <gtest/gtest.h>

#include "support/lit_demo_test.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using AttenuationDemo = DemoClass;
#include "attenuation.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::lit_scene;
constexpr int kSize = 256;

const char* const kVariants[] = {"none", "lecture", "quadratic", "close_light", "close_light_gouraud"};

TEST(Attenuation, EveryVariantHasTheSameLightAndNoneClips) {
  DemoHarness none(std::make_unique<AttenuationDemo>(), "none", {}, kSize, kSize);
  none.draw();
  const cglab::lighting::Light& reference = lit_scene(none).spheres().at(0).state.lights[0];
  for (const char* variant : kVariants) {
    DemoHarness h(std::make_unique<AttenuationDemo>(), variant, {}, kSize, kSize);
    h.draw();
    const cglab::lighting::Light& light = lit_scene(h).spheres().at(0).state.lights[0];
    EXPECT_EQ(light.diffuse, reference.diffuse) << variant;
    EXPECT_EQ(light.specular, reference.specular) << variant;
    EXPECT_EQ(h.metric("saturated_pixels"), 0) << variant;
  }
}

// Per pixel, the matte wall's red value above the scene's ambient part I_a k_a (the frame with
// I_in = 0), attenuated against unattenuated, at every wall pixel between the spheres and the
// title (the marker left out).
void expect_wall_attenuated(const char* variant, double max_error_lsb) {
  const cglab::Settings per_pixel{{"shading", "per_pixel"}};
  DemoHarness none(std::make_unique<AttenuationDemo>(), "none", per_pixel, kSize, kSize);
  const cglab::Image unattenuated = none.draw();
  DemoHarness dark(std::make_unique<AttenuationDemo>(), "none", {{"shading", "per_pixel"}, {"intensity", "0"}}, kSize,
                   kSize);
  const cglab::Image ambient = dark.draw();
  DemoHarness h(std::make_unique<AttenuationDemo>(), variant, per_pixel, kSize, kSize);
  const cglab::Image frame = h.draw();
  const cglab::OrthoView& view = lit_scene(h).view();
  const cglab::lighting::Light& light = lit_scene(h).spheres().at(0).state.lights[0];
  const glm::dvec3 position(light.position);
  int checked = 0;
  double worst = 0;
  cglab::testing::for_each_pixel(frame, view, [&](double x, double y, const std::uint8_t* p) {
    if (y < -0.1 || y > 0.7 || std::hypot(x - position.x, y - position.y) < 0.06) return;
    const double d = glm::length(glm::dvec3(x, y, cglab::kWallZ) - position);
    const double factor =
        1 / (light.constant_attenuation + light.linear_attenuation * d + light.quadratic_attenuation * d * d);
    const int base = cglab::testing::pixel_at(ambient, view, x, y)[0];
    const double expected = (cglab::testing::pixel_at(unattenuated, view, x, y)[0] - base) * factor;
    worst = std::max(worst, std::abs(p[0] - base - expected));
    ++checked;
  });
  EXPECT_LE(worst, max_error_lsb) << variant;
  EXPECT_GT(checked, 20000) << variant;
}

TEST(Attenuation, TheLecturesFactorIsOneOverEpsilonPlusTheDistanceToTheLight) {
  DemoHarness h(std::make_unique<AttenuationDemo>(), "lecture", {}, kSize, kSize);
  h.draw();
  const cglab::lighting::Light& light = lit_scene(h).spheres().at(0).state.lights[0];
  EXPECT_EQ(light.constant_attenuation, float(h.params().num("epsilon")));
  EXPECT_EQ(light.linear_attenuation, 1);
  EXPECT_EQ(light.quadratic_attenuation, 0);
  expect_wall_attenuated("lecture", 1.5);
}

TEST(Attenuation, TheQuadraticFactorReachesEveryWallPixel) { expect_wall_attenuated("quadratic", 1.5); }

// What the demo's comment promises: attenuated, no sphere pixel is brighter than unattenuated (every
// factor is at most 1 where the light meets a surface), the nearest sphere's near side is about as
// bright, and the factors at the centres fall with the distance, the quadratic ones faster.
TEST(Attenuation, NoPixelIsBrighterThanUnattenuated) {
  const cglab::Settings per_pixel{{"shading", "per_pixel"}};
  DemoHarness none(std::make_unique<AttenuationDemo>(), "none", per_pixel, kSize, kSize);
  const cglab::Image unattenuated = none.draw();
  const cglab::OrthoView& view = lit_scene(none).view();
  for (const char* variant : {"lecture", "quadratic"}) {
    DemoHarness h(std::make_unique<AttenuationDemo>(), variant, per_pixel, kSize, kSize);
    const cglab::Image frame = h.draw();
    int brighter = 0;
    for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
      cglab::testing::for_each_pixel(frame, view, [&](double x, double y, const std::uint8_t* p) {
        if (!cglab::testing::on_sphere(sphere, x, y, 0.95)) return;
        const std::uint8_t* q = cglab::testing::pixel_at(unattenuated, view, x, y);
        for (int c = 0; c < 3; ++c) brighter += p[c] > q[c] + 1;
      });
    }
    EXPECT_EQ(brighter, 0) << variant;
    const cglab::SphereProbe& nearest = lit_scene(h).spheres().at(0);
    EXPECT_GT(cglab::testing::brightest_pixel(frame, view, nearest)[0],
              cglab::testing::brightest_pixel(unattenuated, view, nearest)[0] - 15)
        << variant;
    std::vector<double> factors;
    for (int i = 1; i <= 4; ++i) factors.push_back(h.metric("attenuation_sphere_" + std::to_string(i)));
    for (int i = 1; i < 4; ++i) EXPECT_LT(factors[i], factors[i - 1]) << variant;
    EXPECT_LT(factors[3], variant == std::string("quadratic") ? 0.2 : 0.5) << variant;
  }
  for (int i = 1; i <= 4; ++i) EXPECT_EQ(none.metric("attenuation_sphere_" + std::to_string(i)), 1);
}

TEST(Attenuation, EverySphereIsLabelled) {
  DemoHarness h(std::make_unique<AttenuationDemo>(), "lecture", {{"shading", "per_pixel"}, {"slices", "256"}}, kSize,
                kSize);
  const cglab::Image frame = h.draw();
  ASSERT_EQ(lit_scene(h).spheres().size(), 4u);
  for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
    EXPECT_GT(cglab::testing::label_pixels_below(frame, lit_scene(h).view(), sphere), 20)
        << "the sphere at x = " << sphere.centre.x;
  }
  EXPECT_LE(h.metric("reference_max_error_lsb"), 2);
}

// The wall's brightest pixel: the spot in front of the close light. Lit per vertex on 8 x 8 quads,
// it is interpolated away.
int brightest_wall_pixel(const char* variant) {
  DemoHarness h(std::make_unique<AttenuationDemo>(), variant, {}, kSize, kSize);
  const cglab::Image frame = h.draw();
  const glm::dvec4 light = lit_scene(h).spheres().at(0).state.lights[0].position;
  int brightest = 0;
  cglab::testing::for_each_pixel(frame, lit_scene(h).view(), [&](double x, double y, const std::uint8_t* p) {
    const double r = std::hypot(x - light.x, y - light.y);
    if (r > 0.06 && r < 0.2) brightest = std::max<int>(brightest, p[0]);
  });
  return brightest;
}

TEST(Attenuation, PerVertexTheCloseLightsSpotIsLost) {
  EXPECT_GT(brightest_wall_pixel("close_light"), brightest_wall_pixel("close_light_gouraud") + 40);
}

// The numbers in the variant texts are the parameters the variants draw with.
TEST(Attenuation, TheVariantTextsNumbersAreTheParameters) {
  using cglab::testing::contains;
  using cglab::testing::variant_text;
  DemoHarness close(std::make_unique<AttenuationDemo>(), "close_light", {}, 32, 32);
  std::ostringstream gap;
  gap << "the light " << close.params().num("light_z") - cglab::kWallZ << " in front of the wall";
  EXPECT_TRUE(contains(variant_text(close, "close_light"), gap.str()));
  DemoHarness coarse(std::make_unique<AttenuationDemo>(), "close_light_gouraud", {}, 32, 32);
  const std::string slices = coarse.params().text("slices");
  EXPECT_TRUE(contains(variant_text(coarse, "close_light_gouraud"), slices + " x " + slices + " quads"));
  DemoHarness none(std::make_unique<AttenuationDemo>(), "none", {}, 32, 32);
  none.draw();
  const cglab::lighting::Light& light = lit_scene(none).spheres().at(0).state.lights[0];
  std::ostringstream factors;
  factors << "kc = " << light.constant_attenuation << ", kl = kq = 0";
  EXPECT_TRUE(contains(variant_text(none, "none"), factors.str()));
  EXPECT_EQ(light.linear_attenuation, 0);
  EXPECT_EQ(light.quadratic_attenuation, 0);
}

}  // namespace
