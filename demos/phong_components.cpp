// phong_components — lecture 7.2 "Phong Reflexionsmodell": the reflected intensity is the sum of
// three components, I = I_a k_a + I_in (k_d (l.N) + k_s (r.a)^S), plus an optional fourth, the
// emissive colour. The exercise: "Aus welchen drei Komponenten setzt sich das Phong-
// Reflexionsmodell zusammen und von welchen Parametern ist es abhaengig?" The components variant
// is the slide's "Komponentendarstellung": each component alone, then summed.
//
// The parameters are the model's: the ambient light I_a (glLightModel GL_LIGHT_MODEL_AMBIENT),
// the light's I_in (glLight GL_DIFFUSE and GL_SPECULAR), the material constants k_a, k_d, k_s and
// the emission, per colour channel (glMaterial GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION),
// the exponent S (GL_SHININESS), the light's direction l, and with several lights the sum over them.
// The specular term is what GL computes, Blinn's (h.N)^S, except with reflection=phong (the
// phong_term variant): the per-pixel shader then draws the lecture's (r.a)^S.
//
// The constants keep every sum below 1 in each channel (red at the highlight, where N = h and
// l.N = 0.93: 0.35 * 0.55 + 0.45 * 0.93 + 0.38 = 0.99), so no sphere clips to white and the summed
// spheres show what their components add up to (saturated_pixels is 0 in every variant).
#include "lighting/lit_demo.h"

namespace {

struct Coefficients {
  glm::vec4 ambient, diffuse, specular, emission;  // k_a, k_d, k_s, emission, RGBA
  float shininess;                                 // S
};

glm::vec4 rgb(const cglab::ParamValues& p, const std::string& name) {
  return {float(p.num(name + "_r")), float(p.num(name + "_g")), float(p.num(name + "_b")), 1};
}

void set_material(const Coefficients& k) {
  glMaterialfv(GL_FRONT, GL_AMBIENT, &k.ambient[0]);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, &k.diffuse[0]);
  glMaterialfv(GL_FRONT, GL_SPECULAR, &k.specular[0]);
  glMaterialfv(GL_FRONT, GL_EMISSION, &k.emission[0]);
  glMaterialf(GL_FRONT, GL_SHININESS, k.shininess);
}

std::vector<cglab::ParamSpec> channel_params(const std::string& name, glm::vec3 value, double max,
                                             const std::string& meaning) {
  using cglab::ParamSpec;
  return {ParamSpec::number(name + "_r", value.r, 0, max, meaning + ", red"),
          ParamSpec::number(name + "_g", value.g, 0, max, meaning + ", green"),
          ParamSpec::number(name + "_b", value.b, 0, max, meaning + ", blue")};
}

