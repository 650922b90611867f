// fragment_tests — lecture 6 "Abfolge der Testoperationen": every fragment meets, in this order,
// 1. the scissor test, 2. the alpha test, 3. the stencil test, 4. the depth test, 5. blending,
// 6. dithering. A fragment a stage rejects never reaches the later stages.
//
// The probe, an orange bar whose alpha rises from 0 (left) to 1 (right), is drawn through all six
// stages over a checkerboard and behind a nearer blue occluder. Its stencil operation is GL_INCR
// for all three cases, so the stencil view counts exactly the fragments that reached the stencil
// test. That count is the only trace a rejected fragment leaves, so the order shows only around
// the stencil test (the *_stencil variants):
// - scissor before stencil: outside the scissor box (yellow outline) the stencil stays 0;
// - alpha before stencil: the transparent left end (alpha <= alpha_ref) leaves the stencil at 0;
// - stencil before depth: the fragments behind the occluder fail the depth test, but they did
//   reach the stencil test (dpfail = INCR counts them); where the stencil stripe (stored 1) fails
//   glStencilFunc(GL_EQUAL, 0, 0xFF), no colour is drawn, but sfail = INCR counts there too.
// Three adjacent pairs no picture can show. Scissor and alpha test only discard, so either order
// discards the same fragments. Depth test and blending: a fragment that fails the depth test is
// not written, blended or not, and blending does not change its depth, so either order writes the
// same pixels; the colour pictures show what the depth test does (the occluder stays pure blue,
// without it the probe blends over it), not the order. Dithering (on by default in GL) comes last;
// Mesa's 8-bit-per-channel buffers do not dither, so here it changes no pixel (dither=off renders
// the same bytes) and its place after blending cannot be seen.
#include "app/demo.h"
#include "toolkit/readback.h"
#include "toolkit/shapes.h"
#include "toolkit/stencil_view.h"
#include "toolkit/view.h"

