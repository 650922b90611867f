#include "lighting/lit_demo.h"

#include "core/errors.h"

namespace cglab {

FramebufferNeeds LitDemo::needs(const ParamValues&) const {
  // Whatever the shading: a window keeps its context, and switching to per_pixel there (or to a
  // variant that uses it) must not need another one.
  return {.depth_bits = 24, .glsl = true};
}

void LitDemo::validate(const ParamValues& params) const {
  if (params.text("reflection") == "phong" && params.text("shading") != "per_pixel") {
    throw UsageError("reflection=phong needs shading=per_pixel: fixed-function GL computes only Blinn's (h.N)^S");
  }
}

Metrics LitDemo::metrics(const Frame& frame) { return scene_.reference_metrics(frame); }

void LitDemo::bench(BenchRunner& runner) {
  const auto render = [&](const char* shading, const char* reflection, const char* slices) {
    return runner.measure({{"shading", shading}, {"reflection", reflection}, {"slices", slices}});
  };
  const BenchSample finest_blinn = render("per_pixel", "blinn", "256");
  const BenchSample finest_phong = render("per_pixel", "phong", "256");
  for (const char* slices : {"8", "16", "32", "64", "128"}) {
    const BenchSample per_pixel = render("per_pixel", "blinn", slices);
    // Against per-pixel lighting of the same mesh: the same silhouette, only Gouraud's error.
    runner.row("gouraud_vs_per_pixel_same_slices", slices, render("gouraud", "blinn", slices), per_pixel.image);
    runner.row("per_pixel_blinn_slices", slices, per_pixel, finest_blinn.image);
    runner.row("per_pixel_phong_slices", slices, render("per_pixel", "phong", slices), finest_phong.image);
  }
}

}  // namespace cglab
