// aa — lecture "Szenen-Anti-Aliasing" and 6.4 "Szenen-Anti-Aliasing per Accumulation Buffer": every
// technique on the one test scene (reference/aa_test_scene.h), against its exact box-filtered image
// (reference/box_filter.h, computed on the CPU), so that their error and their cost can be set side
// by side — `make bench` sweeps them all into out/bench/aa.csv and out/bench/aa.png.
//
// Techniques: none (one sample per pixel); accumulation (n images moved by the Red Book's jitter
// offsets, glAccum(GL_ACCUM, 1/n), glAccum(GL_RETURN, 1): common/accum as accum_aa uses it); SSAA
// (factor x factor sub-pixels, aa/supersample.h); MSAA (a multisampled framebuffer object resolved
// by glBlitFramebuffer, aa/multisample.h); post-rendering AA (aa/post_filter.h, FXAA 3.11's
// thresholds); MSAA followed by post-rendering AA; and the exact image itself, drawn back.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "aa/flat_scene.h"
#include "aa/multisample.h"
#include "aa/post_filter.h"
#include "aa/supersample.h"
#include "aa/test_frame.h"
#include "accum/accum_buffer.h"
#include "accum/jitter.h"
#include "app/demo.h"
#include "toolkit/readback.h"

namespace {

class SceneAa final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "aa",
            .section = "6 Szenen-Anti-Aliasing: die Verfahren im Vergleich",
            .summary = "SSAA, MSAA, post-rendering AA and accumulation on one test scene against its exact box filter",
            .variants = {{"exact_box_filter",
                          "the exact image every error is measured against: each polygon's area inside each pixel "
                          "square, computed on the CPU (reference/box_filter.h) and drawn back",
                          {{"technique", "exact"}}},
                         {"ohne_anti_aliasing",
                          "one sample per pixel: every edge a staircase, the star's centre and the sliver break up",
                          {{"technique", "none"}}},
                         {"accumulation_8",
                          "8 images moved by the Red Book's sub-pixel offsets (j8), glAccum(GL_ACCUM, 1/8) each, "
                          "then glAccum(GL_RETURN, 1)",
                          {}},
                         {"ssaa_4x4",
                          "16 sub-pixels per pixel in a framebuffer object, each block averaged",
                          {{"technique", "ssaa"}}},
                         {"msaa_4",
                          "4 samples per pixel, the fragment shaded once per pixel, resolved by glBlitFramebuffer",
                          {{"technique", "msaa"}}},
                         {"post_aa",
                          "one sample per pixel, then the edges found by local luma contrast smoothed along them: "
                          "the staircases soften, what one sample per pixel missed stays missing",
                          {{"technique", "post_aa"}}},
                         {"msaa_4_post_aa",
                          "4-sample MSAA, then the post-rendering filter over its result",
                          {{"technique", "msaa_post_aa"}}}},
            .params = {ParamSpec::choice("technique", "accumulation",
                                         {{"exact", 0},
                                          {"none", 1},
                                          {"accumulation", 2},
                                          {"ssaa", 3},
                                          {"msaa", 4},
                                          {"post_aa", 5},
                                          {"msaa_post_aa", 6}},
                                         "the anti-aliasing technique"),
                       ParamSpec::integral("passes", 8, 2, 1024,
                                           "accumulation: images (2, 3, 4, 8, 15, 24, 66: Red Book tables; or k*k)"),
                       ParamSpec::integral("factor", 4, 2, 8, "ssaa: sub-pixels per pixel along each axis"),
                       ParamSpec::integral("samples", 4, 2, 32, "msaa: samples per pixel (at most GL_MAX_SAMPLES)"),
                       ParamSpec::toggle("skip", true, "post-AA: smooth only the marked edge pixels"),
                       cglab::accum::path_param(),
                       ParamSpec::toggle("labels", true, "the caption with the error against the exact image")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    const std::string t = p.text("technique");
    cglab::accum::add_needs(n, p, t == "accumulation");
    if (t == "post_aa" || t == "msaa_post_aa") n.stencil_bits = 8;
    return n;
  }

