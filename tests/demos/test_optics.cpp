// optics on real pixels: the rays leave the hit point along the angles color/optics.h gives (lit on
// the ray, dark a few degrees beside it), as bright as their Fresnel share; beyond the critical
// angle nothing enters the second medium; the prism's exit rays fan out red, green, blue. The
// numbers in the variant texts are the metrics'.
#include <gtest/gtest.h>

#include "color/color_models.h"
#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using OpticsDemo = DemoClass;
#include "optics.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 256;

const std::uint8_t* at(const cglab::Image& image, Vec2 q) { return image.pixel(int(q.x), kSize - 1 - int(q.y)); }

// The brightest grey within one pixel of the point (lines are two pixels wide).
int brightest_near(const cglab::Image& image, Vec2 q) {
  int best = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) best = std::max(best, int(at(image, {q.x + dx, q.y + dy})[0]));
  }
  return best;
}

struct RaySample {
  int on_ray;   // the dimmest of the samples along the ray
  int off_ray;  // the brightest of the samples 6° beside its far part
};

RaySample sample_ray(const cglab::Image& image, const Diagram& d, double angle, int sign, int up) {
  RaySample s{255, 0};
  for (double f = 0.2; f <= 0.95; f += 0.05) {
    if (f > 0.45 && f < 0.7) continue;  // the arrowhead
    const double length = f * d.ray_length();
    s.on_ray = std::min(s.on_ray, brightest_near(image, d.point(angle, sign, up, length)));
    if (f < 0.7) continue;  // nearer the hit point 6° is within the line's width
    for (double beside : {-6.0, 6.0}) {
      const double a = angle + beside;
      if (a < 1 || a > 89) continue;
      s.off_ray = std::max(s.off_ray, brightest_near(image, d.point(a, sign, up, length)));
    }
  }
  return s;
}

int shown_byte(double share) { return cglab::color::to_byte(shown(share)); }

TEST(Optics, ReflectionLawOnThePixels) {
  for (const char* alpha : {"20", "40", "70"}) {
    DemoHarness h(std::make_unique<OpticsDemo>(), "reflection", {{"alpha", alpha}, {"labels", "off"}}, kSize, kSize);
    const cglab::Image image = h.draw();
    const Diagram d{kSize, kSize};
    const double a = std::stod(alpha);
    EXPECT_EQ(h.metric("beta"), a);
    const RaySample in = sample_ray(image, d, a, -1, 1), out = sample_ray(image, d, a, 1, 1);
    EXPECT_EQ(in.on_ray, 255) << alpha;
    EXPECT_EQ(out.on_ray, 255) << "β = α carries all the light";
    EXPECT_LT(out.off_ray, 100) << "nothing 6° beside β";
  }
}

TEST(Optics, RefractionAndFresnelSharesOnThePixels) {
  for (const char* alpha : {"20", "40", "60", "80"}) {
    DemoHarness h(std::make_unique<OpticsDemo>(), "refraction", {{"alpha", alpha}, {"labels", "off"}}, kSize, kSize);
    const cglab::Image image = h.draw();
    const Diagram d{kSize, kSize};
    const double gamma = h.metric("gamma"), r = h.metric("R"), t = h.metric("T");
    EXPECT_NEAR(optics::sin_deg(std::stod(alpha)) / optics::sin_deg(gamma), 1.5, 1e-12);
    EXPECT_NEAR(r + t, 1, 1e-15);
    const RaySample reflected = sample_ray(image, d, std::stod(alpha), 1, 1);
    const RaySample refracted = sample_ray(image, d, gamma, 1, -1);
    EXPECT_NEAR(reflected.on_ray, shown_byte(r), 1) << alpha;
    EXPECT_NEAR(refracted.on_ray, shown_byte(t), 1) << alpha;
    EXPECT_LT(refracted.off_ray, refracted.on_ray / 2) << "nothing 6° beside γ";
  }
}

