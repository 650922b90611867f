// What demos/shading.cpp draws around its lesson: the overlays on a shaded mesh, the CPU's
// pictures (the exact surface, the error heat map), the titles, the slide's table and the colour
// bar; and what it measures: the per-panel error against the exact picture (--json) and the
// methods' run time against error over tessellations (--bench).
#pragma once
#include <vector>

#include "app/demo.h"
#include "core/image.h"
#include "geometry/exact_render.h"
#include "geometry/mesh.h"
#include "lighting/shading_scene.h"

namespace cglab::shading {

// Lines and dots over the shaded mesh of `panel` (its overlay): wireframe, provoking (a dot a
// quarter of the way from each flat triangle's provoking corner to its centroid), normals (where
// the method evaluates the lighting and the normal it uses), silhouette (the exact outline, from
// cache.exact_frame). Needs the panel's viewport, projection and modelview (the object's
// coordinates), lighting and programs off, the depth test on; leaves polygon mode GL_FILL, depth
// function GL_LESS and point size 1, and for silhouette the depth test off and a pixel ortho.
void draw_overlay(const ParamValues& p, const Panel& panel, const Mesh& mesh, SceneCache& cache);

// The CPU's pictures over a read-back `frame` into `composed` (the same pixels at first): each
// "exact" panel gets the exact picture rounded to 8 bits, and with view=error every mesh panel its
// heat map of |frame − exact| (navy 0 to red at error_scale LSB; the background stays black).
// Returns the error of each mesh panel in the order of `panels` (view=error only, else empty).
std::vector<ExactError> put_reference_pictures(const ParamValues& p, const std::vector<Panel>& panels,
                                               const Image& frame, SceneCache& cache, Image& composed);

// Titles (with view=error each panel's RMSE from `errors`), the single picture's caption, the
// grid's row and column names, the slide's table and view=error's colour bar, in whole pixels
// over the width x height frame. Needs the viewport of the whole frame and the depth test off.
void draw_labels(const ParamValues& p, int width, int height, const std::vector<Panel>& panels,
                 const std::vector<ExactError>& errors, SceneCache& cache);

// Per mesh panel without an overlay (prefixed by method, and tessellation in the grid): the
// frame against the exact picture inside the silhouette and on it, and the triangles drawn.
Metrics panel_metrics(const ParamValues& p, const Image& frame, const std::vector<Panel>& panels, SceneCache& cache);

// --bench: every method at every tessellation of kBenchTessellations in the default scene (the
// sphere under the point light, one picture), each frame against the exact picture. The three
// methods of a tessellation are measured one after the other, so that a change of load hits them
// alike, in kBenchRounds rounds, and a row keeps its fastest round's ms per frame.
constexpr int kBenchTessellations[] = {4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512};
constexpr int kBenchRounds = 3;
void bench_methods(BenchRunner& runner, SceneCache& cache);

}  // namespace cglab::shading
