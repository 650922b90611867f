// specular_exponent — lecture 7.2 "Spiegelnde Reflexion (spekular)", "Auswirkung des
// Spiegelungsexponenten": I_spekular = I_in k_s (cos phi)^S. Eight spheres with S = 1, 2, 4, ...,
// 128 (glMaterialf(GL_FRONT, GL_SHININESS, S)), the largest GL accepts. "Grosse S: sehr glatte
// Oberflaeche (punktfoermiges Glanzlicht); kleine S: matte Oberflaeche (ausgedehntes Glanzlicht)."
//
// With shading=gouraud GL evaluates the highlight at the vertices only: a sharp highlight
// (large S) falls between vertices and comes out faceted or too dim; shading=per_pixel does not.
//
// Every S stays readable, none clipped to white: (h.N)^S <= h.N for S >= 1, so no point is brighter
// than I_a k_a + I_in |k_d l + k_s h| (the largest k_d (l.N) + k_s (h.N) over unit normals N), and
// the light's I_in = 0.55 keeps that at 0.95 for the default material and direction (tested).
#include "lighting/lit_demo.h"

namespace {

constexpr float kExponents[8] = {1, 2, 4, 8, 16, 32, 64, 128};

class SpecularExponent final : public cglab::LitDemo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    const ParamSpec light =
        ParamSpec::number("light", 0.55, 0, 2, "I_in, grey: GL_LIGHT0's GL_DIFFUSE and GL_SPECULAR");
    return {.name = "specular_exponent",
            .section = "7.2 Spiegelnde Reflexion: Auswirkung des Spiegelungsexponenten",
            .summary = "the specular exponent S from 1 to 128: wide highlights for small S, point-like for large S",
            .variants = {{"gouraud",
                          "S = 1 .. 128 with fixed-function lighting per vertex (Blinn's (h.N)^S); I_in = " +
                              light.default_value + " keeps every S below white",
                          {}},
                         {"per_pixel",
                          "the same with per-pixel lighting: the sharp highlights are round",
                          {{"shading", "per_pixel"}}},
                         {"phong_term",
                          "per pixel with the lecture's (r.a)^S: smaller highlights than Blinn's at the same S",
                          {{"shading", "per_pixel"}, {"reflection", "phong"}}},
                         {"specular_only",
                          "only I_in k_s (h.N)^S, per pixel: the highlight's size alone",
                          {{"shading", "per_pixel"}, {"diffuse", "0"}}}},
            .params = cglab::with_lit_scene_params(
                {ParamSpec::number("diffuse", 0.55, 0, 1, "k_d, grey: glMaterial GL_AMBIENT_AND_DIFFUSE"),
                 ParamSpec::number("specular", 1, 0, 1, "k_s, grey: glMaterial GL_SPECULAR"), light,
                 ParamSpec::number("light_x", -0.5, -3, 3, "direction to the light (x, y, 1), w = 0"),
                 ParamSpec::number("light_y", 0.6, -3, 3, "direction to the light (x, y, 1), w = 0")},
                "gouraud", 32)};
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    scene_.begin(f);

    const GLfloat direction[4] = {GLfloat(p.num("light_x")), GLfloat(p.num("light_y")), 1, 0};
    const GLfloat I = GLfloat(p.num("light"));
    const GLfloat intensity[4] = {I, I, I, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, intensity);
    glLightfv(GL_LIGHT0, GL_SPECULAR, intensity);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    const GLfloat kd = GLfloat(p.num("diffuse")), ks = GLfloat(p.num("specular"));
    const GLfloat diffuse[4] = {kd, kd, kd, 1}, specular[4] = {ks, ks, ks, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);

    const cglab::Mesh& sphere = scene_.meshes.sphere(p.integer("slices"));
    const double dx = 2 * scene_.aspect() / 4, radius = std::min(0.42 * dx, 0.44);
    scene_.shading.begin(p);
    for (int i = 0; i < 8; ++i) {
      glMaterialf(GL_FRONT, GL_SHININESS, kExponents[i]);  // S
      const glm::dvec3 centre((i % 4 - 1.5) * dx, i < 4 ? 0.5 : -0.5, cglab::kSphereZ);
      scene_.draw_sphere(sphere, centre, radius);
      scene_.label("S = " + std::to_string(int(kExponents[i])), centre.x, centre.y - radius - 0.03);
    }
    scene_.shading.end();
    scene_.end();
  }
};

}  // namespace

CGLAB_DEMO(SpecularExponent)
