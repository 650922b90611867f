#include "reference/lighting_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cglab::lighting {

namespace {

constexpr double kSmallestDenominator = 1e-30;  // attenuation of a light at zero distance with kc = 0

// x^e for x >= 0 with 0^0 = 1 (std::pow agrees; written out because it is the rule GL relies on).
double power(double x, double e) {
  x = std::max(x, 0.0);
  return e == 0 ? 1.0 : std::pow(x, e);
}

// |v| without overflow or underflow of the squares.
double safe_length(const glm::dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0 || !std::isfinite(m)) return m;
  return m * glm::length(v / m);
}

glm::dvec4 clamp01(const glm::dvec4& c) { return glm::clamp(c, glm::dvec4(0), glm::dvec4(1)); }

// The specular base: n.h (Blinn) or r.a (Phong), for unit l and e.
double specular_base(SpecularTerm term, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& e) {
  if (term == SpecularTerm::blinn) return glm::dot(n, safe_normalize(l + e));
  const glm::dvec3 r = 2.0 * glm::dot(l, n) * n - l;
  return glm::dot(r, e);
}

// l: the unit vector from V to a positional light (P/w - V), or a directional light's direction.
glm::dvec3 direction_to_light(const Light& light, const glm::dvec3& V) {
  if (light.position.w == 0) return safe_normalize(glm::dvec3(light.position));
  return safe_normalize(glm::dvec3(light.position) / light.position.w - V);
}

// cos 90 degrees is 0 exactly here (std::cos gives 6e-17): the hemisphere includes its rim.
double cos_cutoff(double degrees) { return degrees == 90 ? 0.0 : std::cos(degrees * std::numbers::pi / 180); }

}  // namespace

Light default_light(int index) {
  Light light;
  if (index == 0) {
    light.diffuse = glm::dvec4(1);
    light.specular = glm::dvec4(1);
  }
  return light;
}

glm::dvec3 safe_normalize(const glm::dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0 || !std::isfinite(m)) return glm::dvec3(0);
  const glm::dvec3 scaled = v / m;  // largest component is +-1: the squares cannot overflow
  return scaled / glm::length(scaled);
}

glm::dvec4 evaluate(const LightingState& state, const SurfacePoint& point) {
  const bool back = state.model.two_side && !point.front_facing;
  const Material& m = back ? state.back : state.front;
  const glm::dvec3 n = back ? -point.normal : point.normal;
  const glm::dvec3 V = point.position;
  const glm::dvec3 e = state.model.local_viewer ? safe_normalize(-V) : glm::dvec3(0, 0, 1);

  glm::dvec4 colour = m.emission + m.ambient * state.model.ambient;
  for (const Light& light : state.lights) {
    if (!light.enabled) continue;
    const glm::dvec3 l = direction_to_light(light, V);
    double attenuation = 1;
    if (light.position.w != 0) {
      const double d = safe_length(glm::dvec3(light.position) / light.position.w - V);
      const double denominator =
          light.constant_attenuation + light.linear_attenuation * d + light.quadratic_attenuation * d * d;
      attenuation = 1 / std::max(denominator, kSmallestDenominator);
    }
    double spot = 1;
    if (light.spot_cutoff != 180) {
      const double cos_angle = glm::dot(-l, safe_normalize(light.spot_direction));
      spot = cos_angle >= cos_cutoff(light.spot_cutoff) ? power(cos_angle, light.spot_exponent) : 0;
    }
    const double n_dot_l = glm::dot(n, l);
    glm::dvec4 term = m.ambient * light.ambient + std::max(n_dot_l, 0.0) * m.diffuse * light.diffuse;
    if (n_dot_l > 0) {
      term += power(specular_base(state.specular_term, n, l, e), m.shininess) * m.specular * light.specular;
    }
    colour += attenuation * spot * term;
  }
  colour.a = m.diffuse.a;
  return clamp01(colour);
}

double discontinuity_distance(const LightingState& state, const SurfacePoint& point) {
  const bool back = state.model.two_side && !point.front_facing;
  const glm::dvec3 n = back ? -point.normal : point.normal;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Light& light : state.lights) {
    if (!light.enabled) continue;
    const glm::dvec3 l = direction_to_light(light, point.position);
    nearest = std::min(nearest, std::abs(glm::dot(n, l)));
    if (light.spot_cutoff != 180) {
      const double cos_angle = glm::dot(-l, safe_normalize(light.spot_direction));
      const double angle = std::acos(std::clamp(cos_angle, -1.0, 1.0));
      nearest = std::min(nearest, std::abs(angle - light.spot_cutoff * std::numbers::pi / 180));
    }
  }
  return nearest;
}

