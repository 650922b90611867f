// phong_vs_blinn — lecture 7.2 "Blinn-Reflexionsmodell": instead of r = 2(l.N)N - l, Blinn uses
// the halfway vector h = (l + a) / |l + a| and I_s = I_in k_s (h.N)^S. "Betrag des Winkels
// zwischen N und h ist nur halb so gross wie zwischen r und a - Loesung: um gleiches Ergebnis zu
// erzielen Exponent S erhoehen." The slide's three pictures side by side: Phong (r.a)^S, Blinn
// (h.N)^S with the same S (a wider highlight), Blinn with blinn_factor * S. The exercise: "Worin
// liegt der Unterschied zwischen Phong- und Blinn-Reflexionsmodell?"
//
// How much higher? For a headlight the angles are exactly 1:2 and cos(x)^S ~ exp(-S x^2/2), so
// S' = 4S. The metrics measure it: best_blinn_factor fits S' to this light direction (CPU,
// lighting_model.h), and the frame's Blinn spheres are compared, pixel by pixel, with the Phong
// reference of the first sphere. --bench sweeps blinn_factor against a Phong render. Both terms need the per-pixel
// shader: fixed-function GL computes only Blinn's, so this demo always draws per pixel.
#include <sstream>

#include "core/errors.h"
#include "lighting/lit_demo.h"
#include "toolkit/readback.h"

