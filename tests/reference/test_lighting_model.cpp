// The CPU reference of common/lighting_model.h on its own: the lecture's formulas term by term,
// the lecture's notation against GL's equation, the degenerate inputs (never NaN), and the
// lecture's claim that Blinn needs a higher exponent to look like Phong (about 4x).
#include <gtest/gtest.h>
#include <numbers>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "reference/lighting_model.h"

namespace cglab::lighting {
namespace {

bool finite(const glm::dvec4& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

// One white directional light, no ambient anywhere: what is left is diffuse and specular.
LightingState bare(const glm::dvec4& position) {
  LightingState s;
  s.model.ambient = glm::dvec4(0, 0, 0, 1);
  s.front.ambient = glm::dvec4(0, 0, 0, 1);
  s.lights[0].enabled = true;
  s.lights[0].position = position;
  return s;
}

TEST(LightingModel, DefaultsAreGLs) {
  const LightingState s;
  EXPECT_EQ(s.lights[0].diffuse, glm::dvec4(1));
  EXPECT_EQ(s.lights[1].diffuse, glm::dvec4(0, 0, 0, 1));
  EXPECT_EQ(s.model.ambient, glm::dvec4(0.2, 0.2, 0.2, 1));  // "voreingestellt: graues Ambiente-Licht"
  EXPECT_EQ(s.front.diffuse, glm::dvec4(0.8, 0.8, 0.8, 1));
  EXPECT_FALSE(s.lights[0].enabled);
  // Nothing enabled: emission + material ambient x scene ambient = 0.04 grey.
  const glm::dvec4 c = evaluate(s, {{0, 0, -1}, {0, 0, 1}});
  EXPECT_NEAR(c.r, 0.04, 1e-12);
}

TEST(LightingModel, AmbientIsIndependentOfDirection) {
  LightingState s;
  s.front.diffuse = glm::dvec4(0, 0, 0, 1);
  s.model.ambient = {0.5, 0.25, 1, 1};
  s.front.ambient = {0.4, 0.8, 0.2, 1};
  for (const glm::dvec3 n : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0)}) {
    const glm::dvec4 c = evaluate(s, {{0, 0, -1}, n});
    EXPECT_NEAR(c.r, 0.2, 1e-12);  // I_a k_a per channel
    EXPECT_NEAR(c.g, 0.2, 1e-12);
    EXPECT_NEAR(c.b, 0.2, 1e-12);
  }
}

TEST(LightingModel, DiffuseFollowsLambertsCosineAndIgnoresTheViewer) {
  LightingState s = bare({0, 0, 1, 0});
  for (double degrees : {0.0, 30.0, 60.0, 89.0, 120.0}) {
    const double a = degrees * std::numbers::pi / 180;
    const glm::dvec3 n(std::sin(a), 0, std::cos(a));
    s.model.local_viewer = false;
    const double infinite = evaluate(s, {{0.3, 0, -2}, n}).g;
    s.model.local_viewer = true;
    const double local = evaluate(s, {{0.3, 0, -2}, n}).g;
    EXPECT_NEAR(infinite, 0.8 * std::max(std::cos(a), 0.0), 1e-12) << degrees;
    EXPECT_EQ(infinite, local);  // no specular material: the viewer does not matter
  }
}

TEST(LightingModel, SpecularPeaksInTheMirrorDirectionAndNeedsALitSide) {
  LightingState s = bare({0, 0, 1, 0});
  s.front.diffuse = glm::dvec4(0, 0, 0, 1);
  s.front.specular = glm::dvec4(1);
  s.front.shininess = 20;
  // Light and eye along +z: the highlight is where n = z, darker as n tilts.
  EXPECT_NEAR(evaluate(s, {{0, 0, -1}, {0, 0, 1}}).r, 1, 1e-12);
  EXPECT_LT(evaluate(s, {{0, 0, -1}, safe_normalize({0.2, 0, 1})}).r, 0.9);
  // A light behind the surface gives no highlight even where h.n > 0.
  s.lights[0].position = {0, 0.2, -1, 0};
  EXPECT_EQ(evaluate(s, {{0, 0, -1}, {0, 0, 1}}).r, 0);
}

TEST(LightingModel, ComponentsAddUpPerChannelAndClamp) {
  LightingState s = bare({0, 0, 1, 0});
  s.model.ambient = {0.2, 0.2, 0.2, 1};
  s.front.ambient = {0.5, 0.5, 0.5, 1};
  s.front.diffuse = {0.6, 0.3, 0.1, 0.5};
  s.front.specular = {0.2, 0.2, 0.2, 1};
  s.front.emission = {0.05, 0, 0, 1};
  s.front.shininess = 5;
  const glm::dvec4 c = evaluate(s, {{0, 0, -1}, {0, 0, 1}});
  EXPECT_NEAR(c.r, 0.05 + 0.1 + 0.6 + 0.2, 1e-12);
  EXPECT_NEAR(c.g, 0.1 + 0.3 + 0.2, 1e-12);
  EXPECT_NEAR(c.b, 0.1 + 0.1 + 0.2, 1e-12);
  EXPECT_EQ(c.a, 0.5);  // alpha is the diffuse material's
  s.lights[0].diffuse = glm::dvec4(3);
  EXPECT_EQ(evaluate(s, {{0, 0, -1}, {0, 0, 1}}).r, 1);  // clamped
}

TEST(LightingModel, AttenuationOnlyForPositionalLights) {
  LightingState s = bare({0, 0, 0, 1});  // at the eye, 2 units from the point
  s.lights[0].constant_attenuation = 0.5;
  s.lights[0].linear_attenuation = 0.25;
  s.lights[0].quadratic_attenuation = 0.125;
  const double attenuated = evaluate(s, {{0, 0, -2}, {0, 0, 1}}).r;
  EXPECT_NEAR(attenuated, 0.8 / (0.5 + 0.25 * 2 + 0.125 * 4), 1e-12);
  s.lights[0].position = {0, 0, 1, 0};
  EXPECT_NEAR(evaluate(s, {{0, 0, -2}, {0, 0, 1}}).r, 0.8, 1e-12);
}

TEST(LightingModel, SpotExponentCutoffAnd180) {
  LightingState s = bare({0, 0, 0, 1});
  s.lights[0].spot_direction = {0, 0, -1};
  s.lights[0].spot_exponent = 4;
  const auto at_angle = [&](double degrees) {
    const double a = degrees * std::numbers::pi / 180;
    const glm::dvec3 p(2 * std::tan(a), 0, -2);
    return evaluate(s, {p, safe_normalize(-p)}).r;  // the normal faces the light: n.l = 1
  };
  s.lights[0].spot_cutoff = 30;
  EXPECT_NEAR(at_angle(20), 0.8 * std::pow(std::cos(20 * std::numbers::pi / 180), 4), 1e-12);
  EXPECT_EQ(at_angle(31), 0);
  s.lights[0].spot_cutoff = 90;
  EXPECT_NEAR(at_angle(80), 0.8 * std::pow(std::cos(80 * std::numbers::pi / 180), 4), 1e-12);
  s.lights[0].spot_cutoff = 180;  // no spot: exponent ignored
  EXPECT_NEAR(at_angle(80), 0.8, 1e-12);
  s.lights[0].spot_cutoff = 0;  // only the axis itself
  EXPECT_NEAR(at_angle(0), 0.8, 1e-12);
  EXPECT_EQ(at_angle(0.01), 0);
}

// The lecture's I = I_a k_a + I_in (l_N . -l)^t (k_d (l.N) + k_s (r.a)^S) / (c + eps) is GL's
// equation with the Phong term, kc = eps, kl = 1, kq = 0, and c the distance to the light.
TEST(LightingModel, LectureFormIsGLsEquationWithPhongTermAndLinearAttenuation) {
  const double eps = 0.5;
  const glm::dvec3 light_position(0.7, 1.1, 0.4), eye(0, 0, 0);
  LightingState s;
  s.specular_term = SpecularTerm::phong;
  s.model.ambient = {0.3, 0.2, 0.1, 1};
  s.model.local_viewer = true;
  s.front = {{0.5, 0.6, 0.7, 1}, {0.7, 0.3, 0.2, 1}, {0.4, 0.4, 0.3, 1}, {0, 0, 0, 1}, 12};
  Light& l = s.lights[0];
  l.enabled = true;
  l.ambient = {0, 0, 0, 1};
  l.diffuse = l.specular = {0.9, 1.4, 2.0, 1};
  l.position = glm::dvec4(light_position, 1);
  l.spot_direction = {-0.4, -0.6, -1};
  l.spot_cutoff = 90;
  l.spot_exponent = 3;
  l.constant_attenuation = eps;
  l.linear_attenuation = 1;
  l.quadratic_attenuation = 0;
  const LectureMaterial m{{0.5, 0.6, 0.7}, {0.7, 0.3, 0.2}, {0.4, 0.4, 0.3}, 12};
  for (const glm::dvec2 xy : {glm::dvec2(0, 0), glm::dvec2(0.3, -0.2), glm::dvec2(-0.5, 0.4)}) {
    const glm::dvec3 p(xy, -2);
    const glm::dvec3 N = safe_normalize({xy.x, xy.y + 0.3, 1});
    LectureLight light;
    light.intensity = {0.9, 1.4, 2.0};
    light.l = safe_normalize(light_position - p);
    light.attenuated = true;
    light.c = glm::length(light_position - p);
    light.spot = true;
    light.l_N = safe_normalize(l.spot_direction);
    light.t = 3;
    const glm::dvec3 lecture = lecture_phong({0.3, 0.2, 0.1}, m, {light}, N, safe_normalize(eye - p), eps);
    const glm::dvec4 gl = evaluate(s, {p, N});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(std::min(lecture[c], 1.0), gl[c], 1e-12) << c;
  }
}

TEST(LightingModel, NormalTransformNormalizeAndRescale) {
  const glm::dmat4 m = glm::rotate(glm::scale(glm::dmat4(1), glm::dvec3(3)), 0.7, glm::dvec3(0, 1, 0));
  const glm::dvec3 n(0, 0, 1);
  EXPECT_NEAR(glm::length(eye_normal(m, n, NormalMode::as_given)), 1.0 / 3, 1e-12);
  EXPECT_NEAR(glm::length(eye_normal(m, n, NormalMode::rescale)), 1, 1e-12);
  EXPECT_NEAR(glm::length(eye_normal(m, 2.0 * n, NormalMode::rescale)), 2, 1e-12);  // rescale keeps length errors
  EXPECT_NEAR(glm::length(eye_normal(m, 2.0 * n, NormalMode::normalize)), 1, 1e-12);
  EXPECT_EQ(eye_normal(m, glm::dvec3(0), NormalMode::normalize), glm::dvec3(0));
  // A non-uniform scale: rescale cannot fix it, normalize can.
  const glm::dmat4 squash = glm::scale(glm::dmat4(1), glm::dvec3(1, 1, 4));
  EXPECT_GT(std::abs(glm::length(eye_normal(squash, safe_normalize({1, 0, 1}), NormalMode::rescale)) - 1), 0.1);
}

// Degenerate input: none of it may produce NaN or infinity.
TEST(LightingModel, DegenerateInputNeverGivesNaN) {
  LightingState s = bare({0, 0, 0, 1});
  s.front.specular = glm::dvec4(1);
  s.model.local_viewer = true;
  std::vector<LightingState> states;
  for (double shininess : {0.0, 128.0}) {
    for (double cutoff : {0.0, 90.0, 180.0}) {
      for (double kc : {0.0, 1.0}) {
        LightingState v = s;
        v.front.shininess = shininess;
        v.lights[0].spot_cutoff = cutoff;
        v.lights[0].spot_exponent = shininess;
        v.lights[0].constant_attenuation = kc;
        v.lights[0].linear_attenuation = 0;
        states.push_back(v);
      }
    }
  }
  const std::vector<SurfacePoint> points = {
      {{0, 0, 0}, {0, 0, 1}},               // at the eye and on the light
      {{0, 0, -1}, {0, 0, 0}},              // zero normal
      {{0, 0, -1}, {0, 0, 1e-30}},          // tiny normal
      {{0, 0, -1}, {1e30, 0, 1e30}},        // huge normal
      {{1e30, -1e30, -1e30}, {0, 0, 1}},    // huge coordinates (|p|^2 overflows float and double)
      {{1e-30, 1e-30, -1e-30}, {0, 0, 1}},  // tiny coordinates
      {{1e200, 0, -1e200}, {0, 1, 0}},
  };
  for (const LightingState& v : states) {
    for (const SurfacePoint& p : points) {
      EXPECT_TRUE(finite(evaluate(v, p))) << "shininess " << v.front.shininess << " cutoff " << v.lights[0].spot_cutoff;
    }
  }
}

TEST(LightingModel, ZeroToTheZeroIsOne) {
  LightingState s = bare({0, 0, 1, 0});
  s.front.diffuse = glm::dvec4(0, 0, 0, 1);
  s.front.specular = glm::dvec4(0.5);
  s.front.shininess = 0;
  // Light along +x, eye along +z: h = (1,0,1)/sqrt2; this normal has n.h = 0 and n.l > 0.
  s.lights[0].position = {1, 0, 0, 0};
  const glm::dvec3 n = safe_normalize({1, 0, -1});
  EXPECT_NEAR(evaluate(s, {{0, 0, -1}, n}).r, 0.5, 1e-12);
  // Spot exponent 0 at the cone's edge (cutoff 90, -l.s = 0): 0^0 = 1, full light.
  LightingState spot = bare({0, 0, 0, 1});
  spot.lights[0].spot_direction = {0, 0, -1};
  spot.lights[0].spot_cutoff = 90;
  const glm::dvec3 side(1, 0, 0);
  EXPECT_NEAR(evaluate(spot, {side, -side}).r, 0.8, 1e-12);
}

TEST(LightingModel, LightExactlyOnTheSurface) {
  LightingState s = bare({0.5, 0.5, -2, 1});
  s.lights[0].ambient = {0.5, 0.5, 0.5, 1};
  s.front.ambient = {0.2, 0.2, 0.2, 1};
  // kc = 1: l is the zero vector, so only the light's ambient term is left.
  EXPECT_NEAR(evaluate(s, {{0.5, 0.5, -2}, {0, 0, 1}}).r, 0.1, 1e-12);
  // kc = 0, kl = 1: the denominator is 0, the light saturates instead of giving inf * 0 = NaN.
  s.lights[0].constant_attenuation = 0;
  s.lights[0].linear_attenuation = 1;
  const glm::dvec4 c = evaluate(s, {{0.5, 0.5, -2}, {0, 0, 1}});
  EXPECT_TRUE(finite(c));
  EXPECT_EQ(c.r, 1);
}

TEST(LightingModel, HugeAndTinyScenesLookLikeTheUnitScene) {
  LightingState s = bare({0.3, 0.2, -1, 1});
  s.front.specular = glm::dvec4(1);
  s.front.shininess = 30;
  s.model.local_viewer = true;
  const SurfacePoint p{{0.1, -0.2, -2}, safe_normalize({0.2, 0.1, 1})};
  const glm::dvec4 unit = evaluate(s, p);
  for (double k : {1e25, 1e-25, 1e200, 1e-200}) {
    LightingState scaled = s;
    scaled.lights[0].position = glm::dvec4(glm::dvec3(s.lights[0].position) * k, 1);
    const glm::dvec4 c = evaluate(scaled, {p.position * k, p.normal});
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], unit[i], 1e-9) << k;
  }
}

