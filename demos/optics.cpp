// optics — lecture 7.1 "Reflexionsgesetz", "Brechungsgesetz", "Fresnel-Effekt": ray diagrams of
// geometric optics, every angle and brightness from color/optics.h.
//
// view=reflection: an ideal mirror, the angle of incidence α equals the angle of reflection β.
// view=refraction: from index n1 into n2 the ray bends by sin α / sin γ = n2/n1, and part of it is
// reflected even at an ideally smooth surface (the Fresnel effect): the reflected and refracted rays
// are drawn as bright as the share R and T = 1 − R they carry (as light: sRGB-encoded), so the
// reflection brightens as the incidence flattens. Beyond the critical angle (n1 > n2) all light is
// reflected (total internal reflection). view=dispersion: a prism with one refractive index per
// colour channel, the lecture's threefold cost: three rays traced, drawn additively, so the white
// ray (red + green + blue on one line) fans out into its colours. view=fresnel_plot: R(α) for s-
// and p-polarised light and their mean (the unpolarised reflectance), with Schlick's approximation,
// Brewster's angle (R_p = 0) and, from the denser medium, the critical angle.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/demo.h"
#include "color/color_models.h"
#include "color/optics.h"
#include "toolkit/plot.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

namespace optics = cglab::optics;
using cglab::text::Align;
using optics::Vec2;

int text_pixels(int height) { return std::clamp(height / 22, 10, 28); }
std::string degrees_text(double d) { return cglab::color::format_decimal(d, 1) + "°"; }
std::string number_text(double v, int decimals = 3) { return cglab::color::format_decimal(v, decimals); }

// A share of light as the grey a monitor shows at that luminance.
float shown(double share) { return float(cglab::color::linear_to_srgb(std::clamp(share, 0.0, 1.0))); }

// The ray diagram: the surface through the centre, the normal up; a direction at angle a from the
// normal, on the side `sign` (-1 left, +1 right) and up (+1) or down (-1).
struct Diagram {
  int width, height;
  Vec2 hit() const { return {width / 2.0, height / 2.0}; }
  double ray_length() const { return std::min(width, height) * 0.42; }
  Vec2 point(double angle, int sign, int up, double length) const {
    const double a = angle * std::numbers::pi / 180;
    return {hit().x + sign * length * std::sin(a), hit().y + up * length * std::cos(a)};
  }
};

// What the diagram shows: the same numbers as the metrics.
struct Rays {
  double alpha;
  std::optional<double> gamma;  // none: total internal reflection
  double reflected_share;       // R (1 for the mirror)
  double refracted_share;       // T
};

Rays rays_of(const cglab::ParamValues& p) {
  const double alpha = p.num("alpha");
  if (p.text("view") == "reflection") return {alpha, std::nullopt, 1, 0};
  const double n1 = p.num("n1"), n2 = p.num("n2");
  const optics::Fresnel f = optics::fresnel(n1, n2, alpha);
  return {alpha, optics::refraction_angle(n1, n2, alpha), f.r(), f.t()};
}

void line(Vec2 a, Vec2 b) {
  glBegin(GL_LINES);
  glVertex2d(a.x, a.y);
  glVertex2d(b.x, b.y);
  glEnd();
}

// A ray from a to b with an arrowhead halfway, pointing along the light.
void ray(Vec2 a, Vec2 b, float grey, double head) {
  glColor3f(grey, grey, grey);
  line(a, b);
  const double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
  const double ux = dx / l, uy = dy / l;
  const Vec2 tip{a.x + dx * 0.55, a.y + dy * 0.55};
  glBegin(GL_TRIANGLES);
  glVertex2d(tip.x + ux * head, tip.y + uy * head);
  glVertex2d(tip.x - uy * head * 0.6, tip.y + ux * head * 0.6);
  glVertex2d(tip.x + uy * head * 0.6, tip.y - ux * head * 0.6);
  glEnd();
}

