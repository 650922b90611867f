// soft_shadows — lecture 6.4 "Accumulation Buffer": "Weiche Schatten: durch unterschiedliche
// Interpretation der Position der Lichtquelle". Each of n images casts hard shadows from one point
// of a square area light (the jitter table scaled to the light's size); the n images are averaged
// with glAccum(GL_ACCUM, 1/n) and glAccum(GL_RETURN, 1.0). Where every point of the light is
// hidden the floor stays fully dark (umbra, Kernschatten); where only some are, it is darkened in
// proportion (penumbra, Halbschatten): ((n - k)·lit + k·shadowed)/n with k of n points hidden.
//
// One hard shadow is the planar projected shadow: the boxes flattened onto the floor y = 0 by the
// projection from the light point (shadow_matrix), drawn black with alpha kDarkness over the
// floor. The stencil buffer keeps each floor pixel from being darkened twice: the floor writes 1,
// each shadow polygon draws only where it is 1 and sets it to 0 (glStencilOp(GL_KEEP, GL_KEEP,
// GL_ZERO)). Without it ("stencil=off") a pixel is blended once per shadow polygon over it: twice
// under a box (its front and back faces), more where the shadows of both boxes overlap.
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "accum/jitter.h"
#include "accum/scene_kit.h"
#include "accum/shadow_scene.h"
#include "app/demo.h"
#include "reference/planar_shadow.h"

namespace {

using namespace cglab::soft_shadows;  // the floor, the boxes, the light's points, the camera, the labels

constexpr int kReferencePasses = 1024;  // a 32 x 32 grid over the light

class SoftShadows final : public cglab::accum::AccumScene {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "soft_shadows",
        .section = "6.4 Accumulation Buffer: weiche Schatten",
        .summary = "hard planar shadows from n points of an area light, averaged with glAccum: umbra and penumbra",
        .variants = {{"harter_schatten",
                      "a point light (size 0): one image, a hard shadow without penumbra",
                      {{"light_size", "0"}}},
                     {"weicher_schatten",
                      "an area light of side 1.5, 24 images (j24): umbra (Kernschatten) and penumbra "
                      "(Halbschatten), wider at the top of the post than at its foot",
                      {}},
                     {"wenige_lichtpunkte", "4 light points (j4): four overlapping hard shadows", {{"passes", "4"}}},
                     {"grosse_lichtquelle",
                      "side 3: a wider penumbra, a smaller umbra",
                      {{"light_size", "3"}, {"passes", "66"}}},
                     {"ohne_stencil",
                      "a point light without the stencil test: each shadowed pixel is blended once per shadow "
                      "polygon over it, twice (the box's faces towards and away from the light): 0.16 of the floor "
                      "colour instead of 0.4",
                      {{"light_size", "0"}, {"stencil", "off"}}}},
        .params = {ParamSpec::number("light_size", 1.5, 0, 4, "side of the square area light (0: a point)"),
                   ParamSpec::integral("passes", 24, 1, 1024,
                                       "light points: 1, 2, 3, 4, 8, 15, 24, 66 (Red Book tables) or a square k*k"),
                   ParamSpec::toggle("stencil", true, "the stencil test that darkens each floor pixel once"),
                   ParamSpec::toggle("labels", true, "the caption and the umbra/penumbra labels"),
                   cglab::accum::path_param()}};
  }

  // One image for a point light.
  static int passes(const cglab::ParamValues& p) { return p.num("light_size") > 0 ? p.integer("passes") : 1; }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n{.depth_bits = 24, .stencil_bits = 8};
    cglab::accum::add_needs(n, p, passes(p) > 1);
    return n;
  }

  void validate(const cglab::ParamValues& p) const override { cglab::accum::check_jitter_offsets(p.integer("passes")); }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const int n = passes(p);
    glClearColor(0.12f, 0.13f, 0.18f, 1);
    const std::vector<glm::dvec3> lights = light_points(n, p.num("light_size"));
    if (n == 1) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      draw_view(f, lights[0], p.on("stencil"));
    } else {
      accum_.use(f);
      glClearAccum(0, 0, 0, 0);
      glClear(GL_ACCUM_BUFFER_BIT);
      for (const glm::dvec3& light : lights) {  // one point of the area light per image
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        draw_view(f, light, p.on("stencil"));
        glAccum(GL_ACCUM, 1.0f / float(n));
      }
      glAccum(GL_RETURN, 1.0f);
    }
    passes_rendered_ = n;
    if (p.on("labels")) draw_labels(f, lights, p.num("light_size"));
  }

  // Error against 1024 light points (a 32x32 grid, emulated) for the default light of side 1.5.
  void bench(cglab::BenchRunner& runner) override {
    cglab::accum::bench_passes(
        runner, {.depth_bits = 24, .stencil_bits = 8, .accum_bits = 16},
        {.reference_passes = kReferencePasses, .settings = {{"labels", "off"}, {"light_size", "1.5"}}});
  }

 private:
  // One image: the floor (stencil 1), the hard shadows of the light point, the lit boxes.
  static void draw_view(const cglab::Frame& f, const glm::dvec3& light, bool stencil) {
    use_camera(f.width, f.height);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3fv(kFloor);
    glBegin(GL_QUADS);
    glVertex3d(-kFloorHalf, 0, -kFloorHalf);
    glVertex3d(-kFloorHalf, 0, kFloorHalf);
    glVertex3d(kFloorHalf, 0, kFloorHalf);
    glVertex3d(kFloorHalf, 0, -kFloorHalf);
    glEnd();
    // The shadows: on the floor (no depth test: they lie in its plane), once per pixel.
    glDisable(GL_DEPTH_TEST);
    if (!stencil) glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0, 0, 0, kDarkness);
    glPushMatrix();
    glMultMatrixd(glm::value_ptr(cglab::shadow::shadow_matrix(light)));
    for (const Box& box : kBoxes) draw_box(box, false);
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    // The boxes, lit by the light point.
    glEnable(GL_DEPTH_TEST);
    const GLfloat position[4] = {float(light.x), float(light.y), float(light.z), 1};
    const GLfloat ambient[4] = {0.45f, 0.45f, 0.45f, 1};  // the faces turned away
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    for (const Box& box : kBoxes) {
      glColor3f(box.r, box.g, box.b);
      draw_box(box, true);
    }
    glDisable(GL_LIGHTING);    // the next image's floor and shadows are unlit
    glDisable(GL_DEPTH_TEST);  // and the labels lie over the scene
  }
};

}  // namespace

CGLAB_DEMO(SoftShadows)