// "Betrag des Winkels zwischen N und h ist nur halb so gross wie zwischen r und a": Blinn needs a
// higher exponent. For a headlight the angles are exactly 1:2, and cos(x)^S ~ exp(-S x^2 / 2)
// gives S' = 4S for small angles; the measured best S' approaches 4S as S grows
// (S = 4: 4.40 S, 8: 4.19 S, 16: 4.10 S, 32: 4.05 S) and leaves under 1% of the highlight.
TEST(LightingModel, BlinnMatchesPhongWithAboutFourTimesTheExponent) {
  for (double S : {8.0, 16.0, 32.0}) {
    const ExponentFit fit = fit_blinn_exponent(S, {0, 0, 1}, 200);
    const SpecularDifference same = phong_blinn_difference(S, S, {0, 0, 1}, 200);
    EXPECT_NEAR(fit.blinn_exponent / S, 4, 0.25) << S;
    EXPECT_LT(fit.error.rms, same.rms / 20) << S;
    EXPECT_LT(fit.error.max, 0.01) << S;
    EXPECT_GT(same.max, 0.45) << S;  // with the same exponent Blinn's highlight is far wider
  }
}

// With the light off the view axis the highlight's shape differs too (Blinn's is round about h,
// Phong's wider across the plane of l and a): the best factor drops below 4 (45 degrees: 3.78, 78 degrees: 3.17 at S =
// 16) and an error remains that no exponent removes (max 3.3% and 10% of the highlight).
TEST(LightingModel, BlinnLeavesAShapeErrorForObliqueLight) {
  const glm::dvec3 oblique = safe_normalize({1, 0, 1}), grazing = safe_normalize({1, 0, 0.2});
  const ExponentFit at45 = fit_blinn_exponent(16, oblique, 200);
  EXPECT_GT(at45.blinn_exponent / 16, 3.5);
  EXPECT_LT(at45.blinn_exponent / 16, 4);
  EXPECT_GT(at45.error.max, 0.02);
  EXPECT_LT(at45.error.rms, phong_blinn_difference(16, 16, oblique, 200).rms / 10);
  const ExponentFit at78 = fit_blinn_exponent(16, grazing, 200);
  EXPECT_GT(at78.blinn_exponent / 16, 3);
  EXPECT_LT(at78.blinn_exponent / 16, 3.5);
  EXPECT_GT(at78.error.max, 0.08);
}

}  // namespace
}  // namespace cglab::lighting
