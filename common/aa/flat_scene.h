// A FlatScene (reference/box_filter.h) drawn with GL exactly as the box filter reads it: cleared to
// the background, then each convex polygon one GL_TRIANGLE_FAN in its 8-bit colour (glColor3ub),
// under a projection of one unit per pixel of the scene's frame (glOrtho(0, width, 0, height)).
//
// Contract: whatever the viewport (the frame, or a supersampled buffer k times larger), the scene
// fills it; (dx, dy) moves the whole picture by that many of the frame's pixels (a jittered pass of
// the accumulation buffer, lecture 6.4: "leichte Verschiebung der Kamera"). Sets both matrices and
// the clear colour; changes no other state.
#pragma once
#include "reference/box_filter.h"

namespace cglab::aa {

void draw_flat_scene(const FlatScene& scene, double dx = 0, double dy = 0);

}  // namespace cglab::aa
