// Post-rendering anti-aliasing (lecture "Szenen-Anti-Aliasing": FXAA/MLAA work on the finished
// image — "Kantendetektion durch Analyse des lokalen Kontrasts", "Glättungsfilter auf detektierte
// Kantenbereiche"), written here after the structure of NVIDIA's FXAA 3.11 quality path
// (Timothy Lottes, 2011), shaders/post_aa.frag:
//
// - luma = 0.299 R + 0.587 G + 0.114 B of the stored (gamma-encoded) values;
// - a pixel is an edge where the luma range of itself and its four neighbours is at least
//   max(kEdgeThresholdMin, kEdgeThreshold · the largest of those lumas). The two values are the
//   defaults of FXAA 3.11's fxaaQualityEdgeThreshold (0.166, "default"; 0.125 "high quality",
//   0.333 "too little") and fxaaQualityEdgeThresholdMin (0.0833, "upper limit (default, the start
//   of visible unfiltered edges)"), as documented in the tuning comments of Fxaa3_11.h;
// - at an edge: its direction from the 3x3 second differences, the neighbour across it with the
//   larger gradient, a search along the edge in steps of 1, 1.5, 2, 4, 12 pixels (FXAA's quality
//   preset 12) for the ends of the span, and a bilinear fetch moved across the edge by
//   0.5 - (distance to the nearer end)/(span length), at least by the sub-pixel term
//   (fxaaQualitySubpix 0.75, the default) where the pixel differs from its 3x3 mean.
//
// Contract of apply(): filters the frame in framebuffer 0, which must have a stencil buffer: copies
// it into a texture (glCopyTexSubImage2D); with only_edges the edge pass marks the pixels over the
// threshold in stencil bit 0 (its colour writes off), and the smoothing pass runs only there
// (glStencilFunc(GL_EQUAL, 1, 1)): pixels below the threshold are never written, so they keep the
// input's bits. Without only_edges the smoothing pass runs on every pixel and returns the input
// where its own threshold test fails (what FXAA does in one pass) — the same picture, for timing.
// view_edges draws the edge pixels red over the input instead of smoothing. touched() is the number
// of pixels the last smoothing (or marking) pass wrote, counted by an occlusion query. The state it
// changes is restored; stencil bit 0 is left as marked.
#pragma once
#include "aa/work_counter.h"
#include "backends/gl.h"
#include "core/image.h"

namespace cglab::aa {

inline constexpr double kEdgeThreshold = 0.166;
inline constexpr double kEdgeThresholdMin = 0.0833;
inline constexpr double kSubpix = 0.75;

// The CPU side of the edge test, for tests: luma of an 8-bit pixel, and the test's margin at pixel
// (x, row) of an image (top row first; neighbours clamped at the border as the texture's
// GL_CLAMP_TO_EDGE does): range - max(kEdgeThresholdMin, kEdgeThreshold · largest). >= 0: an edge.
double luma(const std::uint8_t* rgb);
double edge_margin(const Image& image, int x, int row);

class PostFilter {
 public:
  PostFilter() = default;
  ~PostFilter();
  PostFilter(const PostFilter&) = delete;
  PostFilter& operator=(const PostFilter&) = delete;

  void apply(int width, int height, bool only_edges, bool view_edges);
  long long touched() const { return work_.samples_passed(); }

 private:
  GLuint texture_ = 0, program_ = 0;
  int width_ = 0, height_ = 0;
  WorkCounter work_;
};

}  // namespace cglab::aa