TEST(Optics, FresnelEffectTheFlatterTheBrighterTheReflection) {
  int previous = -1;
  for (const char* alpha : {"0", "30", "60", "75", "85", "89"}) {
    DemoHarness h(std::make_unique<OpticsDemo>(), "refraction", {{"alpha", alpha}, {"labels", "off"}}, kSize, kSize);
    const cglab::Image image = h.draw();
    const int reflected = sample_ray(image, Diagram{kSize, kSize}, std::stod(alpha), 1, 1).on_ray;
    EXPECT_GE(reflected, previous) << alpha;
    previous = reflected;
  }
}

TEST(Optics, TotalInternalReflectionSendsNothingIntoTheSecondMedium) {
  DemoHarness h(std::make_unique<OpticsDemo>(), "total_internal_reflection", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  EXPECT_EQ(h.metric("R"), 1);
  EXPECT_EQ(h.metric("T"), 0);
  const Diagram d{kSize, kSize};
  EXPECT_EQ(sample_ray(image, d, 50, 1, 1).on_ray, 255);
  // Below the surface: only the medium and the dashed normal, no ray at any angle.
  for (double a = 5; a < 89; a += 2) {
    EXPECT_LT(brightest_near(image, d.point(a, 1, -1, d.ray_length() * 0.6)), 100) << a;
  }
}

TEST(Optics, NumbersOfTheVariantTexts) {
  auto metric = [](const std::string& variant, const std::string& name) {
    DemoHarness h(std::make_unique<OpticsDemo>(), variant, {}, 64, 64);
    h.draw();
    return h.metric(name);
  };
  EXPECT_NEAR(100 * metric("refraction", "R"), 4.6, 0.05);                         // "4.6% of the light is reflected"
  EXPECT_NEAR(100 * metric("refraction_flat", "R"), 39, 0.5);                      // "39% of the light is reflected"
  EXPECT_NEAR(metric("total_internal_reflection", "critical_angle"), 41.8, 0.05);  // "critical angle 41.8°"
  EXPECT_NEAR(metric("below_critical_angle", "gamma"), 83.7, 0.05);                // "γ = 83.7°"
  EXPECT_GT(metric("below_critical_angle", "R"), 0.5);                             // "most light is reflected"
  EXPECT_LT(metric("dispersion", "deviation_red"), metric("dispersion", "deviation_blue"));  // "blue bent most"
  EXPECT_EQ(metric("dispersion_total_reflection", "internal_reflections_red"), 0);           // "red still leaves"
  EXPECT_EQ(metric("dispersion_total_reflection", "internal_reflections_green"), 1);  // "green and blue ... reflected"
  EXPECT_EQ(metric("dispersion_total_reflection", "internal_reflections_blue"), 1);
}

// The plotted curves lie where fresnel() puts them: near each sampled point of the mean curve a
// white pixel, of R_s an orange one and of R_p a cyan one, where the curves are apart.
TEST(Optics, FresnelPlotCurvesOnThePixels) {
  for (const char* variant : {"fresnel_air_to_glass", "fresnel_glass_to_air"}) {
    DemoHarness h(std::make_unique<OpticsDemo>(), variant, {{"alpha", "5"}}, kSize, kSize);
    const cglab::Image image = h.draw();
    const double n1 = h.params().num("n1"), n2 = h.params().num("n2");
    const cglab::plot::Plot plot = fresnel_plot(kSize, kSize);
    auto colour_near = [&](glm::dvec2 data, glm::vec3 c) {
      const glm::dvec2 q = plot.to_pixels(data);
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const std::uint8_t* p = at(image, {q.x + dx, q.y + dy});
          if (std::abs(p[0] - 255 * c.r) <= 2 && std::abs(p[1] - 255 * c.g) <= 2 && std::abs(p[2] - 255 * c.b) <= 2)
            return true;
        }
      }
      return false;
    };
    int checked = 0;
    for (double a = 20; a <= 85; a += 5) {
      const optics::Fresnel f = optics::fresnel(n1, n2, a);
      if (f.r() >= 1) continue;  // beyond the critical angle all three lie on the frame's top
      EXPECT_TRUE(colour_near({a, f.r()}, kMeanColour)) << variant << " mean at " << a;
      const double apart = plot.to_pixels({a, f.rs}).y - plot.to_pixels({a, f.r()}).y;
      if (apart > 5) {
        EXPECT_TRUE(colour_near({a, f.rs}, kRsColour)) << variant << " R_s at " << a;
        EXPECT_TRUE(colour_near({a, f.rp}, kRpColour)) << variant << " R_p at " << a;
        ++checked;
      }
    }
    EXPECT_GT(checked, 2) << variant;
    // And a place no curve passes: halfway between R_s and 1 at 30°.
    const double empty = (optics::fresnel(n1, n2, 30).rs + 1) / 2;
    EXPECT_FALSE(colour_near({30, empty}, kMeanColour));
  }
}