class PhongComponents final : public cglab::LitDemo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    std::vector<ParamSpec> params = cglab::with_lit_scene_params(
        {ParamSpec::choice("layout", "components", {{"components", 0}, {"sum", 1}},
                           "components: ambient, diffuse, specular, emission alone, then summed; sum: one sphere"),
         ParamSpec::toggle("ambient", true, "sum: include I_a k_a"),
         ParamSpec::toggle("diffuse", true, "sum: include I_in k_d (l.N)"),
         ParamSpec::toggle("specular", true,
                           "sum: include I_in k_s (h.N)^S (GL's Blinn term; (r.a)^S with reflection=phong)"),
         ParamSpec::toggle("emission", false, "sum: include the emissive colour"),
         ParamSpec::number("ambient_light", 0.35, 0, 1, "I_a: glLightModel GL_LIGHT_MODEL_AMBIENT, grey"),
         ParamSpec::integral("lights", 1, 1, 3,
                             "GL_LIGHT0.. enabled: white-ish, blue from the left, orange from below"),
         ParamSpec::number("light_x", -0.6, -3, 3, "direction to GL_LIGHT0 (x, y, 1), w = 0"),
         ParamSpec::number("light_y", 0.7, -3, 3, "direction to GL_LIGHT0 (x, y, 1), w = 0"),
         ParamSpec::number("shininess", 24, 0, 128, "S: glMaterial GL_SHININESS (GL accepts 0..128)")},
        "gouraud", 48);
    for (auto group : {channel_params("light", {1, 1, 1}, 2, "I_in of GL_LIGHT0 (GL_DIFFUSE and GL_SPECULAR)"),
                       channel_params("ka", {0.55, 0.24, 0.15}, 1, "k_a: glMaterial GL_AMBIENT"),
                       channel_params("kd", {0.45, 0.2, 0.12}, 1, "k_d: glMaterial GL_DIFFUSE"),
                       channel_params("ks", {0.38, 0.38, 0.38}, 1, "k_s: glMaterial GL_SPECULAR"),
                       channel_params("ke", {0.0, 0.15, 0.35}, 1, "glMaterial GL_EMISSION")}) {
      params.insert(params.end(), group.begin(), group.end());
    }
    return {.name = "phong_components",
            .section = "7.2 Phong Reflexionsmodell",
            .summary = "ambient, diffuse, specular and emissive components alone and summed, per colour channel",
            .variants = {{"components",
                          "top: ambient, diffuse, specular (h.N)^S alone; bottom: emission, a+d+s, a+d+s+emission",
                          {}},
                         {"sum", "one sphere: I = I_a k_a + I_in (k_d (l.N) + k_s (h.N)^S)", {{"layout", "sum"}}},
                         {"several_lights",
                          "three lights: the diffuse and specular terms are summed over the lights",
                          {{"layout", "sum"}, {"lights", "3"}, {"ambient_light", "0.1"}}},
                         {"per_channel",
                          "k_d bluish, k_s white, the light yellow: the highlight has the light's colour",
                          {{"layout", "sum"},
                           {"kd_r", "0.1"},
                           {"kd_g", "0.35"},
                           {"kd_b", "0.9"},
                           {"ka_r", "0.1"},
                           {"ka_g", "0.35"},
                           {"ka_b", "0.9"},
                           {"ks_r", "0.6"},
                           {"ks_g", "0.6"},
                           {"ks_b", "0.6"},
                           {"light_g", "0.9"},
                           {"light_b", "0.2"},
                           {"ambient_light", "0.2"}}},
                         {"phong_term",
                          "the components with the lecture's (r.a)^S, per pixel",
                          {{"shading", "per_pixel"}, {"reflection", "phong"}}}},
            .params = params};
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    scene_.begin(f);  // the modelview at identity: lights are placed in eye coordinates

    // I_a: the ambient light of the scene. Each light's own GL_AMBIENT stays black.
    const float ambient_light = float(p.num("ambient_light"));
    const GLfloat scene_ambient[4] = {ambient_light, ambient_light, ambient_light, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);

    // I_in of each light: the same colour for GL_DIFFUSE and GL_SPECULAR. w = 0: a direction.
    const glm::vec4 light_colours[3] = {rgb(p, "light"), {0.25f, 0.45f, 1.0f, 1}, {1.0f, 0.55f, 0.15f, 1}};
    const glm::vec4 light_directions[3] = {
        {float(p.num("light_x")), float(p.num("light_y")), 1, 0}, {-1, 0.1f, 0.4f, 0}, {0.3f, -1, 0.5f, 0}};
    const GLfloat black[4] = {0, 0, 0, 1};
    for (int i = 0; i < 3; ++i) {
      const GLenum light = GLenum(GL_LIGHT0 + i);
      glLightfv(light, GL_POSITION, &light_directions[i][0]);
      glLightfv(light, GL_AMBIENT, black);
      glLightfv(light, GL_DIFFUSE, &light_colours[i][0]);
      glLightfv(light, GL_SPECULAR, &light_colours[i][0]);
      if (i < p.integer("lights")) {
        glEnable(light);
      } else {
        glDisable(light);
      }
    }
    glEnable(GL_LIGHTING);

    const glm::vec4 none(0, 0, 0, 1);
    const Coefficients all{rgb(p, "ka"), rgb(p, "kd"), rgb(p, "ks"), rgb(p, "ke"), float(p.num("shininess"))};
    const Coefficients sum{p.on("ambient") ? all.ambient : none, p.on("diffuse") ? all.diffuse : none,
                           p.on("specular") ? all.specular : none, p.on("emission") ? all.emission : none,
                           all.shininess};
    const cglab::Mesh& sphere = scene_.meshes.sphere(p.integer("slices"));
    scene_.shading.begin(p);
    if (p.text("layout") == "sum") {
      set_material(sum);
      scene_.draw_sphere(sphere, {0, 0, cglab::kSphereZ}, 0.8);
    } else {
      // Each component alone: the material keeps only that constant, the others are black.
      const double aspect = scene_.aspect(), dx = 2 * aspect / 3;
      const Coefficients components[6] = {
          {all.ambient, none, none, none, all.shininess},                 // I_a k_a
          {none, all.diffuse, none, none, all.shininess},                 // I_in k_d (l.N)
          {none, none, all.specular, none, all.shininess},                // I_in k_s (h.N)^S
          {none, none, none, all.emission, all.shininess},                // emission
          {all.ambient, all.diffuse, all.specular, none, all.shininess},  // the three summed
          all};                                                           // and the emission
      for (int i = 0; i < 6; ++i) {
        set_material(components[i]);
        scene_.draw_sphere(sphere, {(i % 3 - 1) * dx, i < 3 ? 0.5 : -0.5, cglab::kSphereZ},
                           std::min(0.3 * aspect, 0.34));
      }
    }
    scene_.shading.end();
    label(p);
    scene_.end();
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    cglab::Metrics m = LitDemo::metrics(f);
    m.emplace_back("lights", f.params.integer("lights"));
    return m;
  }

 private:
  // Which sphere shows which component, and the specular term drawn.
  void label(const cglab::ParamValues& p) const {
    const bool blinn = scene_.shading.term() == cglab::lighting::SpecularTerm::blinn;
    std::string term = std::string("specular ") + (blinn ? "(h·N)ˢ" : "(r·a)ˢ") + ", S = " + p.text("shininess");
    if (p.integer("lights") > 1) term += ", " + p.text("lights") + " lights";
    if (p.text("layout") == "sum") {
      std::string sum;
      for (const char* part : {"ambient", "diffuse", "specular", "emission"}) {
        if (p.on(part)) sum += (sum.empty() ? "" : " + ") + std::string(part);
      }
      scene_.label(sum.empty() ? "no component" : sum, 0, 0.98);
      scene_.label(term, 0, -0.84);
      return;
    }
    const char* names[6] = {"ambient (a)", "diffuse (d)", "specular (s)", "emission (e)", "a+d+s", "a+d+s+e"};
    for (int i = 0; i < 6; ++i) {
      const cglab::SphereProbe& sphere = scene_.spheres()[i];
      scene_.label(names[i], sphere.centre.x, sphere.centre.y - sphere.radius - 0.03);
    }
    scene_.label(term, 0, 0.98);
  }
};

}  // namespace

CGLAB_DEMO(PhongComponents)
