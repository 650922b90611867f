#include "aa/post_filter.h"

#include <algorithm>

#include "toolkit/saved_state.h"
#include "toolkit/shader.h"
#include "toolkit/shapes.h"

namespace cglab::aa {

double luma(const std::uint8_t* rgb) { return (0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2]) / 255.0; }

double edge_margin(const Image& image, int x, int row) {
  const auto at = [&](int dx, int drow) {
    return luma(image.pixel(std::clamp(x + dx, 0, image.width - 1), std::clamp(row + drow, 0, image.height - 1)));
  };
  const double m = at(0, 0), n = at(0, -1), s = at(0, 1), e = at(1, 0), w = at(-1, 0);
  const double hi = std::max({m, n, s, e, w}), lo = std::min({m, n, s, e, w});
  return (hi - lo) - std::max(kEdgeThresholdMin, kEdgeThreshold * hi);
}

PostFilter::~PostFilter() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  if (program_ != 0) glDeleteProgram(program_);
}

void PostFilter::apply(int width, int height, bool only_edges, bool view_edges) {
  if (program_ == 0) program_ = load_program("accum_emulation.vert", "post_aa.frag");
  const SavedState saved(GL_ENABLE_BIT | GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_TEXTURE_BIT);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glActiveTexture(GL_TEXTURE0);
  if (texture_ == 0) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  if (width_ != width || height_ != height) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    width_ = width;
    height_ = height;
  }
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width, height);  // the finished image

  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "image"), 0);
  glUniform2f(glGetUniformLocation(program_, "texel"), 1.0f / float(width), 1.0f / float(height));
  glUniform1f(glGetUniformLocation(program_, "edge_threshold"), float(kEdgeThreshold));
  glUniform1f(glGetUniformLocation(program_, "edge_threshold_min"), float(kEdgeThresholdMin));
  glUniform1f(glGetUniformLocation(program_, "subpix"), float(kSubpix));
  const GLint mark = glGetUniformLocation(program_, "mark_edges");
  if (view_edges || only_edges) {
    // Edge pass: stencil bit 0 set where the local contrast is over the threshold (the shader
    // discards every other pixel); red where the edges are to be seen, else no colour written.
    glUniform1i(mark, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0x1);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 1, 0x1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    if (!view_edges) glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    if (view_edges) work_.begin();
    shapes::fill_viewport();
    if (view_edges) work_.end();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  if (!view_edges) {
    // Smoothing pass: where the stencil marks an edge, or everywhere.
    glUniform1i(mark, 0);
    if (only_edges) {
      glStencilFunc(GL_EQUAL, 1, 0x1);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    } else {
      glDisable(GL_STENCIL_TEST);
    }
    work_.begin();
    shapes::fill_viewport();
    work_.end();
  }
  glUseProgram(0);
}

}  // namespace cglab::aa