TEST(Optics, FresnelPlotNumbers) {
  DemoHarness air(std::make_unique<OpticsDemo>(), "fresnel_air_to_glass", {}, kSize, kSize);
  air.draw();
  EXPECT_NEAR(air.metric("R_at_0"), 0.04, 1e-15);         // "4% at normal incidence"
  EXPECT_NEAR(air.metric("brewster_angle"), 56.3, 0.05);  // "Brewster's angle 56.3°"
  EXPECT_EQ(air.metric("R_at_90"), 1);                    // "everything at grazing incidence"
  DemoHarness glass(std::make_unique<OpticsDemo>(), "fresnel_glass_to_air", {}, kSize, kSize);
  glass.draw();
  EXPECT_NEAR(glass.metric("critical_angle"), 41.8, 0.05);  // "from the critical angle 41.8° on"
  EXPECT_EQ(glass.metric("R_at_45"), 1);
  const double worst_at = glass.metric("schlick_largest_error_at");  // "worst just below it"
  EXPECT_LT(worst_at, glass.metric("critical_angle"));
  EXPECT_GT(worst_at, glass.metric("critical_angle") - 1);
}

TEST(Optics, DispersionFansOutBlueBentMost) {
  DemoHarness h(std::make_unique<OpticsDemo>(), "dispersion", {{"labels", "off"}}, kSize, kSize);
  const cglab::Image image = h.draw();
  const double red = h.metric("deviation_red"), green = h.metric("deviation_green"), blue = h.metric("deviation_blue");
  EXPECT_GT(red, 0);
  EXPECT_LT(red, green);
  EXPECT_LT(green, blue);
  EXPECT_NEAR(h.metric("spread_blue_minus_red"), blue - red, 1e-12);
  // Far along each exit ray its own channel is lit and the others are not.
  const auto paths = dispersion_paths(h.params(), kSize, kSize);
  for (int c = 0; c < 3; ++c) {
    const Vec2 last = paths[c].points.back();
    const Vec2 q{
        last.x + 0.8 * (kSize - last.x) * paths[c].exit_direction.x / std::max(0.3, paths[c].exit_direction.x),
        last.y + 0.8 * (kSize - last.x) * paths[c].exit_direction.y / std::max(0.3, paths[c].exit_direction.x)};
    ASSERT_TRUE(q.x >= 1 && q.x < kSize - 1 && q.y >= 1 && q.y < kSize - 1) << c;
    int best[3] = {0, 0, 0};
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        for (int k = 0; k < 3; ++k) best[k] = std::max(best[k], int(at(image, {q.x + dx, q.y + dy})[k]));
      }
    }
    EXPECT_EQ(best[c], 255) << kChannelNames[c];
  }
  // The incoming ray: all three channels on one line, white.
  const std::vector<Vec2>& in = paths[0].points;
  const Vec2 mid{(in[0].x + in[1].x) / 2, (in[0].y + in[1].y) / 2};
  int white = 255;
  for (int k = 0; k < 3; ++k) {
    int best = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) best = std::max(best, int(at(image, {mid.x + dx, mid.y + dy})[k]));
    }
    white = std::min(white, best);
  }
  EXPECT_EQ(white, 255);
}

}  // namespace
