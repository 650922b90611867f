// leaky_demo — not a lecture demo and not in the demo list: a fixture for the state-leak test's
// proof that it can fail. Two of its variants leave GL state behind on purpose (blending on, the
// modelview matrix moved); with the frame runner's bracket switched off, the square drawn after
// them changes, and the state-leak check must say so.
#include "app/demo.h"

namespace {

// Two grey squares that overlap in the middle: with blending on, the overlap comes out brighter.
void draw_squares() {
  glColor3f(0.4f, 0.4f, 0.4f);
  glRectf(-0.6f, -0.6f, 0.2f, 0.2f);
  glRectf(-0.2f, -0.2f, 0.6f, 0.6f);
}

class LeakyDemo final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "leaky_demo",
        .section = "none (a test fixture)",
        .summary = "GL state left behind on purpose",
        .variants = {{"square", "two grey squares overlapping", {}},
                     {"leaves_blending_on",
                      "adds the squares up (a brighter overlap) and leaves blending on",
                      {{"leak", "blending"}}},
                     {"leaves_the_matrix_moved", "moves the modelview matrix and leaves it so", {{"leak", "matrix"}}}},
        .params = {ParamSpec::choice("leak", "none", {{"none", 0}, {"blending", 1}, {"matrix", 2}},
                                     "the state draw() leaves behind")}};
  }
  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {}; }
  void draw(const cglab::Frame& f) override {
    const std::string& leak = f.params.text("leak");
    if (leak == "blending") {
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ONE);
    }
    if (leak == "matrix") glTranslatef(0.25f, 0, 0);  // without glLoadIdentity or glPushMatrix
    draw_squares();
  }
};

}  // namespace

CGLAB_DEMO(LeakyDemo)