namespace {

// The probe in NDC: the alpha test rejects its left end, the stripe and the occluder cross it,
// the scissor box cuts its top and its right end.
constexpr float kProbeLeft = -0.9f, kProbeRight = 0.9f, kProbeHalfHeight = 0.5f;
constexpr float kStripeLeft = -0.3f, kStripeRight = -0.1f;
constexpr float kOccluderLeft = 0.2f, kOccluderRight = 0.5f;
constexpr float kScissorRight = 0.75f, kScissorTop = 0.3f;  // the box reaches the left and lower edges

void draw_checkerboard(float aspect, float z) {
  constexpr int kTiles = 8;
  const float tile = 2.0f / kTiles;
  glBegin(GL_QUADS);
  for (int j = 0; j < kTiles; ++j) {
    for (int i = 0; i < kTiles * 2; ++i) {
      const float x = -aspect + i * tile;
      if (x >= aspect) break;
      const float y = -1 + j * tile;
      if ((i + j) % 2 == 0) {
        glColor3f(0.30f, 0.55f, 0.55f);
      } else {
        glColor3f(0.85f, 0.82f, 0.70f);
      }
      glVertex3f(x, y, z);
      glVertex3f(x + tile, y, z);
      glVertex3f(x + tile, y + tile, z);
      glVertex3f(x, y + tile, z);
    }
  }
  glEnd();
}

// The occluder, nearer than the probe.
void draw_occluder() { cglab::shapes::rect(kOccluderLeft, -0.8f, kOccluderRight, 0.8f, 0.5f); }

// Orange, alpha from 0 at the left end to 1 at the right end (interpolated per fragment).
void draw_probe(float z) {
  glBegin(GL_QUADS);
  glColor4f(1.0f, 0.45f, 0.05f, 0.0f);
  glVertex3f(kProbeLeft, -kProbeHalfHeight, z);
  glColor4f(1.0f, 0.45f, 0.05f, 1.0f);
  glVertex3f(kProbeRight, -kProbeHalfHeight, z);
  glVertex3f(kProbeRight, kProbeHalfHeight, z);
  glColor4f(1.0f, 0.45f, 0.05f, 0.0f);
  glVertex3f(kProbeLeft, kProbeHalfHeight, z);
  glEnd();
}

// The scissor box's inner edges (its top row and right column, two pixels wide), in pixels.
void draw_scissor_outline(int width, int height, int right, int top) {
  cglab::use_pixel_ortho(width, height);
  glColor3f(1.0f, 0.9f, 0.1f);
  glRecti(0, top - 2, right, top);
  glRecti(right - 2, 0, right, top);
}

class FragmentTests final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "fragment_tests",
        .section = "6 Abfolge der Testoperationen",
        .summary =
            "scissor, alpha, stencil, depth test, blending, dithering: the stencil counts show which stages come "
            "before the stencil test and that the depth test comes after it",
        .variants =
            {{"all_stages",
              "all six stages: clipped by the scissor box, the left end alpha-tested away, a gap at "
              "the stencil stripe, hidden unblended behind the occluder",
              {}},
             {"all_stages_stencil",
              "the stencil counts: only fragments inside the scissor box that passed the "
              "alpha test reached the stencil test, also those behind the occluder",
              {{"view", "stencil"}}},
             {"no_alpha_test_stencil",
              "without the alpha test the transparent left end reaches the stencil test too",
              {{"view", "stencil"}, {"alpha_test", "off"}}},
             {"no_depth_test", "without the depth test the probe blends over the occluder", {{"depth_test", "off"}}},
             {"no_scissor_test", "without the scissor test the whole probe is drawn", {{"scissor_test", "off"}}},
             {"no_stencil_test",
              "without the stencil test the stripe no longer cuts the probe",
              {{"stencil_test", "off"}}},
             {"no_blend", "without blending every fragment that passed is opaque orange", {{"blend", "off"}}}},
        .params = {
            ParamSpec::choice(
                "view", "color", {{"color", 0}, {"stencil", 1}},
                "the colour buffer, or the stencil counts (0 black, 1 grey, 2 white; the occluder outlined in blue)"),
            ParamSpec::toggle("scissor_test", true, "1. glEnable(GL_SCISSOR_TEST): the yellow box"),
            ParamSpec::toggle("alpha_test", true, "2. glEnable(GL_ALPHA_TEST) with glAlphaFunc(GL_GREATER, alpha_ref)"),
            ParamSpec::number("alpha_ref", 0.25, 0, 1,
                              "glAlphaFunc reference: fragments with alpha <= it are rejected"),
            ParamSpec::toggle("stencil_test", true, "3. glEnable(GL_STENCIL_TEST): EQUAL 0 fails on the stripe"),
            ParamSpec::toggle("depth_test", true, "4. glEnable(GL_DEPTH_TEST): the occluder is nearer"),
            ParamSpec::toggle("blend", true, "5. glEnable(GL_BLEND) with SRC_ALPHA, ONE_MINUS_SRC_ALPHA"),
            ParamSpec::toggle("dither", true,
                              "6. glEnable(GL_DITHER) (GL's default; no effect on 8-bit Mesa buffers)")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override {
    cglab::FramebufferNeeds n;
    n.depth_bits = 24;
    n.stencil_bits = 8;
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const float aspect = float(f.width) / float(f.height);
    cglab::use_aspect_ortho(f.width, f.height);  // a larger z is nearer
    const bool depth_test = p.on("depth_test");

    // The scene the probe meets: background (far), the stencil stripe, the occluder (near).
    if (depth_test) glEnable(GL_DEPTH_TEST);
    draw_checkerboard(aspect, -0.9f);
    glEnable(GL_STENCIL_TEST);  // the stripe only writes the stencil buffer
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glRectf(kStripeLeft, -1, kStripeRight, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glColor3f(0.15f, 0.25f, 0.85f);
    draw_occluder();

    // The probe through the six stages, in the lecture's order.
    const int scissor_right = int(float(f.width) * (kScissorRight / aspect + 1) / 2 + 0.5f);
    const int scissor_top = int(float(f.height) * (kScissorTop + 1) / 2 + 0.5f);
    if (p.on("scissor_test")) {  // 1.
      glEnable(GL_SCISSOR_TEST);
      glScissor(0, 0, scissor_right, scissor_top);
    }
    if (p.on("alpha_test")) {  // 2.
      glEnable(GL_ALPHA_TEST);
      glAlphaFunc(GL_GREATER, float(p.num("alpha_ref")));
    }
    if (p.on("stencil_test")) {  // 3. every fragment that gets here counts, whatever the outcome
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_EQUAL, 0, 0xFF);
      glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    }
    // 4. the depth test is on (or off) since the background
    if (p.on("blend")) {  // 5.
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    if (p.on("dither")) {  // 6.
      glEnable(GL_DITHER);
    } else {
      glDisable(GL_DITHER);
    }
    draw_probe(0.0f);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_DITHER);

    if (p.text("view") == "stencil") {
      cglab::stencil::draw_stencil_values(2);
      glColor3f(0.15f, 0.25f, 0.85f);  // where the occluder is: its outline
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glLineWidth(2);
      draw_occluder();
      glLineWidth(1);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    if (p.on("scissor_test")) draw_scissor_outline(f.width, f.height, scissor_right, scissor_top);
  }

  // How many pixels hold each count: 0 (no fragment reached the stencil test), 1, 2 (the stripe).
  cglab::Metrics metrics(const cglab::Frame& f) override {
    double count[3] = {0, 0, 0};
    for (std::uint8_t s : cglab::read_stencil(f.width, f.height).values) count[s < 2 ? s : 2] += 1;
    return {
        {"pixels_with_stencil_0", count[0]}, {"pixels_with_stencil_1", count[1]}, {"pixels_with_stencil_2", count[2]}};
  }
};

}  // namespace

CGLAB_DEMO(FragmentTests)