// An arc around the hit point from the normal (up or down) to angle a, on side `sign`.
void arc(const Diagram& d, double a, int sign, int up, double radius) {
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 24; ++i) {
    const Vec2 q = d.point(a * i / 24, sign, up, radius);
    glVertex2d(q.x, q.y);
  }
  glEnd();
}

void arc_label(const Diagram& d, const std::string& name, double a, int sign, int up, double radius, int t) {
  const Vec2 q = d.point(a / 2, sign, up, radius + t);
  cglab::text::draw(name, int(std::lround(q.x)), int(std::lround(q.y - t / 3.0)),
                    {.pixels = t, .align = Align::centre});
}

// The prism of the dispersion view: equilateral-ish with the apex up, centred.
std::vector<Vec2> prism_corners(int width, int height, double apex) {
  const double side = std::min(width, height) * 0.5;
  const double half_base = side * std::sin(apex / 2 * std::numbers::pi / 180),
               h = side * std::cos(apex / 2 * std::numbers::pi / 180);
  const double cx = width / 2.0, base = height / 2.0 - h / 2;
  return {{cx - half_base, base}, {cx + half_base, base}, {cx, base + h}};
}

// How far a ray from `from` (inside the frame) runs in `direction` before it comes within 1.5
// pixels of the frame's edge. Rays end there instead of being clipped by GL: where a line crosses
// the edge, the backends' clipping can differ in the last pixel.
double distance_to_edge(Vec2 from, Vec2 direction, int width, int height) {
  double t = 1e9;
  const double lo = 1.5, hi_x = width - 1.5, hi_y = height - 1.5;
  if (direction.x > 0) t = std::min(t, (hi_x - from.x) / direction.x);
  if (direction.x < 0) t = std::min(t, (lo - from.x) / direction.x);
  if (direction.y > 0) t = std::min(t, (hi_y - from.y) / direction.y);
  if (direction.y < 0) t = std::min(t, (lo - from.y) / direction.y);
  return std::max(0.0, t);
}

// The ray of the dispersion view enters the left face at its midpoint with incidence `alpha`.
struct PrismRay {
  Vec2 start, direction;
};
PrismRay prism_ray(const std::vector<Vec2>& c, double alpha, double length) {
  const Vec2 a = c[2], b = c[0];  // the left face, from the apex down
  const Vec2 mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
  const double face = std::atan2(b.y - a.y, b.x - a.x);
  const double inward = face + std::numbers::pi / 2;  // counter-clockwise corners: inside is left of the edge
  const double heading = inward + alpha * std::numbers::pi / 180;  // from below the normal, heading up-right
  const Vec2 d{std::cos(heading), std::sin(heading)};
  return {{mid.x - length * d.x, mid.y - length * d.y}, d};
}

const char* kChannelNames[3] = {"red", "green", "blue"};

// The Fresnel plot: α 0..90° across, R 0..1 up, under a title line.
cglab::plot::Plot fresnel_plot(int width, int height) {
  const int t = text_pixels(height);
  return cglab::plot::Plot(
      {t / 2, t / 2, width - t, height - 2 * t},
      {.title = "angle of incidence α (°)", .min = 0, .max = 90, .ticks = {0, 15, 30, 45, 60, 75, 90}},
      {.title = "reflectance R", .min = 0, .max = 1}, std::max(9, t - 1));
}

// The curves of the plot, sampled every quarter degree.
struct FresnelCurves {
  std::vector<glm::dvec2> s, p, mean, schlick;
};
FresnelCurves fresnel_curves(double n1, double n2) {
  FresnelCurves c;
  for (int i = 0; i <= 360; ++i) {
    const double a = i * 0.25;
    const optics::Fresnel f = optics::fresnel(n1, n2, a);
    c.s.push_back({a, f.rs});
    c.p.push_back({a, f.rp});
    c.mean.push_back({a, f.r()});
    c.schlick.push_back({a, optics::schlick(n1, n2, a)});
  }
  return c;
}

