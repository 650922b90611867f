// misreading_demo — not a lecture demo and not in the demo list: a demo with deliberate programming
// errors for the CLI tests. Its draw() reads a parameter it never declared, or one as the wrong
// kind, and one variant's preset names a parameter that does not exist. Each must end as an
// internal error (exit 1), never as the user's usage error.
#include "app/demo.h"

namespace {

class MisreadingDemo final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "misreading_demo",
        .section = "none (a test fixture)",
        .summary = "programming errors inside a demo",
        .variants = {{"reads_correctly", "clears to the grey of `level`", {}},
                     {"reads_undeclared", "draw() reads `levle`", {{"mistake", "undeclared"}}},
                     {"reads_wrong_kind", "draw() reads the number `level` as a toggle", {{"mistake", "wrong_kind"}}},
                     {"broken_preset", "the preset names `levle`", {{"levle", "1"}}}},
        .params = {ParamSpec::number("level", 0.5, 0, 1, "grey level of the frame"),
                   ParamSpec::choice("mistake", "none", {{"none", 0}, {"undeclared", 1}, {"wrong_kind", 2}},
                                     "which mistake draw() makes")}};
  }
  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {}; }
  void draw(const cglab::Frame& f) override {
    const std::string& mistake = f.params.text("mistake");
    float level = float(f.params.num("level"));
    if (mistake == "undeclared") level = float(f.params.num("levle"));
    if (mistake == "wrong_kind") level = f.params.on("level") ? 1.0f : 0.0f;
    glClearColor(level, level, level, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
};

}  // namespace

CGLAB_DEMO(MisreadingDemo)