  void validate(const cglab::ParamValues& p) const override { cglab::accum::check_jitter_offsets(p.integer("passes")); }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const cglab::aa::FlatScene& scene = frames_.scene(f.width, f.height);
    technique_ = p.text("technique");
    const auto draw_scene = [&] { cglab::aa::draw_flat_scene(scene); };
    memory_ = 0;
    samples_passed_ = 0;
    invocations_ = 0;
    touched_ = 0;
    passes_ = 1;
    if (technique_ == "exact") {
      cglab::draw_frame(frames_.exact(f.width, f.height).rounded());
    } else if (technique_ == "none" || technique_ == "post_aa") {
      counted(draw_scene);
    } else if (technique_ == "accumulation") {
      accumulate(f, scene, p.integer("passes"));
    } else if (technique_ == "ssaa") {
      ssaa_.render(f.width, f.height, p.integer("factor"), draw_scene);
      add_work(ssaa_.work());
      memory_ = double(ssaa_.bytes());
    } else {
      msaa_.render(f.width, f.height, p.integer("samples"), true, draw_scene);
      add_work(msaa_.work());
      memory_ = double(msaa_.bytes());
    }
    if (technique_ == "post_aa" || technique_ == "msaa_post_aa") {
      post_.apply(f.width, f.height, p.on("skip"), false);
      touched_ = double(post_.touched());
      memory_ += double(f.width) * f.height * (4 + f.framebuffer.stencil_bits / 8.0);  // the copy, the stencil
    }
    // The error metrics see the frame before any caption. Without one (the benchmark) it is read in
    // metrics(), after the timed frames, so that no technique's time includes a read-back.
    frame_read_ = p.on("labels");
    if (frame_read_) {
      frame_ = cglab::read_frame(f.width, f.height);
      cglab::aa::draw_caption(f, caption(p));
    }
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    if (!frame_read_) frame_ = cglab::read_frame(f.width, f.height);
    cglab::Metrics m{{"memory_bytes", memory_},
                     {"samples_passed", samples_passed_},
                     {"shader_invocations", invocations_},
                     {"touched_pixels", touched_},
                     {"passes", double(passes_)}};
    const cglab::Metrics error = frames_.error_metrics(frame_);
    m.insert(m.end(), error.begin(), error.end());
    return m;
  }

  // Every technique and setting at the frame size (`make bench DEMO=aa SIZE=512x512` for the
  // issue's 512x512), in three interleaved rounds (docs/anti_aliasing.md).
  void bench(cglab::BenchRunner& runner) override {
    std::vector<cglab::aa::SweepSetting> sweep = {{"none", "1", {{"technique", "none"}}}};
    for (const char* n : {"2", "3", "4", "8", "15", "24", "66"}) {
      sweep.push_back({"accumulation", n, {{"technique", "accumulation"}, {"passes", n}}});
    }
    for (int k = 2; k <= 8; ++k) {
      const std::string v = std::to_string(k);
      sweep.push_back({"ssaa", v + "x" + v, {{"technique", "ssaa"}, {"factor", v}}});
    }
    for (const char* s : {"2", "4"}) sweep.push_back({"msaa", s, {{"technique", "msaa"}, {"samples", s}}});
    sweep.push_back({"post_aa", "edges", {{"technique", "post_aa"}}});
    sweep.push_back({"post_aa", "full_screen", {{"technique", "post_aa"}, {"skip", "off"}}});
    sweep.push_back({"msaa_post_aa", "4", {{"technique", "msaa_post_aa"}}});
    cglab::aa::write_sweep(runner, frames_, sweep, 3);
  }

 private:
  void add_work(const cglab::aa::WorkCounter& work) {
    samples_passed_ += double(work.samples_passed());
    // -1: the context has no GL_ARB_pipeline_statistics_query, so the sum stays unknown.
    invocations_ =
        work.shader_invocations() < 0 || invocations_ < 0 ? -1 : invocations_ + double(work.shader_invocations());
  }

  void counted(const std::function<void()>& draw_scene) {
    direct_.begin();
    draw_scene();
    direct_.end();
    add_work(direct_);
  }

  // The slide's steps, as accum_aa does them, with the flat scene moved by each offset.
  void accumulate(const cglab::Frame& f, const cglab::aa::FlatScene& scene, int n) {
    accum_.use(f);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (const cglab::accum::JitterPoint& j : cglab::accum::jitter_offsets(n)) {
      counted([&] { cglab::aa::draw_flat_scene(scene, j.x, j.y); });
      glAccum(GL_ACCUM, 1.0f / float(n));
    }
    glAccum(GL_RETURN, 1.0f);
    passes_ = n;
    memory_ = double(f.width) * f.height * 4 * accum_.bits() / 8;  // four channels of accum_.bits()
  }

  // "<technique>: RMSE <whole image>, Kanten <edge pixels> LSB", short enough for the band at any size.
  std::string caption(const cglab::ParamValues& p) {
    const cglab::Metrics error = frames_.error_metrics(frame_);
    std::string name = technique_;
    if (technique_ == "exact") name = "Exakter Box-Filter";
    if (technique_ == "none") name = "Ohne Anti-Aliasing";
    if (technique_ == "accumulation") name = "Accumulation " + std::to_string(p.integer("passes")) + " Bilder";
    if (technique_ == "ssaa")
      name = "SSAA " + std::to_string(p.integer("factor")) + "x" + std::to_string(p.integer("factor"));
    if (technique_ == "msaa") name = "MSAA " + std::to_string(p.integer("samples"));
    if (technique_ == "post_aa") name = "Post-AA";
    if (technique_ == "msaa_post_aa") name = "MSAA " + std::to_string(p.integer("samples")) + " + Post-AA";
    char line[160];
    std::snprintf(line, sizeof line, "%s: RMSE %.2f, Kanten %.1f LSB", name.c_str(), error[0].second, error[2].second);
    return line;
  }

  cglab::aa::TestFrame frames_;
  cglab::aa::Supersampler ssaa_;
  cglab::aa::MultisampleTarget msaa_;
  cglab::aa::PostFilter post_;
  cglab::aa::WorkCounter direct_;
  cglab::accum::AccumBuffer accum_;
  cglab::Image frame_;
  std::string technique_;
  double memory_ = 0, samples_passed_ = 0, invocations_ = 0, touched_ = 0;
  int passes_ = 1;
  bool frame_read_ = false;
};

}  // namespace

CGLAB_DEMO(SceneAa)
