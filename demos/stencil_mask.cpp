// stencil_mask — lecture 6.3 "Stencil Buffer": a 1-bit stencil (two states) masks the region that
// is drawn. The slide's three pictures are the variants: the colour buffer without the stencil
// test, the stencil buffer made visible, the colour buffer with the stencil test.
//
// Pass 1 writes a star into the stencil buffer (colour writes off). Pass 2 draws the scene through
// glStencilFunc(func, ref, mask) and glStencilOp(sfail, dpfail, dppass). (The slide writes the
// second argument as "dppass"; GL calls it dpfail: stencil test passed, depth test failed.)
// With depth_test=on the triangle hides part of the disc, so dpfail has fragments to act on.
#include "app/demo.h"
#include "toolkit/gl_enums.h"
#include "toolkit/readback.h"
#include "toolkit/shapes.h"
#include "toolkit/view.h"

namespace {

// The scene the mask is applied to. glOrtho looks down -z, so a larger z is nearer.
void draw_scene(float aspect) {
  // Background: a colour ramp, farthest. Two triangles, not one GL_QUADS quad: with four different
  // corner colours the ramp depends on the diagonal a quad is split along, which GL leaves to the
  // implementation (softpipe and llvmpipe split differently, up to 10 LSB apart).
  const float corner[4][2] = {{-aspect, -1}, {aspect, -1}, {aspect, 1}, {-aspect, 1}};
  const float colour[4][3] = {
      {0.10f, 0.20f, 0.60f}, {0.10f, 0.60f, 0.50f}, {0.90f, 0.80f, 0.30f}, {0.80f, 0.30f, 0.40f}};
  glBegin(GL_TRIANGLES);
  for (int i : {0, 1, 2, 0, 2, 3}) {
    glColor3fv(colour[i]);
    glVertex3f(corner[i][0], corner[i][1], -0.9f);
  }
  glEnd();
  glColor3f(0.95f, 0.35f, 0.10f);  // triangle, nearer (z 0.5), drawn first
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.75f, -0.70f, 0.5f);
  glVertex3f(0.35f, -0.70f, 0.5f);
  glVertex3f(-0.20f, 0.35f, 0.5f);
  glEnd();
  // Disc, farther (z 0), drawn after the triangle: without the depth test (the default, and the
  // slide's three pictures) it covers the triangle where they overlap; with depth_test=on the
  // triangle hides that part of the disc.
  glColor3f(0.20f, 0.85f, 0.30f);
  cglab::shapes::disc({0.25f, 0.10f, 0.0f}, 0.55f, 48);
}

class StencilMask final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "stencil_mask",
            .section = "6.3 Stencil Buffer",
            .summary = "a star written into a 1-bit stencil buffer masks the scene",
            .variants =
                {{"color_without_stencil", "the colour buffer without the stencil test", {{"stencil_test", "off"}}},
                 {"stencil_buffer", "the stencil buffer made visible: white where it holds 1", {{"view", "stencil"}}},
                 {"color_with_stencil", "the colour buffer with the stencil test: only the star shows the scene", {}}},
            .params = {
                ParamSpec::toggle("stencil_test", true, "glEnable(GL_STENCIL_TEST) for the scene pass"),
                ParamSpec::choice("view", "color", {{"color", 0}, {"stencil", 1}},
                                  "show the colour buffer or the stencil buffer after the scene pass"),
                ParamSpec::choice("func", "equal", cglab::stencil_funcs(), "glStencilFunc comparison"),
                ParamSpec::integral("ref", 1, 0, 1, "glStencilFunc reference value (1 bit)"),
                ParamSpec::integral("mask", 1, 0, 1, "glStencilFunc mask (1 bit)"),
                ParamSpec::choice("sfail", "keep", cglab::stencil_ops(), "glStencilOp: stencil test failed"),
                ParamSpec::choice("dpfail", "keep", cglab::stencil_ops(), "glStencilOp: stencil passed, depth failed"),
                ParamSpec::choice("dppass", "keep", cglab::stencil_ops(), "glStencilOp: stencil and depth passed"),
                ParamSpec::toggle("depth_test", false, "glEnable(GL_DEPTH_TEST) for the scene (needs a depth buffer)"),
                ParamSpec::number("star_radius", 0.85, 0.1, 1.0, "size of the stencil star")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    n.stencil_bits = 8;  // the smallest stencil any backend offers; the demo uses bit 0 only
    n.depth_bits = p.on("depth_test") ? 24 : 0;
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const float aspect = float(f.width) / float(f.height);
    cglab::use_aspect_ortho(f.width, f.height);

    // Pass 1: the mask. Only the stencil buffer is written: 1 inside the star, 0 elsewhere.
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0x1);  // one bit: the lecture's two states
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0x1);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    cglab::shapes::star(float(p.num("star_radius")));
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    // Pass 2: the scene, drawn where glStencilFunc lets it through; glStencilOp updates the mask.
    if (p.on("stencil_test")) {
      glEnable(GL_STENCIL_TEST);
    } else {
      glDisable(GL_STENCIL_TEST);
    }
    glStencilFunc(GLenum(p.choice_value("func")), p.integer("ref"), GLuint(p.integer("mask")));
    glStencilOp(GLenum(p.choice_value("sfail")), GLenum(p.choice_value("dpfail")), GLenum(p.choice_value("dppass")));
    if (p.on("depth_test")) glEnable(GL_DEPTH_TEST);
    draw_scene(aspect);
    glDisable(GL_DEPTH_TEST);

    if (p.text("view") == "stencil") {
      // The stencil buffer made visible: white where bit 0 is 1, black where it is 0.
      glClear(GL_COLOR_BUFFER_BIT);
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_EQUAL, 1, 0x1);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      glColor3f(1, 1, 1);
      cglab::shapes::fill_viewport();
    }
    glDisable(GL_STENCIL_TEST);
    glStencilMask(~0u);
  }

  // The share of pixels whose stencil bit 0 is set, read back from the real stencil buffer.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const std::vector<std::uint8_t> stencil = cglab::read_stencil(f.width, f.height).values;
    size_t ones = 0;
    for (std::uint8_t s : stencil) ones += s & 1;
    return {{"stencil_ones_fraction", double(ones) / double(stencil.size())}};
  }

  // What asking for buffers the scene does not use costs: the same frame with stencil only,
  // depth+stencil, depth+stencil+accumulation (where the backend has one) and 4 samples.
  void bench(cglab::BenchRunner& runner) override {
    const cglab::BenchSample reference = runner.measure({});
    runner.row("framebuffer", "stencil8", reference, reference.image);
    cglab::FramebufferNeeds depth_stencil{.depth_bits = 24, .stencil_bits = 8};
    runner.row("framebuffer", "depth24+stencil8", runner.measure({}, &depth_stencil), reference.image);
    cglab::FramebufferNeeds with_accum{.depth_bits = 24, .stencil_bits = 8, .accum_bits = 16};
    if (runner.backend_offers(with_accum)) {
      runner.row("framebuffer", "depth24+stencil8+accum16", runner.measure({}, &with_accum), reference.image);
    }
    cglab::FramebufferNeeds multisampled{.depth_bits = 24, .stencil_bits = 8, .samples = 4};
    if (runner.backend_offers(multisampled)) {
      runner.row("framebuffer", "depth24+stencil8+4samples", runner.measure({}, &multisampled), reference.image);
    }
  }
};

}  // namespace

CGLAB_DEMO(StencilMask)
