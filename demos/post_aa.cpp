// post_aa — lecture "Szenen-Anti-Aliasing", Post-Rendering-Anti-Aliasing: it works on the finished
// image ("arbeiten auf bereits fertig gerendertem Bild", e.g. NVIDIA FXAA, AMD MLAA) by
// "Kantendetektion durch Analyse des lokalen Kontrasts" and a "Glättungsfilter auf detektierte
// Kantenbereiche".
//
// The test scene (reference/aa_test_scene.h) is drawn with one sample per pixel; aa/post_filter.h
// marks the pixels whose luma contrast reaches FXAA 3.11's default thresholds (0.166 of the local
// maximum, at least 0.0833) in the stencil buffer and smooths only those. The variants are the
// slide's steps: the image without anti-aliasing, the detected edges (red), the result. Only the
// marked pixels are touched (--json: touched_pixels); skip=off runs the filter over every pixel
// instead, for the benchmark's comparison. The image without anti-aliasing asks for no stencil.
#include <cstdio>
#include <string>

#include "aa/flat_scene.h"
#include "aa/post_filter.h"
#include "aa/test_frame.h"
#include "app/demo.h"
#include "toolkit/readback.h"

namespace {

class PostAa final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "post_aa",
            .section = "6 Szenen-Anti-Aliasing: Post-Rendering-Anti-Aliasing",
            .summary = "edges found by local luma contrast (FXAA 3.11's thresholds), smoothed along the edge",
            .variants = {{"ohne_anti_aliasing", "the finished image, one sample per pixel", {{"view", "none"}}},
                         {"detected_edges",
                          "in red the pixels whose luma range over themselves and their 4 neighbours reaches "
                          "max(0.0833, 0.166 x the largest luma) (FXAA 3.11's defaults)",
                          {{"view", "edges"}}},
                         {"result", "the marked pixels smoothed along their edge; every other pixel untouched", {}}},
            .params = {ParamSpec::choice("view", "result", {{"none", 0}, {"edges", 1}, {"result", 2}},
                                         "none: no post-processing; edges: the detected edges; result: smoothed"),
                       ParamSpec::toggle("skip", true,
                                         "smooth only the pixels the stencil marks as edges (off: run the "
                                         "filter over the whole screen)"),
                       ParamSpec::toggle("labels", true, "the caption with the number of pixels touched")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    if (p.text("view") != "none") n.stencil_bits = 8;
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    cglab::aa::draw_flat_scene(frames_.scene(f.width, f.height));
    view_ = p.text("view");
    if (view_ != "none") post_.apply(f.width, f.height, p.on("skip"), view_ == "edges");
    frame_ = cglab::read_frame(f.width, f.height);  // before the caption: what the error metrics see
    if (p.on("labels")) cglab::aa::draw_caption(f, caption(f));
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    const double pixels = double(f.width) * f.height;
    const double touched = view_ == "none" ? 0.0 : double(post_.touched());
    // The copy of the frame the filter reads and the stencil that marks the edges.
    const double memory = view_ == "none" ? 0.0 : pixels * (4 + f.framebuffer.stencil_bits / 8.0);
    cglab::Metrics m{{"touched_pixels", touched}, {"touched_fraction", touched / pixels}, {"memory_bytes", memory}};
    const cglab::Metrics error = frames_.error_metrics(frame_);
    m.insert(m.end(), error.begin(), error.end());
    return m;
  }

 private:
  std::string caption(const cglab::Frame& f) const {
    if (view_ == "none") return "Ohne Anti-Aliasing: das fertige Bild";
    char line[160];
    std::snprintf(line, sizeof line, "%s: %lld von %d Pixeln (%.1f %%)", view_ == "edges" ? "Kanten" : "Geglättet",
                  post_.touched(), f.width * f.height, 100.0 * double(post_.touched()) / (double(f.width) * f.height));
    return line;
  }

  cglab::aa::TestFrame frames_;
  cglab::aa::PostFilter post_;
  cglab::Image frame_;
  std::string view_ = "none";
};

}  // namespace

CGLAB_DEMO(PostAa)
