// ssaa — lecture "Szenen-Anti-Aliasing", Supersampling Anti-Aliasing (SSAA): "Rastern in 2-fach
// (4-fach, 8-fach) höherer Auflösung als für Viewport erforderlich", "pro Pixel 2x2 / 4x4 / 8x8
// Subpixel, die voll gerendert werden", the pixel the mean of its sub-pixels; "erfordert 4-fachen
// (16-fachen, 64-fachen) Speicher und 4-fache (16-fache, 64-fache) Rechenleistung".
//
// The test scene (reference/aa_test_scene.h: edges at many angles, a Siemens star, a near-horizontal
// edge, a sliver) is drawn into a framebuffer object of factor·W × factor·H (aa/supersample.h) and
// averaged block by block. The metrics measure the lecture's claim: the bytes GL allocated for the
// sub-pixels, and the fragments shaded, counted by an occlusion query and, where the context has
// GL_ARB_pipeline_statistics_query, by the fragment-shader invocations; each against one pixel per
// pixel. factor=1 draws straight into the frame and asks for no buffer of its own.
#include <cstdio>
#include <string>

#include "aa/flat_scene.h"
#include "aa/supersample.h"
#include "aa/test_frame.h"
#include "app/demo.h"
#include "toolkit/readback.h"

namespace {

class Ssaa final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "ssaa",
        .section = "6 Szenen-Anti-Aliasing: Supersampling (SSAA)",
        .summary = "the scene at factor x factor sub-pixels per pixel in a framebuffer object, each block averaged",
        .variants = {{"ohne_anti_aliasing",
                      "one sample per pixel: every edge a staircase, the star's centre "
                      "and the sliver break up (no framebuffer object)",
                      {{"factor", "1"}}},
                     {"ssaa_2x2", "2x2 sub-pixels per pixel: 4 times the memory and the fragments", {}},
                     {"ssaa_4x4", "4x4 sub-pixels per pixel: 16 times the memory and the fragments", {{"factor", "4"}}},
                     {"ssaa_8x8",
                      "8x8 sub-pixels per pixel: 64 times the memory and the fragments",
                      {{"factor", "8"}}}},
        .params = {ParamSpec::integral("factor", 2, 1, 8, "sub-pixels per pixel along each axis (1: no supersampling)"),
                   ParamSpec::toggle("labels", true, "the caption with the measured memory and fragments")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {}; }

  void draw(const cglab::Frame& f) override {
    const int factor = f.params.integer("factor");
    const cglab::aa::FlatScene& scene = frames_.scene(f.width, f.height);
    if (factor == 1) {
      direct_.begin();
      cglab::aa::draw_flat_scene(scene);
      direct_.end();
    } else {
      ssaa_.render(f.width, f.height, factor, [&] { cglab::aa::draw_flat_scene(scene); });
    }
    factor_ = factor;
    frame_ = cglab::read_frame(f.width, f.height);  // before the caption: what the error metrics see
    if (f.params.on("labels")) cglab::aa::draw_caption(f, caption(f));
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    const double pixels = double(f.width) * f.height;
    const cglab::aa::WorkCounter& work = factor_ == 1 ? direct_ : ssaa_.work();
    const double bytes = factor_ == 1 ? 0.0 : double(ssaa_.bytes());
    cglab::Metrics m{
        {"factor", factor_},
        {"subpixels_per_pixel", factor_ * factor_},
        {"memory_bytes", bytes},
        {"memory_bytes_per_pixel", bytes / pixels},
        {"samples_passed", double(work.samples_passed())},
        {"samples_passed_per_pixel", double(work.samples_passed()) / pixels},
        {"shader_invocations", double(work.shader_invocations())},
        {"shader_invocations_per_pixel", double(work.shader_invocations()) / pixels},
        {"polygon_pixels", frames_.polygon_pixels(f.width, f.height)},
        {"samples_per_polygon_pixel", double(work.samples_passed()) / frames_.polygon_pixels(f.width, f.height)}};
    const cglab::Metrics error = frames_.error_metrics(frame_);
    m.insert(m.end(), error.begin(), error.end());
    return m;
  }

 private:
  std::string caption(const cglab::Frame& f) {
    if (factor_ == 1) return "Ohne Anti-Aliasing: 1 Abtastwert pro Pixel";
    char line[160];
    const double per_pixel = double(ssaa_.work().samples_passed()) / frames_.polygon_pixels(f.width, f.height);
    std::snprintf(line, sizeof line, "SSAA %dx%d: %.1f MiB, %.1fx Fragmente", factor_, factor_,
                  double(ssaa_.bytes()) / (1 << 20), per_pixel);
    return line;
  }

  cglab::aa::TestFrame frames_;
  cglab::aa::Supersampler ssaa_;
  cglab::aa::WorkCounter direct_;  // the fragments of factor 1
  cglab::Image frame_;
  int factor_ = 1;
};

}  // namespace

CGLAB_DEMO(Ssaa)
