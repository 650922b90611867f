// color/optics.h alone: the reflection and refraction laws, total internal reflection, the prism's
// minimum deviation, and the Fresnel reflectance stress-tested where the lecture's sin/tan form is
// 0/0 or singular: normal incidence, grazing incidence, the critical angle, n1 = n2, Brewster.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "color/optics.h"

namespace cglab::optics {
namespace {

std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// Index pairs: air/glass both ways, air/water, air/diamond, almost equal, equal, extreme.
const std::vector<std::pair<double, double>> kPairs = {
    {1.0, 1.5}, {1.5, 1.0},         {1.0, 1.333},       {1.333, 1.0}, {1.0, 2.417}, {2.417, 1.0},
    {1.5, 1.5}, {1.0, 1.0 + 1e-12}, {1.0 + 1e-12, 1.0}, {1.0, 100.0}, {100.0, 1.0}, {1e-3, 1e3}};

// The angles that break naive forms, plus a fine sweep.
std::vector<double> stress_angles(double n1, double n2) {
  std::vector<double> a = {0, 1e-300, 4.9e-324, 1e-12, 1e-6, 45, 89.999999, 90 - 1e-12, 90};
  a.push_back(brewster_angle(n1, n2));
  if (auto c = critical_angle(n1, n2)) {
    for (double d : {-1e-6, -1e-12, 0.0, 1e-12, 1e-6}) a.push_back(std::clamp(*c + d, 0.0, 90.0));
    a.push_back(std::nextafter(*c, 0.0));
    a.push_back(std::nextafter(*c, 90.0));
  }
  for (int i = 0; i <= 9000; ++i) a.push_back(i / 100.0);
  return a;
}

TEST(Refraction, SineRatioIsTheIndexRatio) {
  for (const auto& [n1, n2] : kPairs) {
    for (double alpha = 1; alpha < 90; alpha += 1) {
      const auto gamma = refraction_angle(n1, n2, alpha);
      const auto critical = critical_angle(n1, n2);
      if (critical && alpha > *critical) {
        EXPECT_FALSE(gamma) << "beyond the critical angle there is no refracted ray";
        continue;
      }
      ASSERT_TRUE(gamma) << n1 << " " << n2 << " " << alpha;
      if (*gamma > 0 && *gamma < 90) {
        EXPECT_NEAR(sin_deg(alpha) / sin_deg(*gamma), n2 / n1, 1e-12 * n2 / n1);
      }
    }
  }
}

TEST(Refraction, CriticalAngle) {
  EXPECT_FALSE(critical_angle(1.0, 1.5));
  EXPECT_FALSE(critical_angle(1.5, 1.5));
  const double c = *critical_angle(1.5, 1.0);
  EXPECT_NEAR(c, 41.8103148957786, 1e-9);  // asin(1/1.5)
  EXPECT_TRUE(refraction_angle(1.5, 1.0, c - 1e-9));
  EXPECT_FALSE(refraction_angle(1.5, 1.0, c + 1e-9));
}

TEST(Angles, ExactAtZeroAndNinety) {
  EXPECT_EQ(sin_deg(0), 0);
  EXPECT_EQ(cos_deg(0), 1);
  EXPECT_EQ(sin_deg(90), 1);
  EXPECT_EQ(cos_deg(90), 0);
  EXPECT_NEAR(sin_deg(30), 0.5, 1e-16);
}

TEST(Fresnel, StressPointsAreFiniteInRangeAndConserveEnergy) {
  long points = 0;
  double worst_sum = 0;
  for (const auto& [n1, n2] : kPairs) {
    for (double alpha : stress_angles(n1, n2)) {
      const Fresnel f = fresnel(n1, n2, alpha);
      for (double v : {f.rs, f.rp, f.ts, f.tp}) {
        ASSERT_TRUE(std::isfinite(v)) << n1 << " " << n2 << " " << alpha;
        ASSERT_GE(v, 0);
        ASSERT_LE(v, 1) << n1 << " " << n2 << " " << alpha << " " << v - 1;
      }
      worst_sum = std::max({worst_sum, std::fabs(f.rs + f.ts - 1), std::fabs(f.rp + f.tp - 1)});
      ++points;
    }
  }
  EXPECT_LE(worst_sum, 4 * std::numeric_limits<double>::epsilon()) << "R + T = 1 over " << points << " points";
  RecordProperty("largest_R_plus_T_minus_1", short_number(worst_sum));
  RecordProperty("points", std::to_string(points));
}

TEST(Fresnel, NormalIncidence) {
  for (const auto& [n1, n2] : kPairs) {
    const Fresnel f = fresnel(n1, n2, 0);
    const double expected = normal_reflectance(n1, n2);
    EXPECT_NEAR(f.rs, expected, 2e-16 + 1e-15 * expected) << n1 << " " << n2;
    EXPECT_NEAR(f.rp, expected, 2e-16 + 1e-15 * expected) << n1 << " " << n2;
    // And the limit from above: continuous.
    EXPECT_NEAR(fresnel(n1, n2, 1e-6).r(), expected, 1e-12);
  }
  EXPECT_NEAR(fresnel(1.0, 1.5, 0).r(), 0.04, 1e-16);
  EXPECT_TRUE(std::isnan(lecture_fresnel_form(1.0, 1.5, 0))) << "the lecture's form is 0/0 at normal incidence";
}

TEST(Fresnel, GrazingIncidenceReflectsEverything) {
  for (const auto& [n1, n2] : kPairs) {
    if (n1 == n2) continue;
    const Fresnel f = fresnel(n1, n2, 90);
    EXPECT_EQ(f.rs, 1) << n1 << " " << n2;
    EXPECT_EQ(f.rp, 1) << n1 << " " << n2;
    EXPECT_EQ(f.t(), 0);
  }
}

TEST(Fresnel, TotalInternalReflection) {
  for (const auto& [n1, n2] : kPairs) {
    const auto c = critical_angle(n1, n2);
    if (!c) continue;
    for (double alpha : {std::nextafter(*c, 90.0), *c + 1e-9, (*c + 90) / 2, 90.0}) {
      const Fresnel f = fresnel(n1, n2, alpha);
      EXPECT_EQ(f.r(), 1) << n1 << " " << n2 << " " << alpha;
      EXPECT_EQ(f.t(), 0);
    }
    // Continuous towards the critical angle from below.
    EXPECT_GT(fresnel(n1, n2, *c - 1e-12).r(), 0.999) << n1 << " " << n2;
  }
}

TEST(Fresnel, EqualIndicesReflectNothing) {
  for (double n : {1.0, 1.5, 1e-3, 1e3}) {
    for (double alpha : {0.0, 30.0, 89.0, 90.0}) {
      const Fresnel f = fresnel(n, n, alpha);
      EXPECT_EQ(f.r(), 0);
      EXPECT_EQ(f.t(), 1);
    }
  }
}

TEST(Fresnel, BrewsterAngleHasNoPPolarisedReflection) {
  for (const auto& [n1, n2] : kPairs) {
    if (n1 == n2) continue;
    EXPECT_LT(fresnel(n1, n2, brewster_angle(n1, n2)).rp, 1e-20) << n1 << " " << n2;
  }
}

TEST(Fresnel, AgreesWithTheLecturesFormWhereThatIsDefined) {
  double worst = 0;
  for (const auto& [n1, n2] : {std::pair{1.0, 1.5}, {1.5, 1.0}, {1.0, 1.333}, {1.0, 2.417}}) {
    for (double alpha = 0.5; alpha < 90; alpha += 0.5) {
      const double lecture = lecture_fresnel_form(n1, n2, alpha);
      if (std::isnan(lecture)) continue;  // beyond the critical angle
      worst = std::max(worst, std::fabs(lecture - fresnel(n1, n2, alpha).r()));
    }
  }
  EXPECT_LT(worst, 1e-13);
  RecordProperty("largest_difference", short_number(worst));
}

TEST(Fresnel, MoreReflectionTheFlatterTheIncidence) {
  // The lecture: the larger the angle of incidence, the more is reflected and the less refracted.
  for (const auto& [n1, n2] : {std::pair{1.0, 1.5}, {1.0, 1.333}, {1.0, 2.417}, {1.5, 1.0}}) {
    double previous = -1;
    for (double alpha = 0; alpha <= 90; alpha += 0.01) {
      const double r = fresnel(n1, n2, alpha).r();
      EXPECT_GE(r, previous - 1e-15) << n1 << " " << n2 << " " << alpha;
      previous = r;
    }
  }
}

TEST(Schlick, ExactAtTheEndsLargestErrorInBetween) {
  for (const auto& [n1, n2] : {std::pair{1.0, 1.5}, {1.0, 1.333}, {1.0, 2.417}, {1.5, 1.0}}) {
    EXPECT_NEAR(schlick(n1, n2, 0), fresnel(n1, n2, 0).r(), 1e-16);
    EXPECT_EQ(schlick(n1, n2, 90), 1);
    const LargestError e = schlick_largest_error(n1, n2);
    EXPECT_GT(e.error, 0);
    EXPECT_GT(e.alpha, 0);
    EXPECT_LT(e.alpha, 90);
    // No sampled angle is worse than the refined maximum.
    for (double alpha = 0; alpha <= 90; alpha += 0.003) {
      EXPECT_LE(std::fabs(schlick(n1, n2, alpha) - fresnel(n1, n2, alpha).r()), e.error + 1e-15);
    }
    RecordProperty("schlick_" + short_number(n1) + "_to_" + short_number(n2),
                   short_number(e.error) + " at " + short_number(e.alpha) + " degrees");
  }
}

TEST(Bend, MirrorAndSnell) {
  const Vec2 normal{0, 1};
  const double a = 35 * std::numbers::pi / 180;
  const Vec2 in{std::sin(a), -std::cos(a)};
  const Bend glass = refract_or_reflect(in, normal, 1.0, 1.5);
  EXPECT_TRUE(glass.refracted);
  EXPECT_NEAR(std::asin(glass.direction.x) * 180 / std::numbers::pi, *refraction_angle(1.0, 1.5, 35), 1e-12);
  EXPECT_NEAR(std::hypot(glass.direction.x, glass.direction.y), 1, 1e-15);
  const double steep = 60 * std::numbers::pi / 180;
  const Bend mirror = refract_or_reflect({std::sin(steep), -std::cos(steep)}, normal, 1.5, 1.0);
  EXPECT_FALSE(mirror.refracted);
  EXPECT_NEAR(mirror.direction.x, std::sin(steep), 1e-15);  // β = α
  EXPECT_NEAR(mirror.direction.y, std::cos(steep), 1e-15);
}

TEST(Prism, MinimumDeviation) {
  // An equilateral prism, apex up; at minimum deviation the ray inside runs parallel to the base and
  // n = sin((A + δ)/2) / sin(A/2).
  const double s = std::sqrt(3.0);
  const std::vector<Vec2> prism = {{-1, 0}, {1, 0}, {0, s}};
  for (double n : {1.5, 1.7847, 1.333}) {
    const double apex = 60;
    const double incidence = std::asin(n * sin_deg(apex / 2)) * 180 / std::numbers::pi;
    // Left face: outward normal at 150°; the incoming direction makes `incidence` with its inverse.
    const double heading = (-30 + incidence) * std::numbers::pi / 180;  // the inverse normal points at -30°
    const Vec2 d{std::cos(heading), std::sin(heading)};
    const Vec2 hit{-0.5, s / 2};
    const RayPath path = trace_through_polygon(prism, 1.0, n, {hit.x - 2 * d.x, hit.y - 2 * d.y}, d);
    ASSERT_TRUE(path.left_polygon);
    ASSERT_EQ(path.points.size(), 3u);
    EXPECT_EQ(path.internal_reflections, 0);
    EXPECT_NEAR(path.points[1].y, path.points[2].y, 1e-12) << "parallel to the base inside";
    const double deviation = -angle_between(d, path.exit_direction);
    EXPECT_NEAR(std::sin((apex + deviation) / 2 * std::numbers::pi / 180) / std::sin(apex / 2 * std::numbers::pi / 180),
                n, 1e-12);
  }
}

TEST(Prism, TotalInternalReflectionAtTheSecondFace) {
  // n = 1.79, apex 60°, incidence 50°: inside, the second face is met at 34.7°, beyond the critical
  // angle 34.0°; the ray is reflected down to the base and leaves there.
  const double s = std::sqrt(3.0);
  const std::vector<Vec2> prism = {{-1, 0}, {1, 0}, {0, s}};
  const double heading = (-30 + 50) * std::numbers::pi / 180;
  const Vec2 d{std::cos(heading), std::sin(heading)};
  const RayPath path = trace_through_polygon(prism, 1.0, 1.79, {-0.5 - 2 * d.x, s / 2 - 2 * d.y}, d);
  EXPECT_EQ(path.internal_reflections, 1);
  EXPECT_TRUE(path.left_polygon);
  ASSERT_EQ(path.points.size(), 4u);
  EXPECT_NEAR(path.points[3].y, 0, 1e-12) << "it leaves through the base";
}

}  // namespace
}  // namespace cglab::optics