glm::dvec3 eye_normal(const glm::dmat4& modelview, const glm::dvec3& object_normal, NormalMode mode) {
  // GL multiplies the normal as a row vector by the inverse: n' = n M^-1 = (M^-1)^T n.
  const glm::dmat3 inverse = glm::inverse(glm::dmat3(modelview));
  glm::dvec3 n = glm::transpose(inverse) * object_normal;
  switch (mode) {
    case NormalMode::as_given: break;
    case NormalMode::rescale: {
      // f = 1 / sqrt(m31^2 + m32^2 + m33^2), the third row of M^-1 (glm stores columns).
      const glm::dvec3 third_row(inverse[0][2], inverse[1][2], inverse[2][2]);
      n /= safe_length(third_row);
      break;
    }
    case NormalMode::normalize: n = safe_normalize(n); break;
  }
  return n;
}

glm::dvec3 lecture_phong(const glm::dvec3& I_a, const LectureMaterial& material,
                         const std::vector<LectureLight>& lights, const glm::dvec3& N, const glm::dvec3& a,
                         double epsilon) {
  glm::dvec3 I = I_a * material.k_a;
  for (const LectureLight& light : lights) {
    const double l_dot_N = glm::dot(light.l, N);
    glm::dvec3 reflected = material.k_d * std::max(l_dot_N, 0.0);
    if (l_dot_N > 0) {
      const glm::dvec3 r = 2.0 * l_dot_N * N - light.l;
      reflected += material.k_s * power(glm::dot(r, a), material.S);
    }
    glm::dvec3 incoming = light.intensity;
    if (light.spot) incoming *= power(glm::dot(light.l_N, -light.l), light.t);
    if (light.attenuated) incoming /= light.c + epsilon;
    I += incoming * reflected;
  }
  return I;
}

SpecularDifference phong_blinn_difference(double phong_exponent, double blinn_exponent,
                                          const glm::dvec3& light_direction, int samples_per_axis) {
  const glm::dvec3 l = safe_normalize(light_direction);
  const glm::dvec3 a(0, 0, 1);
  SpecularDifference difference;
  double sum_squares = 0;
  long count = 0;
  for (int j = 0; j < samples_per_axis; ++j) {
    for (int i = 0; i < samples_per_axis; ++i) {
      // Pixel centres of the sphere's disc, as an orthographic image of a unit sphere shows it.
      const double x = -1 + (i + 0.5) * 2 / samples_per_axis;
      const double y = -1 + (j + 0.5) * 2 / samples_per_axis;
      const double z2 = 1 - x * x - y * y;
      if (z2 <= 0) continue;
      const glm::dvec3 N(x, y, std::sqrt(z2));
      double phong = 0, blinn = 0;
      if (glm::dot(N, l) > 0) {
        phong = power(specular_base(SpecularTerm::phong, N, l, a), phong_exponent);
        blinn = power(specular_base(SpecularTerm::blinn, N, l, a), blinn_exponent);
      }
      const double error = std::abs(phong - blinn);
      difference.max = std::max(difference.max, error);
      sum_squares += error * error;
      ++count;
    }
  }
  difference.rms = count ? std::sqrt(sum_squares / double(count)) : 0;
  return difference;
}

ExponentFit fit_blinn_exponent(double phong_exponent, const glm::dvec3& light_direction, int samples_per_axis) {
  // The RMS error is unimodal in log(S'): a golden-section search over S' in [S/2, 16 S].
  const auto rms_at = [&](double log_exponent) {
    return phong_blinn_difference(phong_exponent, std::exp(log_exponent), light_direction, samples_per_axis).rms;
  };
  const double golden = (std::sqrt(5.0) - 1) / 2;
  const double base = std::log(std::max(phong_exponent, 1e-3));
  double lo = base - std::log(2.0), hi = base + std::log(16.0);
  double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
  double f1 = rms_at(x1), f2 = rms_at(x2);
  for (int iteration = 0; iteration < 60; ++iteration) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - golden * (hi - lo);
      f1 = rms_at(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + golden * (hi - lo);
      f2 = rms_at(x2);
    }
  }
  ExponentFit fit;
  fit.blinn_exponent = std::exp((lo + hi) / 2);
  fit.error = phong_blinn_difference(phong_exponent, fit.blinn_exponent, light_direction, samples_per_axis);
  return fit;
}

}  // namespace cglab::lighting
