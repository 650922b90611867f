// light_sources — lecture 7.3 "Arten von Lichtquellen" and "Gerichtete Lichtquellen im
// Beleuchtungsmodell": a wall and three spheres under each kind of light, all set with glLight.
//  - headlight: "Lichtquelle, die direkt aus der Betrachterposition eine Szene beleuchtet, l = a":
//    GL_POSITION (0,0,0,1) with the modelview at identity is the eye; GL_LIGHT_MODEL_LOCAL_VIEWER
//    makes a the direction to that eye too, so l = a everywhere.
//  - point: GL_POSITION (x,y,z,1), radially symmetric.
//  - directional: GL_POSITION (x,y,z,0), "parallele Strahlen bei unendlich entfernter Lichtquelle".
//  - spot: a point light whose intensity is weighted by (l_N . -l)^t (GL_SPOT_DIRECTION l_N,
//    GL_SPOT_EXPONENT t, "Fokussierung mit Exponent t"), and 0 outside GL_SPOT_CUTOFF (degrees;
//    GL accepts 0..90 and 180, which means no spot):
//        I = I_a k_a + I_in (l_N . -l)^t (k_d (l.N) + k_s (r.a)^S)
//    Its axis passes through the middle sphere's centre; the cone's edge crosses the outer
//    spheres and the wall behind them.
// spot_gouraud shows the lecture's "Probleme bei Spotlights: Ausfransen der Raender": lit per
// vertex on a coarse wall, the cone's edge follows the mesh.
#include "core/errors.h"
#include "lighting/lit_demo.h"

