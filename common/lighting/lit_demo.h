// The family base of the chapter 7 lighting demos: a LitScene and the four overrides they share,
// so that a demo keeps only its lesson (info() and draw(): its lights, materials and spheres) and
// what it checks or measures besides.
#pragma once
#include "app/demo.h"
#include "lighting/lit_scene.h"

namespace cglab {

class LitDemo : public Demo {
 public:
  // A depth buffer for the spheres, and GLSL (GL 2.0) for the per-pixel shader.
  FramebufferNeeds needs(const ParamValues& params) const override;
  // The parameters of with_lit_scene_params: reflection=phong needs shading=per_pixel, since
  // fixed-function GL has only Blinn's term. A demo with checks of its own calls this first.
  void validate(const ParamValues& params) const override;
  // The spheres drawn against the CPU reference (LitScene::reference_metrics). A demo with
  // numbers of its own appends them.
  Metrics metrics(const Frame& frame) override;
  // --bench over slices 8..128: Gouraud against per-pixel shading of the same mesh (the same
  // silhouette: the error is Gouraud's alone), and per-pixel shading with Blinn's and with
  // Phong's term against its render at 256 slices (the silhouette's facets included).
  void bench(BenchRunner& runner) override;

  // The last frame's scene (the spheres as drawn, with their GL state): what tests inspect.
  const LitScene& scene() const { return scene_; }

 protected:
  LitScene scene_;
};

}  // namespace cglab
