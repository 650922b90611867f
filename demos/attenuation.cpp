// attenuation — lecture 7.2 "Abschwaechung des Lichts durch Abstaende": the lecture divides the
// light's contribution by the distance plus a constant,
//     I = I_a k_a + I_in (k_d (l.N) + k_s (r.a)^S) / (c + eps),
// "zum Abstand wird eine Konstante eps addiert, um eine Division durch 0 zu vermeiden". OpenGL's
// positional lights are attenuated by 1 / (kc + kl d + kq d^2) with d the distance to the light
// (glLightf GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION); the
// lecture's form is kc = eps, kl = 1, kq = 0. (The slide calls c the distance to the viewer; for
// a light at the eye, a headlight, both are the same.) Directional lights (w = 0) are never
// attenuated. The light's ambient part is attenuated too, the scene's I_a k_a is not.
//
// A point light (the small disc) at the left lights a wall and four spheres at growing distances,
// with the same I_in in every variant, so that only the attenuation differs. For this light, eps
// and the quadratic variant's kq make every factor at most 1 where it meets a surface (the nearest
// sphere's near side is 0.56 from it): attenuation only takes light away, and as the unattenuated
// picture does not clip to white, neither do `lecture` and `quadratic`. The picture names the factors GL
// gets and writes under each sphere its distance to the light and its factor, both at its centre,
// as the metrics report them. close_light puts the light just in front of the wall: a bright spot
// whose size the per-vertex lighting of a coarse wall (shading=gouraud, few slices) misses.
#include <cstdio>
#include <sstream>

#include "core/errors.h"
#include "lighting/lit_demo.h"

