// phong_vs_blinn on real GL pixels: Blinn's (h.N)^S with Phong's S gives a wider highlight than
// (r.a)^S, Blinn with 4 S nearly Phong's; the best factor the metrics fit is the README's (3.90
// for the default light, 3.39 for oblique_light), and oblique light leaves a difference no
// exponent removes: Phong's highlight is more elongated than Blinn's. Each sphere is labelled.
#include <gtest/gtest.h>

#include "support/lit_demo_test.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using PhongVsBlinnDemo = DemoClass;
#include "phong_vs_blinn.cpp"

namespace {

using cglab::testing::DemoHarness;
using cglab::testing::lit_scene;
constexpr int kSize = 256;

// The highlight: a sphere's pixels above 200, which k_d = 0.35 alone (with the scene's ambient,
// at most 0.42 * 255 = 107) never reaches. Its pixel count and how stretched it is: the ratio of
// the larger to the smaller spread along its principal axes.
struct Highlight {
  int area = 0;
  double stretch = 0;
};
Highlight highlight(const cglab::Image& frame, const cglab::OrthoView& view, const cglab::SphereProbe& sphere) {
  std::vector<glm::dvec2> points;
  cglab::testing::for_each_pixel(frame, view, [&](double x, double y, const std::uint8_t* p) {
    if (cglab::testing::on_sphere(sphere, x, y, 1) && p[1] > 200) points.emplace_back(x, y);
  });
  glm::dvec2 mean(0);
  for (const glm::dvec2& q : points) mean += q / double(points.size());
  double xx = 0, yy = 0, xy = 0;
  for (const glm::dvec2& q : points) {
    xx += (q.x - mean.x) * (q.x - mean.x);
    yy += (q.y - mean.y) * (q.y - mean.y);
    xy += (q.x - mean.x) * (q.y - mean.y);
  }
  const double half_trace = (xx + yy) / 2, root = std::sqrt((xx - yy) * (xx - yy) / 4 + xy * xy);
  return {int(points.size()), std::sqrt((half_trace + root) / (half_trace - root))};
}

std::vector<Highlight> highlights(DemoHarness& h) {
  const cglab::Image frame = h.draw();
  std::vector<Highlight> result;
  for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
    result.push_back(highlight(frame, lit_scene(h).view(), sphere));
  }
  return result;
}

TEST(PhongVsBlinn, TheSameSIsWiderAndFourSIsAlmostPhong) {
  DemoHarness h(std::make_unique<PhongVsBlinnDemo>(), "three_spheres", {}, kSize, kSize);
  const std::vector<Highlight> three = highlights(h);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_GT(three[1].area, 3 * three[0].area) << "Blinn's S = 16 against Phong's";
  EXPECT_NEAR(three[2].area, three[0].area, 0.15 * three[0].area) << "Blinn's S = 64 against Phong's S = 16";
  // The metrics: the Blinn spheres' pixels against the Phong reference.
  EXPECT_GT(h.metric("same_exponent_vs_phong_rms_lsb"), 20);
  EXPECT_LT(h.metric("higher_exponent_vs_phong_rms_lsb"), 2);
}

// Nothing the lesson compares clips: no sphere pixel of any variant has a channel at 255.
TEST(PhongVsBlinn, NoHighlightClipsToWhite) {
  for (const char* variant : {"three_spheres", "oblique_light", "sharp_highlight"}) {
    DemoHarness h(std::make_unique<PhongVsBlinnDemo>(), variant, {}, kSize, kSize);
    h.draw();
    EXPECT_EQ(h.metric("saturated_pixels"), 0) << variant;
  }
}

// The numbers README.md gives, from the metrics' fit for each variant's light.
TEST(PhongVsBlinn, TheBestFactorsAreTheREADMEs) {
  DemoHarness near(std::make_unique<PhongVsBlinnDemo>(), "three_spheres", {}, kSize, kSize);
  near.draw();
  EXPECT_NEAR(near.metric("best_blinn_factor"), 3.90, 0.005);
  const double near_error = near.metric("best_blinn_max_error_lsb");
  DemoHarness oblique(std::make_unique<PhongVsBlinnDemo>(), "oblique_light", {}, kSize, kSize);
  oblique.draw();
  EXPECT_NEAR(oblique.metric("best_blinn_factor"), 3.39, 0.005);
  EXPECT_GT(oblique.metric("best_blinn_max_error_lsb"), 3 * near_error) << "what no exponent removes";
}

// From the side, 4 S leaves a difference in the frame: (h.N)^S is round about h, (r.a)^S falls
// off more slowly across the plane of l and a, so Phong's highlight is the more elongated one.
TEST(PhongVsBlinn, ObliqueLightElongatesPhongsHighlightMore) {
  DemoHarness near(std::make_unique<PhongVsBlinnDemo>(), "three_spheres", {}, kSize, kSize);
  near.draw();
  const double near_difference = near.metric("higher_exponent_vs_phong_rms_lsb");
  DemoHarness h(std::make_unique<PhongVsBlinnDemo>(), "oblique_light", {}, kSize, kSize);
  const std::vector<Highlight> three = highlights(h);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_GT(three[0].stretch, three[2].stretch + 0.1) << "Phong S = 16 against Blinn S = 64";
  EXPECT_GT(h.metric("higher_exponent_vs_phong_rms_lsb"), 3 * near_difference);
}

// Under each sphere its model and S, outside the pixels the metrics check.
TEST(PhongVsBlinn, EverySphereIsLabelled) {
  DemoHarness h(std::make_unique<PhongVsBlinnDemo>(), "three_spheres", {{"slices", "256"}}, kSize, kSize);
  const cglab::Image frame = h.draw();
  for (const cglab::SphereProbe& sphere : lit_scene(h).spheres()) {
    EXPECT_GT(cglab::testing::label_pixels_below(frame, lit_scene(h).view(), sphere), 20)
        << "the sphere at x = " << sphere.centre.x;
  }
  EXPECT_LE(h.metric("reference_max_error_lsb"), 2);
}

// The exponents in the variant texts are the ones the spheres are drawn with.
TEST(PhongVsBlinn, TheVariantTextsExponentsAreTheSpheres) {
  for (const char* variant : {"three_spheres", "sharp_highlight"}) {
    DemoHarness h(std::make_unique<PhongVsBlinnDemo>(), variant, {}, 64, 64);
    h.draw();
    std::ostringstream text;
    const auto& spheres = lit_scene(h).spheres();
    ASSERT_EQ(spheres.size(), 3u);
    text << "Phong S = " << spheres[0].state.front.shininess << " | Blinn S = " << spheres[1].state.front.shininess
         << " | Blinn S = " << spheres[2].state.front.shininess;
    EXPECT_EQ(cglab::testing::variant_text(h, variant), text.str());
  }
}

}  // namespace
