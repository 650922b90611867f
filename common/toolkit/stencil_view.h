// The 8-bit stencil buffer made visible by GL itself: one full-screen pass per stencil value v
// the buffer holds, each drawn only where glStencilFunc(GL_EQUAL, v, 0xFF) lets it through, in v's
// colour.
//
// The colour ramp counts in steps away from 0 in both directions, modulo 256: 0 is black,
// 1, 2, ... `levels` grey from dark up to white, and 255, 254, ... (that is -1, -2, ... modulo
// 256) red from dark up to full red. So a count by GL_INCR shows as grey steps, and a wrap below
// 0 (DECR_WRAP, INVERT) shows as red at once, beside values that saturated.
#pragma once
#include <algorithm>
#include <cstdlib>

#include "backends/gl.h"
#include "toolkit/readback.h"
#include "toolkit/saved_state.h"
#include "toolkit/shapes.h"

namespace cglab::stencil {

struct Rgb {
  float r, g, b;
};

inline Rgb ramp_colour(int value, int levels) {
  const int steps = value < 128 ? value : value - 256;  // signed distance from 0, modulo 256
  if (steps == 0) return {0, 0, 0};
  // The darkest step is a quarter bright, so 1 and 255 never pass for 0.
  const float level = 0.25f + 0.75f * std::min(1.0f, float(std::abs(steps)) / float(levels));
  if (steps > 0) return {level, level, level};
  return {level, 0.0f, 0.0f};
}

// Replaces the colour buffer of the viewport by the stencil values; leaves the stencil buffer and
// every other GL state as it was (the state it needs is set inside a SavedState bracket).
inline void draw_stencil_values(int levels) {
  const SavedState saved(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_POLYGON_BIT);
  for (GLenum cap : {GL_SCISSOR_TEST, GL_ALPHA_TEST, GL_DEPTH_TEST, GL_BLEND, GL_LIGHTING, GL_TEXTURE_2D, GL_CULL_FACE,
                     GL_COLOR_LOGIC_OP}) {
    glDisable(cap);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  // One full-screen pass per value the buffer holds (not all 256): read back which values occur.
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  bool present[256] = {};
  for (std::uint8_t s : read_stencil(viewport[0] + viewport[2], viewport[1] + viewport[3]).values) present[s] = true;
  for (int v = 0; v <= 255; ++v) {
    if (!present[v]) continue;
    glStencilFunc(GL_EQUAL, v, 0xFF);
    const Rgb c = ramp_colour(v, levels);
    glColor3f(c.r, c.g, c.b);
    shapes::fill_viewport();
  }
}

}  // namespace cglab::stencil
