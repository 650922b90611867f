// Projections the flat (2D) demos share. Each also resets the modelview matrix.
#pragma once

namespace cglab {

// x in [-aspect, aspect], y in [-1, 1], z in [-1, 1]; glOrtho looks down -z, so a larger z is nearer.
void use_aspect_ortho(int width, int height);
// One unit per pixel, origin at the bottom left.
void use_pixel_ortho(int width, int height);

}  // namespace cglab
