// msaa — lecture "Szenen-Anti-Aliasing", Multisample Anti-Aliasing (MSAA): "SSAA rechnet komplette
// Rendering-Pipeline für alle Subpixel"; MSAA computes per-pixel work once per displayed pixel, not
// per sub-pixel, and stores coverage per sample. The slide's GLUT calls are
// glutInitDisplayMode(GLUT_MULTISAMPLE) and glEnable(GL_MULTISAMPLE).
//
// The test scene (reference/aa_test_scene.h) is drawn into a multisampled framebuffer object and
// resolved into the frame by glBlitFramebuffer (aa/multisample.h); framebuffer objects exist in every
// context, so this runs on OSMesa and EGL as in a window. target=default draws into a multisampled
// default framebuffer instead (a window's, as GLUT_MULTISAMPLE asks for; OSMesa has none), where the
// read-back resolves it. multisample=off is glDisable(GL_MULTISAMPLE): the samples of a pixel all get
// its centre's value, the picture of no anti-aliasing from the same buffer. More samples than
// GL_MAX_SAMPLES (4 on llvmpipe) is a runtime error naming both. samples=1 asks for no buffer.
// The metrics hold the lecture's point as numbers: samples passed (the occlusion query counts every
// covered sample) against fragment-shader invocations (GL_ARB_pipeline_statistics_query) per pixel.
#include <cstdio>
#include <string>

#include "aa/flat_scene.h"
#include "aa/multisample.h"
#include "aa/test_frame.h"
#include "app/demo.h"
#include "toolkit/readback.h"

namespace {

class Msaa final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "msaa",
            .section = "6 Szenen-Anti-Aliasing: Multisampling (MSAA)",
            .summary = "a multisampled framebuffer object resolved with glBlitFramebuffer; shading once per pixel",
            .variants = {{"ohne_anti_aliasing", "one sample per pixel (no multisample buffer)", {{"samples", "1"}}},
                         {"msaa_2",
                          "2 samples per pixel asked for; the caption names what GL made (GL_RENDERBUFFER_SAMPLES: "
                          "llvmpipe rounds 2 up to 4)",
                          {{"samples", "2"}}},
                         {"msaa_4", "4 samples per pixel, resolved by glBlitFramebuffer", {}},
                         {"multisample_disabled",
                          "the 4-sample buffer with glDisable(GL_MULTISAMPLE): every sample takes the pixel "
                          "centre's value, the staircase again",
                          {{"multisample", "off"}}}},
            .params = {ParamSpec::integral("samples", 4, 1, 32,
                                           "samples per pixel (1: none; more than GL_MAX_SAMPLES is an error)"),
                       ParamSpec::toggle("multisample", true, "glEnable(GL_MULTISAMPLE) while the scene is drawn"),
                       ParamSpec::choice("target", "fbo", {{"fbo", 0}, {"default", 1}},
                                         "fbo: a multisampled framebuffer object, resolved by glBlitFramebuffer; "
                                         "default: the window's multisampled framebuffer (GLUT_MULTISAMPLE)"),
                       ParamSpec::toggle("labels", true, "the caption with the measured samples and invocations")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    if (p.text("target") == "default" && p.integer("samples") > 1) n.samples = p.integer("samples");
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const int samples = p.integer("samples");
    const bool multisample = p.on("multisample");
    const cglab::aa::FlatScene& scene = frames_.scene(f.width, f.height);
    via_fbo_ = samples > 1 && p.text("target") == "fbo";
    if (via_fbo_) {
      msaa_.render(f.width, f.height, samples, multisample, [&] { cglab::aa::draw_flat_scene(scene); });
    } else {
      if (samples > 1) cglab::aa::check_samples(samples);
      if (multisample) {
        glEnable(GL_MULTISAMPLE);
      } else {
        glDisable(GL_MULTISAMPLE);
      }
      direct_.begin();
      cglab::aa::draw_flat_scene(scene);
      direct_.end();
      glEnable(GL_MULTISAMPLE);
    }
    samples_ = via_fbo_ ? msaa_.samples() : std::max(1, f.framebuffer.samples);
    frame_ = cglab::read_frame(f.width, f.height);  // before the caption: what the error metrics see
    if (p.on("labels")) cglab::aa::draw_caption(f, caption(f, multisample));
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::aa::WorkCounter& work = via_fbo_ ? msaa_.work() : direct_;
    const double polygon_pixels = frames_.polygon_pixels(f.width, f.height);
    cglab::Metrics m{{"samples", samples_},
                     {"max_samples", cglab::aa::max_samples()},
                     {"memory_bytes", via_fbo_ ? double(msaa_.bytes()) : 0.0},
                     {"samples_passed", double(work.samples_passed())},
                     {"shader_invocations", double(work.shader_invocations())},
                     {"polygon_pixels", polygon_pixels},
                     {"samples_per_polygon_pixel", double(work.samples_passed()) / polygon_pixels},
                     {"invocations_per_polygon_pixel", double(work.shader_invocations()) / polygon_pixels}};
    const cglab::Metrics error = frames_.error_metrics(frame_);
    m.insert(m.end(), error.begin(), error.end());
    return m;
  }

 private:
  std::string caption(const cglab::Frame& f, bool multisample) {
    const cglab::aa::WorkCounter& work = via_fbo_ ? msaa_.work() : direct_;
    const double polygon_pixels = frames_.polygon_pixels(f.width, f.height);
    char line[200];
    if (samples_ == 1) return "Ohne Anti-Aliasing: 1 Abtastwert pro Pixel";
    const std::string asked =
        f.params.integer("samples") == samples_ ? "" : " (" + std::to_string(f.params.integer("samples")) + " verl.)";
    std::snprintf(line, sizeof line, "MSAA %d%s%s: %.1f Samples, %.1f Shader/Pixel", samples_, asked.c_str(),
                  multisample ? "" : " aus", double(work.samples_passed()) / polygon_pixels,
                  double(work.shader_invocations()) / polygon_pixels);
    return line;
  }

  cglab::aa::TestFrame frames_;
  cglab::aa::MultisampleTarget msaa_;
  cglab::aa::WorkCounter direct_;
  cglab::Image frame_;
  bool via_fbo_ = false;
  int samples_ = 1;
};

}  // namespace

CGLAB_DEMO(Msaa)