namespace {

class Attenuation final : public cglab::LitDemo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "attenuation",
        .section = "7.2 Abschwaechung des Lichts durch Abstaende",
        .summary =
            "a point light without attenuation, with the lecture's 1/(c+eps), and with GL's constant/linear/quadratic",
        .variants =
            {{"none",
              "no attenuation (GL's default kc = 1, kl = kq = 0): the far spheres are as bright as the near one",
              {{"attenuation", "none"}}},
             {"lecture",
              "the lecture's 1/(c + eps) with c the distance to the light, as GL attenuates (kc = eps, kl = 1, "
              "kq = 0); the slide's c is the distance to the viewer",
              {}},
             {"quadratic",
              "1/(kc + kl d + kq d^2) with kq > 0: a steeper falloff",
              {{"attenuation", "gl"}, {"kc", "0.25"}, {"kl", "0"}, {"kq", "2.4"}}},
             {"close_light",
              "the light 0.15 in front of the wall, per pixel: a bright spot",
              {{"light_x", "0.1"}, {"light_y", "0.35"}, {"light_z", "-5.85"}, {"shading", "per_pixel"}}},
             {"close_light_gouraud",
              "the same per vertex on a wall of 8 x 8 quads: the spot is lost between vertices",
              {{"light_x", "0.1"}, {"light_y", "0.35"}, {"light_z", "-5.85"}, {"slices", "8"}}}},
        .params = cglab::with_lit_scene_params(
            {ParamSpec::choice("attenuation", "lecture", {{"none", 0}, {"lecture", 1}, {"gl", 2}},
                               "none: kc=1 kl=0 kq=0; lecture: 1/(c+eps); gl: 1/(kc + kl d + kq d^2)"),
             ParamSpec::number("epsilon", 0.45, 0.01, 10, "the lecture's eps (kc = eps, kl = 1)"),
             ParamSpec::number("kc", 1, 0, 10, "gl: GL_CONSTANT_ATTENUATION"),
             ParamSpec::number("kl", 0, 0, 10, "gl: GL_LINEAR_ATTENUATION"),
             ParamSpec::number("kq", 0, 0, 10, "gl: GL_QUADRATIC_ATTENUATION"),
             ParamSpec::number("intensity", 1, 0, 20, "I_in: the light's GL_DIFFUSE and GL_SPECULAR, grey"),
             ParamSpec::number("light_x", -0.85, -3, 3, "light position (eye coordinates; the wall is at z = -6)"),
             ParamSpec::number("light_y", 0.15, -3, 3, "light position"),
             ParamSpec::number("light_z", -4.6, -5.99, 0, "light position (in front of the wall)")},
            "gouraud", 48)};
  }

  void validate(const cglab::ParamValues& p) const override {
    LitDemo::validate(p);
    if (p.text("attenuation") == "gl" && p.num("kc") + p.num("kl") + p.num("kq") == 0) {
      throw cglab::UsageError("attenuation=gl needs kc, kl or kq > 0 (all 0 divides by 0)");
    }
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    scene_.begin(f);

    const glm::dvec3 light(p.num("light_x"), p.num("light_y"), p.num("light_z"));
    const GLfloat position[4] = {GLfloat(light.x), GLfloat(light.y), GLfloat(light.z), 1};  // w = 1: a point light
    const GLfloat I = GLfloat(p.num("intensity"));
    const GLfloat intensity[4] = {I, I, I, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, intensity);
    glLightfv(GL_LIGHT0, GL_SPECULAR, intensity);
    const Factors k = factors(p);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k.constant);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k.linear);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k.quadratic);
    glEnable(GL_LIGHT0);
    const GLfloat scene_ambient[4] = {0.1f, 0.1f, 0.1f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
    glEnable(GL_LIGHTING);

    scene_.shading.begin(p);
    scene_.draw_wall(p.integer("slices"), {0.55f, 0.55f, 0.6f, 1});

    // k_d l.N + k_s (h.N)^S stays below 1 - I_a k_a at I_in = 1: unattenuated, nothing clips.
    const GLfloat sphere_colour[4] = {0.75f, 0.4f, 0.18f, 1}, grey[4] = {0.25f, 0.25f, 0.25f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    const cglab::Mesh& sphere = scene_.meshes.sphere(p.integer("slices"));
    for (int i = 0; i < 4; ++i) {
      scene_.draw_sphere(sphere, {(-0.6 + 0.4 * i) * scene_.aspect(), -0.45, cglab::kSphereZ}, 0.2);
    }
    scene_.shading.end();
    cglab::draw_light_marker(light);
    label(k);
    scene_.end();
  }

  // The factor 1/(kc + kl d + kq d^2) at each sphere's centre, nearest first.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    cglab::Metrics m = LitDemo::metrics(f);
    const Factors k = factors(f.params);
    for (size_t i = 0; i < scene_.spheres().size(); ++i) {
      m.emplace_back("attenuation_sphere_" + std::to_string(i + 1), k.at(distance_to_light(scene_.spheres()[i])));
    }
    return m;
  }

 private:
  struct Factors {
    GLfloat constant, linear, quadratic;
    double at(double d) const { return 1 / (constant + linear * d + quadratic * d * d); }
  };
  static Factors factors(const cglab::ParamValues& p) {
    if (p.text("attenuation") == "none") return {1, 0, 0};
    if (p.text("attenuation") == "lecture") return {GLfloat(p.num("epsilon")), 1, 0};  // 1 / (eps + d)
    return {GLfloat(p.num("kc")), GLfloat(p.num("kl")), GLfloat(p.num("kq"))};
  }
  // From the light's position as GL holds it (eye coordinates).
  static double distance_to_light(const cglab::SphereProbe& sphere) {
    return glm::length(glm::dvec3(sphere.state.lights[0].position) - sphere.centre);
  }

  // At the top the factors GL gets; under each sphere its distance d and factor, as the metrics.
  void label(const Factors& k) const {
    std::ostringstream formula;
    formula << "1/(" << k.constant << " + " << k.linear << "·d + " << k.quadratic << "·d²)\nd: distance to the light";
    scene_.label(formula.str(), 0, 0.98);
    for (const cglab::SphereProbe& sphere : scene_.spheres()) {
      const double d = distance_to_light(sphere);
      char text[40];
      std::snprintf(text, sizeof text, "d=%.2f\n×%.2f", d, k.at(d));
      scene_.label(text, sphere.centre.x, sphere.centre.y - sphere.radius - 0.03);
    }
  }
};

}  // namespace

CGLAB_DEMO(Attenuation)