// The colours of the plot's lines.
constexpr glm::vec3 kRsColour{1.0f, 0.6f, 0.2f}, kRpColour{0.3f, 0.8f, 1.0f}, kMeanColour{1, 1, 1},
    kSchlickColour{0.9f, 0.3f, 0.8f};

std::vector<optics::RayPath> dispersion_paths(const cglab::ParamValues& p, int width, int height) {
  const std::vector<Vec2> corners = prism_corners(width, height, p.num("apex"));
  const PrismRay towards = prism_ray(corners, p.num("alpha"), 0);
  const double before =
      std::min(std::min(width, height) * 0.4,
               distance_to_edge(towards.start, {-towards.direction.x, -towards.direction.y}, width, height));
  const PrismRay r = prism_ray(corners, p.num("alpha"), before);
  std::vector<optics::RayPath> paths;
  for (const char* n : {"n_red", "n_green", "n_blue"}) {
    paths.push_back(optics::trace_through_polygon(corners, p.num("n1"), p.num(n), r.start, r.direction));
  }
  return paths;
}

class Optics final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "optics",
        .section = "7.1 Reflexionsgesetz, Brechungsgesetz, Fresnel-Effekt, Dispersion",
        .summary =
            "ray diagrams: reflection α = β, refraction sin α / sin γ = n2/n1 with Fresnel shares, total "
            "internal reflection, dispersion in a prism",
        .variants = {{"reflection", "an ideal mirror: the angle of incidence α equals the angle of reflection β", {}},
                     {"refraction",
                      "air (n1 = 1) into glass (n2 = 1.5) at α = 40°: the ray bends towards the normal, "
                      "and 4.6% of the light is reflected",
                      {{"view", "refraction"}}},
                     {"refraction_flat",
                      "the same surface at α = 80°: the Fresnel effect, 39% of the light is reflected",
                      {{"view", "refraction"}, {"alpha", "80"}}},
                     {"total_internal_reflection",
                      "from glass (1.5) into air (1) at α = 50°, beyond the critical angle "
                      "41.8°: no refracted ray, all light reflected",
                      {{"view", "refraction"}, {"n1", "1.5"}, {"n2", "1"}, {"alpha", "50"}}},
                     {"below_critical_angle",
                      "glass into air at α = 41.5°, just below the critical angle: the refracted "
                      "ray leaves close to the surface (γ = 83.7°) and most light is reflected",
                      {{"view", "refraction"}, {"n1", "1.5"}, {"n2", "1"}, {"alpha", "41.5"}}},
                     {"dispersion",
                      "a prism with one index per colour channel (1.76, 1.79, 1.83) at α = 70°: the white ray "
                      "fans out, blue bent most",
                      {{"view", "dispersion"}, {"alpha", "70"}}},
                     {"fresnel_air_to_glass",
                      "R(α) from air (1) into glass (1.5): 4% at normal incidence, R_p = 0 at Brewster's "
                      "angle 56.3°, everything at grazing incidence",
                      {{"view", "fresnel_plot"}, {"alpha", "60"}}},
                     {"fresnel_glass_to_air",
                      "R(α) from glass (1.5) into air (1): total internal reflection from the critical "
                      "angle 41.8° on; Schlick (with γ) is worst just below it",
                      {{"view", "fresnel_plot"}, {"n1", "1.5"}, {"n2", "1"}, {"alpha", "30"}}},
                     {"dispersion_total_reflection",
                      "the same prism at α = 50°: green and blue meet the second face beyond "
                      "their critical angle and are reflected to the base, red still leaves",
                      {{"view", "dispersion"}, {"alpha", "50"}}}},
        .params = {ParamSpec::choice("view", "reflection",
                                     {{"reflection", 0}, {"refraction", 1}, {"dispersion", 2}, {"fresnel_plot", 3}},
                                     "the mirror, refraction at a flat surface, a prism, or the plot of R(α)"),
                   ParamSpec::number("alpha", 40, 0, 90, "angle of incidence α from the normal, degrees"),
                   ParamSpec::number("n1", 1, 1, 3, "refractive index where the light comes from"),
                   ParamSpec::number("n2", 1.5, 1, 3, "refractive index of the other medium"),
                   ParamSpec::number("n_red", 1.76, 1, 3, "dispersion: the prism's index for red"),
                   ParamSpec::number("n_green", 1.79, 1, 3, "dispersion: the prism's index for green"),
                   ParamSpec::number("n_blue", 1.83, 1, 3, "dispersion: the prism's index for blue"),
                   ParamSpec::number("apex", 60, 20, 80, "dispersion: the prism's apex angle, degrees"),
                   ParamSpec::toggle("labels", true, "angle names, values and media")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {}; }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    glClearColor(0.08f, 0.08f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    cglab::use_pixel_ortho(f.width, f.height);
    glLineWidth(float(std::max(2, f.height / 128)));
    if (p.text("view") == "dispersion") {
      draw_dispersion(f);
    } else if (p.text("view") == "fresnel_plot") {
      draw_fresnel_plot(f);
    } else {
      draw_surface(f);
    }
    glLineWidth(1);
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    if (p.text("view") == "dispersion") {
      cglab::Metrics m;
      const auto paths = dispersion_paths(p, f.width, f.height);
      const PrismRay r = prism_ray(prism_corners(f.width, f.height, p.num("apex")), p.num("alpha"), 1);
      for (int c = 0; c < 3; ++c) {
        // The deviation of a ray that leaves through the second face; -1 where it is totally reflected.
        m.emplace_back(std::string("deviation_") + kChannelNames[c],
                       paths[c].internal_reflections == 0 && paths[c].left_polygon
                           ? -optics::angle_between(r.direction, paths[c].exit_direction)
                           : -1);
        m.emplace_back(std::string("internal_reflections_") + kChannelNames[c], paths[c].internal_reflections);
      }
      if (m[0].second >= 0 && m[4].second >= 0) m.emplace_back("spread_blue_minus_red", m[4].second - m[0].second);
      return m;
    }
    const Rays rays = rays_of(p);
    cglab::Metrics m = {{"alpha", rays.alpha}, {"beta", rays.alpha}};
    if (rays.gamma) m.emplace_back("gamma", *rays.gamma);
    if (p.text("view") != "reflection") {
      const double n1 = p.num("n1"), n2 = p.num("n2");
      const optics::Fresnel fr = optics::fresnel(n1, n2, rays.alpha);
      if (auto c = optics::critical_angle(n1, n2)) m.emplace_back("critical_angle", *c);
      m.emplace_back("brewster_angle", optics::brewster_angle(n1, n2));
      m.emplace_back("R_s", fr.rs);
      m.emplace_back("R_p", fr.rp);
      m.emplace_back("R", fr.r());
      m.emplace_back("T", fr.t());
      m.emplace_back("R_normal_incidence", optics::normal_reflectance(n1, n2));
      m.emplace_back("R_schlick", optics::schlick(n1, n2, rays.alpha));
      const optics::LargestError e = optics::schlick_largest_error(n1, n2);
      m.emplace_back("schlick_largest_error", e.error);
      m.emplace_back("schlick_largest_error_at", e.alpha);
      for (double a : {0.0, 30.0, 45.0, 60.0, 80.0, 89.0, 90.0}) {
        m.emplace_back("R_at_" + cglab::color::format_decimal(a, 0), optics::fresnel(n1, n2, a).r());
      }
    }
    return m;
  }

 private:
  void draw_surface(const cglab::Frame& f) {
    const cglab::ParamValues& p = f.params;
    const Diagram d{f.width, f.height};
    const Rays rays = rays_of(p);
    const bool mirror = p.text("view") == "reflection";
    const int t = text_pixels(f.height);
    const double length = d.ray_length();

    // The lower medium, denser looking the larger its index; the mirror a light grey block.
    const float shade = mirror ? 0.45f : float(0.12 + 0.12 * (p.num("n2") - 1));
    glColor3f(shade * 0.8f, shade * 0.9f, shade * 1.2f);
    glRecti(0, 0, f.width, f.height / 2);
    const float upper = float(0.12 * (p.num("n1") - 1));
    glColor3f(0.08f + upper * 0.8f, 0.08f + upper * 0.9f, 0.12f + upper * 1.2f);
    glRecti(0, f.height / 2, f.width, f.height);
    glColor3f(0.85f, 0.85f, 0.85f);
    line({0, d.hit().y}, {double(f.width), d.hit().y});

    // The normal, dashed.
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(std::max(1, t / 3), 0x00FF);
    glColor3f(0.6f, 0.6f, 0.6f);
    line(d.point(0, 1, -1, length), d.point(0, 1, 1, length));
    glDisable(GL_LINE_STIPPLE);

    const double head = t * 0.7;
    ray(d.point(rays.alpha, -1, 1, length), d.hit(), 1, head);  // incoming, full brightness
    const float r = shown(rays.reflected_share);
    ray(d.hit(), d.point(rays.alpha, 1, 1, length), r, head);
    if (rays.gamma) {
      const float g = shown(rays.refracted_share);
      ray(d.hit(), d.point(*rays.gamma, 1, -1, length), g, head);
    }

    if (!p.on("labels")) return;
    const double radius = length * 0.3;
    glColor3f(1, 0.85f, 0.3f);
    arc(d, rays.alpha, -1, 1, radius);
    arc(d, rays.alpha, 1, 1, radius * 1.15);
    arc_label(d, "α", rays.alpha, -1, 1, radius, t);
    arc_label(d, "β", rays.alpha, 1, 1, radius * 1.15, t);
    if (rays.gamma) {
      arc(d, *rays.gamma, 1, -1, radius);
      arc_label(d, "γ", *rays.gamma, 1, -1, radius, t);
    }
    const int line_step = t + t / 3;
    int y = f.height - t - t / 3;
    auto text_line = [&](const std::string& s) {
      cglab::text::draw(s, t / 2, y, {.pixels = t, .box_alpha = 0.5f});
      y -= line_step;
    };
    if (mirror) {
      text_line("ideal reflection: α = β = " + degrees_text(rays.alpha));
      text_line("all incident light is reflected");
      return;
    }
    const double n1 = p.num("n1"), n2 = p.num("n2");
    text_line("n1 = " + number_text(n1) + " above, n2 = " + number_text(n2) + " below");
    text_line("α = β = " + degrees_text(rays.alpha) +
              (rays.gamma ? ", γ = " + degrees_text(*rays.gamma) : ", no γ: total reflection"));
    if (rays.gamma && *rays.gamma > 0) {
      text_line("sin α / sin γ = " + number_text(optics::sin_deg(rays.alpha) / optics::sin_deg(*rays.gamma)) +
                " = n2/n1");
    }
    if (auto c = optics::critical_angle(n1, n2)) text_line("critical angle " + degrees_text(*c));
    cglab::text::draw("reflected R = " + number_text(100 * rays.reflected_share, 1) + "%", f.width - t / 2,
                      t + line_step, {.pixels = t, .align = Align::right, .box_alpha = 0.5f});
    if (rays.gamma) {
      cglab::text::draw("refracted T = " + number_text(100 * rays.refracted_share, 1) + "%", f.width - t / 2, t,
                        {.pixels = t, .align = Align::right, .box_alpha = 0.5f});
    }
  }

  void draw_fresnel_plot(const cglab::Frame& f) {
    const cglab::ParamValues& p = f.params;
    const double n1 = p.num("n1"), n2 = p.num("n2"), alpha = p.num("alpha");
    const int t = text_pixels(f.height);
    cglab::plot::Plot plot = fresnel_plot(f.width, f.height);
    plot.draw_axes();
    const FresnelCurves c = fresnel_curves(n1, n2);
    plot.line(c.schlick, kSchlickColour, 1, "Schlick");
    plot.line(c.s, kRsColour, 2, "R_s");
    plot.line(c.p, kRpColour, 2, "R_p");
    plot.line(c.mean, kMeanColour, 3, "R = (R_s + R_p)/2");
    const double brewster = optics::brewster_angle(n1, n2);
    if (n1 != n2) {
      plot.points({{brewster, 0}}, kRpColour, 7);
      plot.label({brewster, 0.12}, "Brewster " + degrees_text(brewster), kRpColour, brewster > 60);
    }
    if (auto critical = optics::critical_angle(n1, n2)) {
      plot.points({{*critical, 1}}, kMeanColour, 7);
      plot.label({*critical, 0.93}, "critical " + degrees_text(*critical), kMeanColour);
    }
    const double r = optics::fresnel(n1, n2, alpha).r();
    plot.points({{alpha, r}}, {1, 1, 0.3f}, 8);
    plot.label({alpha, std::min(0.9, r + 0.25)}, "R(" + degrees_text(alpha) + ") = " + number_text(r), {1, 1, 0.3f},
               alpha > 45);
    plot.draw_legend(cglab::plot::Corner::top_left);
    if (p.on("labels")) {
      cglab::text::draw("Fresnel: n1 = " + number_text(n1) + " → n2 = " + number_text(n2), f.width / 2,
                        f.height - t - t / 4, {.pixels = t, .align = Align::centre});
    }
  }

  void draw_dispersion(const cglab::Frame& f) {
    const cglab::ParamValues& p = f.params;
    const int t = text_pixels(f.height);
    const std::vector<Vec2> corners = prism_corners(f.width, f.height, p.num("apex"));
    glColor3f(0.25f, 0.3f, 0.4f);
    glBegin(GL_TRIANGLES);
    for (const Vec2& c : corners) glVertex2d(c.x, c.y);
    glEnd();
    // Three rays, one per channel, added up: where they coincide they are white.
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    const auto paths = dispersion_paths(p, f.width, f.height);
    for (int c = 0; c < 3; ++c) {
      glColor3f(c == 0, c == 1, c == 2);
      glBegin(GL_LINE_STRIP);
      for (const Vec2& q : paths[c].points) glVertex2d(q.x, q.y);
      const Vec2 last = paths[c].points.back();
      const double after = distance_to_edge(last, paths[c].exit_direction, f.width, f.height);
      glVertex2d(last.x + after * paths[c].exit_direction.x, last.y + after * paths[c].exit_direction.y);
      glEnd();
    }
    glDisable(GL_BLEND);
    if (!p.on("labels")) return;
    const PrismRay r = prism_ray(corners, p.num("alpha"), 1);
    const int line_step = t + t / 3;
    int y = f.height - t - t / 3;
    cglab::text::draw("one index per channel: three rays", t / 2, y, {.pixels = t});
    y -= line_step;
    for (int c = 0; c < 3; ++c) {
      const std::string name = kChannelNames[c];
      const std::string deviation =
          paths[c].internal_reflections > 0
              ? "totally reflected inside"
              : "deviation " + degrees_text(-optics::angle_between(r.direction, paths[c].exit_direction));
      cglab::text::draw("n_" + name + " = " + number_text(p.num("n_" + name)) + ": " + deviation, t / 2, y,
                        {.pixels = t, .r = c == 0 ? 1.f : 0.6f, .g = c == 1 ? 1.f : 0.6f, .b = c == 2 ? 1.f : 0.6f});
      y -= line_step;
    }
    cglab::text::draw("α = " + degrees_text(p.num("alpha")) + ", apex " + degrees_text(p.num("apex")), t / 2, t,
                      {.pixels = t});
  }
};

}  // namespace

CGLAB_DEMO(Optics)
