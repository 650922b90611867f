// Flat shapes the demos draw, each one glBegin/glEnd in the current colour, matrices and state
// (nothing else is changed): a disc, the stencil star, an axis-aligned rectangle at a depth, and a
// quad over the whole viewport. Vertices go to GL as computed in double precision.
#pragma once
#include <glm/vec3.hpp>

namespace cglab::shapes {

// A filled disc: a GL_TRIANGLE_FAN from `centre` over `segments` + 1 rim points (the first repeated
// at the end), rim point i at angle i·2π/segments from +x, all in the plane z = centre.z.
void disc(const glm::dvec3& centre, double radius, int segments);

// A five-pointed star around the origin in z = 0, one tip straight up: a GL_TRIANGLE_FAN from the
// centre (the star is star-shaped as seen from there) over 11 rim points alternating between
// `radius` (tips) and radius·inner_ratio (the corners between them), computed in float as the
// slide's stencil star always was.
void star(float radius, float inner_ratio = 0.42f);

// The rectangle [x0, x1] × [y0, y1] at depth z as one GL_QUADS quad, counter-clockwise from
// (x0, y0) (front-facing under the default glFrontFace), so GL_LINE polygon mode outlines it.
void rect(double x0, double y0, double x1, double y1, double z = 0);

// A quad over exactly the whole viewport whatever the matrices: both are identity while it is drawn
// and restored afterwards. Fills every pixel at window depth 0.5.
void fill_viewport();

}  // namespace cglab::shapes
