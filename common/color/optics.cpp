#include "color/optics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cglab::optics {

namespace {

constexpr double kRadiansPerDegree = std::numbers::pi / 180;
double degrees(double radians) { return radians / kRadiansPerDegree; }

Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
Vec2 normalised(Vec2 a) { return (1 / std::hypot(a.x, a.y)) * a; }

}  // namespace

// Below 45° the angle itself, above it the complement: 90° - α is exact there, so 90° gives
// cos = 0 and sin = 1 exactly (π/2 in radians is not exact).
double sin_deg(double d) { return d <= 45 ? std::sin(d * kRadiansPerDegree) : std::cos((90 - d) * kRadiansPerDegree); }
double cos_deg(double d) { return d <= 45 ? std::cos(d * kRadiansPerDegree) : std::sin((90 - d) * kRadiansPerDegree); }

std::optional<double> refraction_angle(double n1, double n2, double alpha) {
  const double s = n1 / n2 * sin_deg(alpha);
  if (s > 1) return std::nullopt;
  return degrees(std::asin(s));
}

std::optional<double> critical_angle(double n1, double n2) {
  if (n1 <= n2) return std::nullopt;
  return degrees(std::asin(n2 / n1));
}

double brewster_angle(double n1, double n2) { return degrees(std::atan2(n2, n1)); }

Fresnel fresnel(double n1, double n2, double alpha) {
  if (n1 == n2) return {0, 0, 1, 1};
  const double cos_a = cos_deg(alpha), sin_a = sin_deg(alpha);
  const double below = n2 - n1 * sin_a;  // n2 cos γ = sqrt(below · (n2 + n1 sin α))
  if (below <= 0) return {1, 1, 0, 0};   // at or beyond the critical angle
  const double n2_cos_g = std::sqrt(below * (n2 + n1 * sin_a));
  const double n1_cos_g = n1 / n2 * n2_cos_g;
  const double n1_cos_a = n1 * cos_a, n2_cos_a = n2 * cos_a;
  const double s_sum = n1_cos_a + n2_cos_g, p_sum = n2_cos_a + n1_cos_g;
  const double rs = (n1_cos_a - n2_cos_g) / s_sum, rp = (n2_cos_a - n1_cos_g) / p_sum;
  // 4xy/(x+y)² <= 1 holds exactly, but rounding can exceed it by an ulp where x = y (Brewster's angle).
  const double ts = std::min(1.0, 4 * n1_cos_a * n2_cos_g / (s_sum * s_sum));
  const double tp = std::min(1.0, 4 * n2_cos_a * n1_cos_g / (p_sum * p_sum));
  return {rs * rs, rp * rp, ts, tp};
}

double normal_reflectance(double n1, double n2) {
  const double r = (n1 - n2) / (n1 + n2);
  return r * r;
}

double lecture_fresnel_form(double n1, double n2, double alpha) {
  const auto gamma = refraction_angle(n1, n2, alpha);
  if (!gamma) return std::numeric_limits<double>::quiet_NaN();
  const double minus = (*gamma - alpha) * kRadiansPerDegree, plus = (*gamma + alpha) * kRadiansPerDegree;
  const double s = std::sin(minus) / std::sin(plus), t = std::tan(minus) / std::tan(plus);
  return (s * s + t * t) / 2;
}

double schlick(double n1, double n2, double alpha) {
  double cos_theta = cos_deg(alpha);
  if (n1 > n2) {
    const auto gamma = refraction_angle(n1, n2, alpha);
    if (!gamma) return 1;
    cos_theta = cos_deg(*gamma);
  }
  const double r0 = normal_reflectance(n1, n2);
  return r0 + (1 - r0) * std::pow(1 - cos_theta, 5);
}

LargestError schlick_largest_error(double n1, double n2, int samples) {
  auto error = [&](double a) { return std::fabs(schlick(n1, n2, a) - fresnel(n1, n2, a).r()); };
  const double step = 90.0 / (samples - 1);
  LargestError best{-1, 0};
  int best_i = 0;
  for (int i = 0; i < samples; ++i) {
    const double e = error(i * step);
    if (e > best.error) best = {e, i * step}, best_i = i;
  }
  // Golden-section search for the maximum between the neighbours of the largest sample.
  double lo = std::max(0, best_i - 1) * step, hi = std::min(samples - 1, best_i + 1) * step;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 80 && hi - lo > 1e-12; ++k) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (error(a) > error(b)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  const double mid = (lo + hi) / 2;
  if (error(mid) > best.error) best = {error(mid), mid};
  return best;
}

Bend refract_or_reflect(Vec2 d, Vec2 normal, double n1, double n2) {
  const double cos_a = -dot(d, normal);   // the normal points back against the ray
  const Vec2 along = d + cos_a * normal;  // the direction's part along the surface
  const double alpha = degrees(std::atan2(std::hypot(along.x, along.y), cos_a));
  const auto gamma = refraction_angle(n1, n2, alpha);
  if (!gamma) return {d + 2 * cos_a * normal, false};  // β = α
  const double length = std::hypot(along.x, along.y);
  const Vec2 tangent = length > 0 ? (1 / length) * along : Vec2{0, 0};
  return {sin_deg(*gamma) * tangent - cos_deg(*gamma) * normal, true};
}

RayPath trace_through_polygon(const std::vector<Vec2>& corners, double n_outside, double n_inside, Vec2 start,
                              Vec2 direction, int max_bends) {
  RayPath path{{start}, normalised(direction), false, 0};
  bool inside = false;
  int last_face = -1;
  for (int bend = 0; bend < max_bends; ++bend) {
    // The nearest face the ray meets ahead (not the one it just left).
    double nearest = std::numeric_limits<double>::infinity();
    int face = -1;
    const Vec2 from = path.points.back();
    for (int i = 0; i < int(corners.size()); ++i) {
      if (i == last_face) continue;
      const Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
      const Vec2 edge = b - a;
      const double denom = cross(path.exit_direction, edge);
      if (denom == 0) continue;
      const double t = cross(a - from, edge) / denom, u = cross(a - from, path.exit_direction) / denom;
      if (t > 1e-12 && u >= 0 && u <= 1 && t < nearest) nearest = t, face = i;
    }
    if (face < 0) break;
    const Vec2 a = corners[face], b = corners[(face + 1) % corners.size()];
    const Vec2 outward = normalised({b.y - a.y, a.x - b.x});  // counter-clockwise corners: right of the edge
    path.points.push_back(from + nearest * path.exit_direction);
    const Bend bent = inside ? refract_or_reflect(path.exit_direction, -1 * outward, n_inside, n_outside)
                             : refract_or_reflect(path.exit_direction, outward, n_outside, n_inside);
    path.exit_direction = bent.direction;
    if (bent.refracted) {
      inside = !inside;
    } else {
      ++path.internal_reflections;
    }
    path.left_polygon = !inside;
    last_face = face;
    if (!inside) break;
  }
  return path;
}

double angle_between(Vec2 from, Vec2 to) { return degrees(std::atan2(cross(from, to), dot(from, to))); }

}  // namespace cglab::optics