namespace {

class LightSources final : public cglab::LitDemo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "light_sources",
            .section = "7.3 Lichtquellen",
            .summary = "headlight, point light, directional light and spotlight (exponent t, cutoff) set with glLight",
            .variants = {{"headlight", "the light at the eye, local viewer: l = a", {{"type", "headlight"}}},
                         {"point", "a point light in front of the scene, upper left", {{"type", "point"}}},
                         {"directional",
                          "w = 0: parallel rays from the upper left front",
                          {{"type", "directional"}, {"light_z", "1.5"}}},
                         {"spot", "a spotlight aimed at the middle sphere, cutoff 15 degrees, t = 2", {}},
                         {"spot_focused",
                          "the same cone with t = 40: the intensity falls off towards the edge",
                          {{"spot_exponent", "40"}}},
                         {"spot_gouraud",
                          "the spot lit per vertex on 8 x 8 quads: a ragged edge",
                          {{"shading", "gouraud"}, {"slices", "8"}}}},
            .params = cglab::with_lit_scene_params(
                {ParamSpec::choice("type", "spot", {{"headlight", 0}, {"point", 1}, {"directional", 2}, {"spot", 3}},
                                   "the kind of light source"),
                 ParamSpec::number("light_x", -0.6, -3, 3,
                                   "point/spot: position (eye coordinates); directional: direction"),
                 ParamSpec::number("light_y", 0.6, -3, 3, "position or direction, y"),
                 ParamSpec::number("light_z", -3, -5.9, 3, "position or direction, z (the wall is at z = -6)"),
                 ParamSpec::number("spot_x", 0, -1, 1,
                                   "GL_SPOT_DIRECTION l_N: the axis meets z = -5 at x = spot_x * aspect"),
                 ParamSpec::number("spot_y", -0.5, -1, 1, "and at y = spot_y; (0, -0.5) is the middle sphere's centre"),
                 ParamSpec::number("spot_exponent", 2, 0, 128, "t: GL_SPOT_EXPONENT (GL accepts 0..128)"),
                 ParamSpec::number("spot_cutoff", 15, 0, 180, "GL_SPOT_CUTOFF in degrees: 0..90, or 180 for no spot"),
                 ParamSpec::number("shininess", 30, 0, 128, "S of the spheres")},
                "per_pixel", 48)};
  }

  void validate(const cglab::ParamValues& p) const override {
    LitDemo::validate(p);
    const double cutoff = p.num("spot_cutoff");
    if (cutoff > 90 && cutoff != 180) {
      throw cglab::UsageError("spot_cutoff must be 0..90 degrees or exactly 180 (no spot), got " +
                              p.text("spot_cutoff"));
    }
    if (p.text("type") == "directional" && p.num("light_x") == 0 && p.num("light_y") == 0 && p.num("light_z") == 0) {
      throw cglab::UsageError("a directional light needs a direction: light_x, light_y, light_z are all 0");
    }
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    scene_.begin(f);  // the modelview at identity: GL_POSITION is in eye coordinates, the eye is the origin

    const std::string& type = p.text("type");
    const glm::vec3 xyz(p.num("light_x"), p.num("light_y"), p.num("light_z"));
    glm::vec4 position(xyz, 1);                        // point and spot: w = 1
    if (type == "directional") position = {xyz, 0};    // w = 0: a direction, no position
    if (type == "headlight") position = {0, 0, 0, 1};  // the eye
    glLightfv(GL_LIGHT0, GL_POSITION, &position[0]);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, type == "headlight" ? GL_TRUE : GL_FALSE);
    const GLfloat scene_ambient[4] = {0.08f, 0.08f, 0.08f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
    if (type == "spot") {
      const glm::vec3 target(p.num("spot_x") * scene_.aspect(), p.num("spot_y"), cglab::kSphereZ);
      const glm::vec3 direction = target - xyz;  // l_N; GL normalizes it
      glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &direction[0]);
      glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, GLfloat(p.num("spot_exponent")));
      glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, GLfloat(p.num("spot_cutoff")));
    } else {
      glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);  // no spot
    }
    // I_in 0.8 instead of GL's default 1 (GL_DIFFUSE and GL_SPECULAR), with the spheres' k_d at most
    // 0.75 and k_s 0.35: even where l.N = 1 at the highlight (the headlight) a channel's sum stays
    // below 1 (0.08 * 0.75 + 0.8 * (0.75 + 0.35) = 0.94), so no highlight clips to white
    // (saturated_pixels is 0 in every variant).
    const GLfloat intensity[4] = {0.8f, 0.8f, 0.8f, 1};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, intensity);
    glLightfv(GL_LIGHT0, GL_SPECULAR, intensity);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);

    scene_.shading.begin(p);
    scene_.draw_wall(p.integer("slices"), {0.6f, 0.6f, 0.65f, 1});

    const GLfloat colours[3][4] = {{0.2f, 0.42f, 0.75f, 1}, {0.75f, 0.62f, 0.17f, 1}, {0.27f, 0.7f, 0.3f, 1}};
    const GLfloat white[4] = {0.35f, 0.35f, 0.35f, 1};
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, GLfloat(p.num("shininess")));
    const cglab::Mesh& sphere = scene_.meshes.sphere(p.integer("slices"));
    for (int i = 0; i < 3; ++i) {
      glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colours[i]);
      scene_.draw_sphere(sphere, {(i - 1) * 0.6 * scene_.aspect(), -0.5, cglab::kSphereZ}, 0.25);
    }
    scene_.shading.end();
    if (type == "point" || type == "spot") {
      cglab::draw_light_marker(glm::dvec3(xyz));
      scene_.label("light", xyz.x, xyz.y - 0.06, kLabelBox);
    }
    scene_.label(title(p), 0, 0.98, kLabelBox);
    scene_.end();
  }

  // Which light the picture shows, and what GL_POSITION's w (and a spot's cutoff and t) make of it;
  // two short lines, so that they fit a 256-pixel frame.
  static std::string title(const cglab::ParamValues& p) {
    const std::string& type = p.text("type");
    if (type == "headlight") return "headlight at the eye\nl = a (local viewer)";
    if (type == "point") return "point light\nGL_POSITION (x, y, z, 1)";
    if (type == "directional") return "directional light\nGL_POSITION (x, y, z, 0)";
    return "spotlight, cutoff " + p.text("spot_cutoff") + "°, t = " + p.text("spot_exponent") +
           "\naxis to the middle sphere";
  }

 private:
  static constexpr float kLabelBox = 0.7f;  // the labels' box on the lit wall
};

}  // namespace

CGLAB_DEMO(LightSources)
