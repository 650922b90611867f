#include "color/optics_diagrams.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "color/color_models.h"

namespace cglab::optics {

std::string degrees_text(double d) { return color::format_decimal(d, 1) + "°"; }
std::string number_text(double v, int decimals) { return color::format_decimal(v, decimals); }

float shown(double share) { return float(color::linear_to_srgb(std::clamp(share, 0.0, 1.0))); }

Vec2 Diagram::point(double angle, int sign, int up, double length) const {
  const double a = angle * std::numbers::pi / 180;
  return {hit().x + sign * length * std::sin(a), hit().y + up * length * std::cos(a)};
}

std::vector<Vec2> Diagram::arc(double a, int sign, int up, double radius) const {
  std::vector<Vec2> points;
  for (int i = 0; i <= 24; ++i) points.push_back(point(a * i / 24, sign, up, radius));
  return points;
}

std::array<Vec2, 3> arrow_head(Vec2 a, Vec2 b, double head) {
  const double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
  const double ux = dx / l, uy = dy / l;
  const Vec2 tip{a.x + dx * 0.55, a.y + dy * 0.55};
  return {Vec2{tip.x + ux * head, tip.y + uy * head}, Vec2{tip.x - uy * head * 0.6, tip.y + ux * head * 0.6},
          Vec2{tip.x + uy * head * 0.6, tip.y - ux * head * 0.6}};
}

Rays rays_of(const ParamValues& p) {
  const double alpha = p.num("alpha");
  if (p.text("view") == "reflection") return {alpha, std::nullopt, 1, 0};
  const double n1 = p.num("n1"), n2 = p.num("n2");
  const Fresnel f = fresnel(n1, n2, alpha);
  return {alpha, refraction_angle(n1, n2, alpha), f.r(), f.t()};
}

SurfaceText surface_text(const ParamValues& p, const Rays& rays) {
  SurfaceText text;
  if (p.text("view") == "reflection") {
    text.lines = {"ideal reflection: α = β = " + degrees_text(rays.alpha), "all incident light is reflected"};
    return text;
  }
  const double n1 = p.num("n1"), n2 = p.num("n2");
  text.lines.push_back("n1 = " + number_text(n1) + " above, n2 = " + number_text(n2) + " below");
  text.lines.push_back("α = β = " + degrees_text(rays.alpha) +
                       (rays.gamma ? ", γ = " + degrees_text(*rays.gamma) : ", no γ: total reflection"));
  if (rays.gamma && *rays.gamma > 0) {
    text.lines.push_back("sin α / sin γ = " + number_text(sin_deg(rays.alpha) / sin_deg(*rays.gamma)) + " = n2/n1");
  }
  if (auto c = critical_angle(n1, n2)) text.lines.push_back("critical angle " + degrees_text(*c));
  text.reflected = "reflected R = " + number_text(100 * rays.reflected_share, 1) + "%";
  if (rays.gamma) text.refracted = "refracted T = " + number_text(100 * rays.refracted_share, 1) + "%";
  return text;
}

std::vector<Vec2> prism_corners(int width, int height, double apex) {
  const double side = std::min(width, height) * 0.5;
  const double half_base = side * std::sin(apex / 2 * std::numbers::pi / 180),
               h = side * std::cos(apex / 2 * std::numbers::pi / 180);
  const double cx = width / 2.0, base = height / 2.0 - h / 2;
  return {{cx - half_base, base}, {cx + half_base, base}, {cx, base + h}};
}

double distance_to_edge(Vec2 from, Vec2 direction, int width, int height) {
  double t = 1e9;
  const double lo = 1.5, hi_x = width - 1.5, hi_y = height - 1.5;
  if (direction.x > 0) t = std::min(t, (hi_x - from.x) / direction.x);
  if (direction.x < 0) t = std::min(t, (lo - from.x) / direction.x);
  if (direction.y > 0) t = std::min(t, (hi_y - from.y) / direction.y);
  if (direction.y < 0) t = std::min(t, (lo - from.y) / direction.y);
  return std::max(0.0, t);
}

PrismRay prism_ray(const std::vector<Vec2>& c, double alpha, double length) {
  const Vec2 a = c[2], b = c[0];  // the left face, from the apex down
  const Vec2 mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
  const double face = std::atan2(b.y - a.y, b.x - a.x);
  const double inward = face + std::numbers::pi / 2;  // counter-clockwise corners: inside is left of the edge
  const double heading = inward + alpha * std::numbers::pi / 180;  // from below the normal, heading up-right
  const Vec2 d{std::cos(heading), std::sin(heading)};
  return {{mid.x - length * d.x, mid.y - length * d.y}, d};
}

std::vector<RayPath> dispersion_paths(const ParamValues& p, int width, int height) {
  const std::vector<Vec2> corners = prism_corners(width, height, p.num("apex"));
  const PrismRay towards = prism_ray(corners, p.num("alpha"), 0);
  const double before =
      std::min(std::min(width, height) * 0.4,
               distance_to_edge(towards.start, {-towards.direction.x, -towards.direction.y}, width, height));
  const PrismRay r = prism_ray(corners, p.num("alpha"), before);
  std::vector<RayPath> paths;
  for (const char* n : {"n_red", "n_green", "n_blue"}) {
    paths.push_back(trace_through_polygon(corners, p.num("n1"), p.num(n), r.start, r.direction));
  }
  return paths;
}

std::vector<Vec2> drawn_path(const RayPath& path, int width, int height) {
  std::vector<Vec2> points = path.points;
  const Vec2 last = points.back();
  const double after = distance_to_edge(last, path.exit_direction, width, height);
  points.push_back({last.x + after * path.exit_direction.x, last.y + after * path.exit_direction.y});
  return points;
}

std::vector<std::string> dispersion_lines(const ParamValues& p, int width, int height) {
  const auto paths = dispersion_paths(p, width, height);
  const PrismRay r = prism_ray(prism_corners(width, height, p.num("apex")), p.num("alpha"), 1);
  std::vector<std::string> lines;
  for (int c = 0; c < 3; ++c) {
    const std::string name = kChannelNames[c];
    const std::string deviation =
        paths[c].internal_reflections > 0
            ? "totally reflected inside"
            : "deviation " + degrees_text(-angle_between(r.direction, paths[c].exit_direction));
    lines.push_back("n_" + name + " = " + number_text(p.num("n_" + name)) + ": " + deviation);
  }
  return lines;
}

FresnelCurves fresnel_curves(double n1, double n2) {
  FresnelCurves c;
  for (int i = 0; i <= 360; ++i) {
    const double a = i * 0.25;
    const Fresnel f = fresnel(n1, n2, a);
    c.s.push_back({a, f.rs});
    c.p.push_back({a, f.rp});
    c.mean.push_back({a, f.r()});
    c.schlick.push_back({a, schlick(n1, n2, a)});
  }
  return c;
}

std::vector<PlotMark> fresnel_marks(double n1, double n2, double alpha) {
  std::vector<PlotMark> marks;
  const double brewster = brewster_angle(n1, n2);
  if (n1 != n2)
    marks.push_back(
        {{brewster, 0}, {brewster, 0.12}, "Brewster " + degrees_text(brewster), kRpColour, 7, brewster > 60});
  if (auto critical = critical_angle(n1, n2)) {
    marks.push_back({{*critical, 1}, {*critical, 0.93}, "critical " + degrees_text(*critical), kMeanColour, 7, false});
  }
  const double r = fresnel(n1, n2, alpha).r();
  marks.push_back({{alpha, r},
                   {alpha, std::min(0.9, r + 0.25)},
                   "R(" + degrees_text(alpha) + ") = " + number_text(r),
                   {1, 1, 0.3f},
                   8,
                   alpha > 45});
  return marks;
}

std::vector<std::pair<std::string, double>> optics_metrics(const ParamValues& p, int width, int height) {
  std::vector<std::pair<std::string, double>> m;
  if (p.text("view") == "dispersion") {
    const auto paths = dispersion_paths(p, width, height);
    const PrismRay r = prism_ray(prism_corners(width, height, p.num("apex")), p.num("alpha"), 1);
    for (int c = 0; c < 3; ++c) {
      // The deviation of a ray that leaves through the second face; -1 where it is totally reflected.
      m.emplace_back(std::string("deviation_") + kChannelNames[c],
                     paths[c].internal_reflections == 0 && paths[c].left_polygon
                         ? -angle_between(r.direction, paths[c].exit_direction)
                         : -1);
      m.emplace_back(std::string("internal_reflections_") + kChannelNames[c], paths[c].internal_reflections);
    }
    if (m[0].second >= 0 && m[4].second >= 0) m.emplace_back("spread_blue_minus_red", m[4].second - m[0].second);
    return m;
  }
  const Rays rays = rays_of(p);
  m = {{"alpha", rays.alpha}, {"beta", rays.alpha}};
  if (rays.gamma) m.emplace_back("gamma", *rays.gamma);
  if (p.text("view") != "reflection") {
    const double n1 = p.num("n1"), n2 = p.num("n2");
    const Fresnel fr = fresnel(n1, n2, rays.alpha);
    if (auto c = critical_angle(n1, n2)) m.emplace_back("critical_angle", *c);
    m.emplace_back("brewster_angle", brewster_angle(n1, n2));
    m.emplace_back("R_s", fr.rs);
    m.emplace_back("R_p", fr.rp);
    m.emplace_back("R", fr.r());
    m.emplace_back("T", fr.t());
    m.emplace_back("R_normal_incidence", normal_reflectance(n1, n2));
    m.emplace_back("R_schlick", schlick(n1, n2, rays.alpha));
    const LargestError e = schlick_largest_error(n1, n2);
    m.emplace_back("schlick_largest_error", e.error);
    m.emplace_back("schlick_largest_error_at", e.alpha);
    for (double a : {0.0, 30.0, 45.0, 60.0, 80.0, 89.0, 90.0}) {
      m.emplace_back("R_at_" + color::format_decimal(a, 0), fresnel(n1, n2, a).r());
    }
  }
  return m;
}

}  // namespace cglab::optics