namespace {

class PhongVsBlinn final : public cglab::LitDemo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "phong_vs_blinn",
            .section = "7.2 Blinn-Reflexionsmodell",
            .summary = "Phong (r.a)^S, Blinn (h.N)^S with the same S, Blinn with a higher exponent (about 4 S)",
            .variants = {{"three_spheres", "Phong S = 16 | Blinn S = 16 | Blinn S = 64", {}},
                         {"oblique_light",
                          "light from the side: no exponent matches exactly; Phong's highlight is more elongated "
                          "than Blinn's",
                          {{"light_x", "-2.5"}, {"light_y", "0.4"}}},
                         {"sharp_highlight", "Phong S = 32 | Blinn S = 32 | Blinn S = 128", {{"shininess", "32"}}}},
            .params = {
                ParamSpec::choice("view", "three", {{"three", 0}, {"phong", 1}, {"blinn", 2}},
                                  "three: Phong, Blinn, Blinn x factor; phong or blinn (x factor): one large sphere"),
                ParamSpec::number("shininess", 16, 1, 128, "S of the Phong sphere and the first Blinn sphere"),
                ParamSpec::number("blinn_factor", 4, 1, 8, "the third sphere's exponent is blinn_factor * S (<= 128)"),
                ParamSpec::number("diffuse", 0.35, 0, 1, "k_d, grey: glMaterial GL_AMBIENT_AND_DIFFUSE"),
                ParamSpec::number("light_x", -0.5, -3, 3, "direction to the light (x, y, 1), w = 0"),
                ParamSpec::number("light_y", 0.5, -3, 3, "direction to the light (x, y, 1), w = 0"),
                cglab::slices_param(64)}};
  }

  void validate(const cglab::ParamValues& p) const override {
    if (p.num("shininess") * p.num("blinn_factor") > 128) {
      throw cglab::UsageError("shininess * blinn_factor must be <= 128 (GL_SHININESS accepts 0..128)");
    }
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    scene_.begin(f);

    const GLfloat direction[4] = {GLfloat(p.num("light_x")), GLfloat(p.num("light_y")), 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, direction);
    // I_in of the specular term below 1, so that no highlight clips to white: a pixel is at most the
    // scene's ambient 0.2 k_d + k_d + this, 0.07 + 0.35 + 0.55 = 0.97 at the default k_d, whatever
    // the light's direction (saturated_pixels is 0 in every variant; GL's default would be 1).
    const GLfloat light_specular[4] = {0.55f, 0.55f, 0.55f, 1};
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    const GLfloat kd = GLfloat(p.num("diffuse"));
    const GLfloat diffuse[4] = {kd, kd, kd, 1}, white[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);

    using Term = cglab::lighting::SpecularTerm;
    const double S = p.num("shininess"), higher = S * p.num("blinn_factor");
    std::vector<std::pair<Term, double>> row;  // the specular term and exponent of each sphere
    if (p.text("view") == "three") {
      row = {{Term::phong, S}, {Term::blinn, S}, {Term::blinn, higher}};
    } else if (p.text("view") == "phong") {
      row = {{Term::phong, S}};
    } else {
      row = {{Term::blinn, higher}};
    }
    const cglab::Mesh& sphere = scene_.meshes.sphere(p.integer("slices"));
    const double dx = 2 * scene_.aspect() / 3;
    const double radius = row.size() == 1 ? 0.8 : std::min(0.42 * dx, 0.6);
    for (size_t i = 0; i < row.size(); ++i) {
      const auto [term, exponent] = row[i];
      glMaterialf(GL_FRONT, GL_SHININESS, GLfloat(exponent));
      scene_.shading.use(term);
      const double x = row.size() == 1 ? 0 : (double(i) - 1) * dx;
      scene_.draw_sphere(sphere, {x, 0, cglab::kSphereZ}, radius);
      // The slide's captions; not in the one-sphere views, which the bench compares whole.
      if (row.size() == 3) {
        std::ostringstream caption;
        caption << (term == Term::phong ? "Phong" : "Blinn") << "\nS = " << exponent;
        scene_.label(caption.str(), x, -radius - 0.03);
      }
    }
    scene_.shading.end();
    if (row.size() == 3) scene_.label("Phong: (r·a)^S    Blinn: (h·N)^S", 0, 0.98);
    scene_.end();
  }

  // The exponent that matches best for this light (CPU fit), and each Blinn sphere's pixels
  // against the Phong reference: the difference the eye sees.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const glm::dvec3 light(p.num("light_x"), p.num("light_y"), 1);
    const cglab::lighting::ExponentFit fit = cglab::lighting::fit_blinn_exponent(p.num("shininess"), light, 200);
    cglab::Metrics m = LitDemo::metrics(f);
    m.emplace_back("best_blinn_factor", fit.blinn_exponent / p.num("shininess"));
    m.emplace_back("best_blinn_max_error_lsb", fit.error.max * 255);
    const std::vector<cglab::SphereProbe>& spheres = scene_.spheres();
    if (spheres.size() == 3) {
      const cglab::Image frame = cglab::read_frame(f.width, f.height);
      m.emplace_back("same_exponent_vs_phong_rms_lsb", rms_against_phong(frame, spheres[1]));
      m.emplace_back("higher_exponent_vs_phong_rms_lsb", rms_against_phong(frame, spheres[2]));
    }
    return m;
  }

  // The exponent sweep: one large Blinn sphere per factor against one large Phong sphere (the
  // error column is smallest near factor 4), then the tessellation of the Phong render.
  void bench(cglab::BenchRunner& runner) override {
    const cglab::BenchSample phong_render = runner.measure({{"view", "phong"}, {"shininess", "16"}});
    for (const char* factor : {"1", "2", "3", "3.5", "4", "4.5", "5", "6", "8"}) {
      runner.row("blinn_factor_vs_phong_s16", factor,
                 runner.measure({{"view", "blinn"}, {"shininess", "16"}, {"blinn_factor", factor}}),
                 phong_render.image);
    }
    const cglab::BenchSample finest = runner.measure({{"slices", "256"}});
    for (const char* slices : {"8", "16", "32", "64", "128"}) {
      runner.row("per_pixel_slices", slices, runner.measure({{"slices", slices}}), finest.image);
    }
  }

 private:
  // A Blinn sphere's pixels against the reference of the Phong sphere's term and exponent.
  double rms_against_phong(const cglab::Image& frame, cglab::SphereProbe blinn_sphere) const {
    blinn_sphere.state.specular_term = cglab::lighting::SpecularTerm::phong;
    blinn_sphere.state.front.shininess = scene_.spheres()[0].state.front.shininess;
    return cglab::sphere_reference_error(frame, scene_.view(), {blinn_sphere}, 0.9).rms_lsb;
  }
};

}  // namespace

CGLAB_DEMO(PhongVsBlinn)
