// materials — lecture 7.2/7.3 "Beleuchtung in OpenGL": surface properties with
// glMaterial(face, name, param) for the front and the back face: GL_AMBIENT, GL_DIFFUSE,
// GL_AMBIENT_AND_DIFFUSE, GL_SPECULAR, GL_SHININESS, GL_EMISSION; the light model's
// GL_LIGHT_MODEL_TWO_SIDE ("einseitige oder zweiseitige Beleuchtungsberechnung"); and the second
// way, glEnable(GL_COLOR_MATERIAL) with glColorMaterial(face, mode): glColor then sets the named
// material property ("glEnable(GL_LIGHTING) setzt glColor ausser Kraft" otherwise).
//
// subject=bowl: a sphere cut open and tilted towards the eye. Its inside shows the back faces. With
// two-sided lighting GL lights them with the back material (orange) and the reversed normal; with
// one-sided lighting it uses the front material (blue) and the outward normal, which points away
// from the light: the inside stays dark where it should be lit.
#include <cmath>

#include "core/user_text.h"
#include "lighting/lit_demo.h"

namespace {

class Materials final : public cglab::LitDemo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "materials",
        .section = "7.3 Beleuchtung in OpenGL: glMaterial, GL_LIGHT_MODEL_TWO_SIDE, GL_COLOR_MATERIAL",
        .summary =
            "front and back materials on an open bowl with one- and two-sided lighting; emission; glColorMaterial",
        .variants = {{"two_side", "the open bowl, GL_LIGHT_MODEL_TWO_SIDE on: the inside has the back material", {}},
                     {"one_side",
                      "the same with one-sided lighting: the inside uses the front material and wrong normals",
                      {{"two_side", "off"}}},
                     {"kinds",
                      "three materials: matte (S = 2), plastic (white k_s, S = 40), metal (coloured k_s, S = 90)",
                      {{"subject", "kinds"}}},
                     {"emission",
                      "GL_EMISSION 0, 0.25, 0.5: self-luminous, independent of the light; it lights nothing else",
                      {{"subject", "emission"}}},
                     {"color_material",
                      "glColor sets GL_AMBIENT_AND_DIFFUSE through glColorMaterial",
                      {{"subject", "color_material"}}},
                     {"color_ignored",
                      "the same glColor calls without GL_COLOR_MATERIAL: lighting ignores them",
                      {{"subject", "color_material"}, {"color_material", "off"}}}},
        .params = cglab::with_lit_scene_params(
            {ParamSpec::choice(
                 "subject", "bowl", {{"bowl", 0}, {"kinds", 1}, {"emission", 2}, {"color_material", 3}},
                 "bowl: open object, front/back material; kinds, emission, color_material: three spheres"),
             ParamSpec::toggle("two_side", true, "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE)"),
             ParamSpec::number("opening", 65, 10, 170, "bowl: the angle of the cap cut away, degrees"),
             ParamSpec::number("tilt", 55, -90, 90, "bowl: rotation about x towards the eye, degrees"),
             ParamSpec::number("emission", 0.5, 0, 1,
                               "emission: GL_EMISSION of the last sphere (the middle gets half)"),
             ParamSpec::toggle("color_material", true, "color_material: glEnable(GL_COLOR_MATERIAL)"),
             ParamSpec::choice("color_mode", "ambient_and_diffuse",
                               {{"ambient_and_diffuse", GL_AMBIENT_AND_DIFFUSE},
                                {"diffuse", GL_DIFFUSE},
                                {"ambient", GL_AMBIENT},
                                {"specular", GL_SPECULAR},
                                {"emission", GL_EMISSION}},
                               "glColorMaterial(GL_FRONT, mode)")},
            "gouraud", 64)};
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    scene_.begin(f);

    // From the upper left front, with 0.6 instead of GL's default 1 for GL_DIFFUSE and GL_SPECULAR:
    // no material's ambient, diffuse and specular terms add up to more than 1 in any channel, so
    // no highlight clips to white (saturated_pixels is 0 in every variant).
    const GLfloat direction[4] = {-0.4f, 0.8f, 1, 0}, intensity[4] = {0.6f, 0.6f, 0.6f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, intensity);
    glLightfv(GL_LIGHT0, GL_SPECULAR, intensity);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, p.on("two_side") ? GL_TRUE : GL_FALSE);
    glEnable(GL_LIGHTING);

    const std::string& subject = p.text("subject");
    if (subject == "bowl") {
      draw_bowl(p);
    } else if (subject == "kinds") {
      draw_kinds(p);
    } else if (subject == "emission") {
      draw_emission(p);
    } else {
      draw_color_material(p);
    }
    scene_.end();
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    cglab::Metrics m = LitDemo::metrics(f);
    GLboolean two_side = GL_FALSE;
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &two_side);
    m.emplace_back("two_side", two_side);
    return m;
  }

 private:
  void draw_bowl(const cglab::ParamValues& p) {
    const GLfloat outside[4] = {0.2f, 0.4f, 0.9f, 1}, inside[4] = {0.95f, 0.55f, 0.15f, 1};
    const GLfloat white[4] = {1, 1, 1, 1}, dim[4] = {0.3f, 0.3f, 0.3f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, outside);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, inside);  // used only with two-sided lighting
    glMaterialfv(GL_BACK, GL_SPECULAR, dim);
    glMaterialf(GL_BACK, GL_SHININESS, 10);
    scene_.shading.begin(p);
    // The opening (around +y) turns towards the eye.
    scene_.draw_open_sphere(p.integer("slices"), p.num("opening"), p.num("tilt"), {0, -0.1, cglab::kSphereZ}, 0.75);
    scene_.shading.end();
    scene_.label(p.on("two_side") ? "GL_LIGHT_MODEL_TWO_SIDE on\ninside: back material (orange)"
                                  : "GL_LIGHT_MODEL_TWO_SIDE off\ninside: front material (blue)",
                 0, 0.98);
  }

  // Three material definitions: what glMaterial's parameters do together.
  void draw_kinds(const cglab::ParamValues& p) {
    struct Kind {
      const char* name;
      GLfloat ambient_and_diffuse[4], specular[4], shininess;
    };
    const Kind kinds[3] = {{"matte", {0.75f, 0.3f, 0.3f, 1}, {0.05f, 0.05f, 0.05f, 1}, 2},     // hardly any k_s
                           {"plastic", {0.2f, 0.55f, 0.3f, 1}, {0.9f, 0.9f, 0.9f, 1}, 40},     // white k_s
                           {"metal", {0.5f, 0.36f, 0.12f, 1}, {0.95f, 0.75f, 0.35f, 1}, 90}};  // coloured k_s
    scene_.shading.begin(p);
    for (int i = 0; i < 3; ++i) {
      glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, kinds[i].ambient_and_diffuse);
      glMaterialfv(GL_FRONT, GL_SPECULAR, kinds[i].specular);
      glMaterialf(GL_FRONT, GL_SHININESS, kinds[i].shininess);
      draw_in_row(i, p);
    }
    scene_.shading.end();
    for (int i = 0; i < 3; ++i) {
      label_below(i, std::string(kinds[i].name) + "\nS = " + std::to_string(int(kinds[i].shininess)));
    }
    scene_.label("glMaterial: k_d, k_s, S", 0, 0.98);
  }

  // GL_EMISSION adds a constant colour: no light needed, and no other surface is lit by it.
  void draw_emission(const cglab::ParamValues& p) {
    const GLfloat diffuse[4] = {0.5f, 0.3f, 0.1f, 1}, none[4] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
    scene_.shading.begin(p);
    for (int i = 0; i < 3; ++i) {
      const GLfloat e = GLfloat(p.num("emission") * i / 2);
      const GLfloat emission[4] = {e, e * 0.8f, e * 0.2f, 1};
      glMaterialfv(GL_FRONT, GL_EMISSION, emission);
      draw_in_row(i, p);
    }
    glMaterialfv(GL_FRONT, GL_EMISSION, none);
    scene_.shading.end();
    for (int i = 0; i < 3; ++i) label_below(i, "emission\n" + cglab::shortest_number(p.num("emission") * i / 2));
    scene_.label("GL_EMISSION added to the same k_d", 0, 0.98);
  }

  // glColor per sphere. With GL_COLOR_MATERIAL it sets the material property glColorMaterial
  // names; without it, lighting uses the material and ignores glColor.
  void draw_color_material(const cglab::ParamValues& p) {
    const GLfloat grey[4] = {0.6f, 0.6f, 0.6f, 1}, specular[4] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glColorMaterial(GL_FRONT, GLenum(p.choice_value("color_mode")));
    if (p.on("color_material")) glEnable(GL_COLOR_MATERIAL);
    const GLfloat colours[3][3] = {{0.85f, 0.2f, 0.15f}, {0.2f, 0.8f, 0.25f}, {0.2f, 0.35f, 0.85f}};
    for (int i = 0; i < 3; ++i) {
      glColor3fv(colours[i]);
      scene_.shading.begin(p);  // the shader reads GL_COLOR_MATERIAL's state as uniforms
      draw_in_row(i, p);
    }
    scene_.shading.end();
    for (int i = 0; i < 3; ++i) label_below(i, std::string("glColor\n") + (i == 0 ? "red" : i == 1 ? "green" : "blue"));
    scene_.label(p.on("color_material") ? "GL_COLOR_MATERIAL on:\nglColor sets " + p.text("color_mode")
                                        : "GL_COLOR_MATERIAL off:\nlighting ignores glColor",
                 0, 0.98);
    glDisable(GL_COLOR_MATERIAL);
    // GL_COLOR_MATERIAL changed the material itself; reset what it may have tracked.
    const GLfloat none[4] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT, GL_EMISSION, none);
  }

  void draw_in_row(int i, const cglab::ParamValues& p) {
    const double aspect = scene_.aspect();
    scene_.draw_sphere(scene_.meshes.sphere(p.integer("slices")), {(i - 1) * 0.62 * aspect, 0, cglab::kSphereZ},
                       std::min(0.27 * aspect, 0.5));
  }

  // What sphere i of the row is, under it.
  void label_below(int i, const std::string& text) const {
    const cglab::SphereProbe& sphere = scene_.spheres().at(i);
    scene_.label(text, sphere.centre.x, sphere.centre.y - sphere.radius - 0.03);
  }
};

}  // namespace

CGLAB_DEMO(Materials)
