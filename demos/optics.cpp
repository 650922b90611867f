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
#include <string>
#include <vector>

#include "app/demo.h"
#include "color/optics_diagrams.h"
#include "color/picture.h"
#include "toolkit/plot.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

namespace optics = cglab::optics;
using cglab::color::text_pixels;
using cglab::text::Align;
using namespace cglab::optics;  // the diagrams' geometry, texts and curves (color/optics_diagrams.h)

// The lines through `points` (two points: one line).
void line_strip(const std::vector<Vec2>& points) {
  glBegin(GL_LINE_STRIP);
  for (const Vec2& q : points) glVertex2d(q.x, q.y);
  glEnd();
}

// A ray from a to b, as bright as `grey`, with an arrowhead halfway, pointing along the light.
void ray(Vec2 a, Vec2 b, float grey, double head) {
  glColor3f(grey, grey, grey);
  line_strip({a, b});
  glBegin(GL_TRIANGLES);
  for (const Vec2& q : arrow_head(a, b, head)) glVertex2d(q.x, q.y);
  glEnd();
}

// An angle's name beside the middle of its arc.
void arc_label(const Diagram& d, const std::string& name, double a, int sign, int up, double radius, int t) {
  const Vec2 q = d.point(a / 2, sign, up, radius + t);
  cglab::text::draw(name, int(std::lround(q.x)), int(std::lround(q.y - t / 3.0)),
                    {.pixels = t, .align = Align::centre});
}

// The Fresnel plot: α 0..90° across, R 0..1 up, under a title line.
cglab::plot::Plot fresnel_plot(int width, int height) {
  const int t = text_pixels(height);
  return cglab::plot::Plot(
      {t / 2, t / 2, width - t, height - 2 * t},
      {.title = "angle of incidence α (°)", .min = 0, .max = 90, .ticks = {0, 15, 30, 45, 60, 75, 90}},
      {.title = "reflectance R", .min = 0, .max = 1}, std::max(9, t - 1));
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
  }

  cglab::Metrics metrics(const cglab::Frame& f) override { return optics_metrics(f.params, f.width, f.height); }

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
    line_strip({{0, d.hit().y}, {double(f.width), d.hit().y}});

    // The normal, dashed.
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(std::max(1, t / 3), 0x00FF);
    glColor3f(0.6f, 0.6f, 0.6f);
    line_strip({d.point(0, 1, -1, length), d.point(0, 1, 1, length)});
    glDisable(GL_LINE_STIPPLE);

    const double head = t * 0.7;
    ray(d.point(rays.alpha, -1, 1, length), d.hit(), 1, head);  // incoming, full brightness
    ray(d.hit(), d.point(rays.alpha, 1, 1, length), shown(rays.reflected_share), head);
    if (rays.gamma) ray(d.hit(), d.point(*rays.gamma, 1, -1, length), shown(rays.refracted_share), head);

    if (!p.on("labels")) return;
    const double radius = length * 0.3;
    glColor3f(1, 0.85f, 0.3f);
    line_strip(d.arc(rays.alpha, -1, 1, radius));
    line_strip(d.arc(rays.alpha, 1, 1, radius * 1.15));
    arc_label(d, "α", rays.alpha, -1, 1, radius, t);
    arc_label(d, "β", rays.alpha, 1, 1, radius * 1.15, t);
    if (rays.gamma) {
      line_strip(d.arc(*rays.gamma, 1, -1, radius));
      arc_label(d, "γ", *rays.gamma, 1, -1, radius, t);
    }
    const SurfaceText text = surface_text(p, rays);
    const int line_step = t + t / 3;
    int y = f.height - t - t / 3;
    for (const std::string& s : text.lines) {
      cglab::text::draw(s, t / 2, y, {.pixels = t, .box_alpha = 0.5f});
      y -= line_step;
    }
    const cglab::text::Style right{.pixels = t, .align = Align::right, .box_alpha = 0.5f};
    if (!text.reflected.empty()) cglab::text::draw(text.reflected, f.width - t / 2, t + line_step, right);
    if (!text.refracted.empty()) cglab::text::draw(text.refracted, f.width - t / 2, t, right);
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
    for (const PlotMark& m : fresnel_marks(n1, n2, alpha)) {
      plot.points({m.at}, m.colour, m.size);
      plot.label(m.label_at, m.text, m.colour, m.label_left);
    }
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
      line_strip(drawn_path(paths[c], f.width, f.height));
    }
    glDisable(GL_BLEND);
    if (!p.on("labels")) return;
    const int line_step = t + t / 3;
    int y = f.height - t - t / 3;
    cglab::text::draw("one index per channel: three rays", t / 2, y, {.pixels = t});
    const std::vector<std::string> lines = dispersion_lines(p, f.width, f.height);
    for (int c = 0; c < 3; ++c) {
      y -= line_step;
      cglab::text::draw(lines[c], t / 2, y,
                        {.pixels = t, .r = c == 0 ? 1.f : 0.6f, .g = c == 1 ? 1.f : 0.6f, .b = c == 2 ? 1.f : 0.6f});
    }
    cglab::text::draw("α = " + degrees_text(p.num("alpha")) + ", apex " + degrees_text(p.num("apex")), t / 2, t,
                      {.pixels = t});
  }
};

}  // namespace

CGLAB_DEMO(Optics)
