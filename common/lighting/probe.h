// A rendered frame against the reference: the demos draw spheres under an orthographic view, so
// each pixel's eye-coordinate position and normal on the sphere are known exactly. The reference
// (lighting_model.h) evaluated there is what per-pixel lighting of a perfect sphere would give;
// the difference shows what Gouraud shading and coarse tessellation lose.
#pragma once
#include <vector>

#include "core/image.h"
#include "reference/lighting_model.h"

namespace cglab {

// glOrtho's left, right, bottom, top; the eye looks down -z from the origin.
struct OrthoView {
  double left, right, bottom, top;
};

// A sphere as drawn: centre and radius in eye coordinates, the lighting state it was drawn with;
// optionally cut open (sphere_mesh's open_degrees) around the unit `pole` (eye coordinates).
struct SphereProbe {
  glm::dvec3 centre;
  double radius;
  lighting::LightingState state;
  double open_degrees = 0;  // 0: closed
  glm::dvec3 pole{0, 1, 0};
};

// Differences are whole 1/255 steps (LSB) against the reference rounded to 8 bits, the value a
// perfect renderer writes.
struct ReferenceError {
  double max_lsb = 0;  // largest channel difference
  double rms_lsb = 0;
  long pixels = 0;            // pixels compared
  long saturated_pixels = 0;  // of those, pixels with a channel at 255
};

// Compares the pixels whose centre lies within `inner_fraction` of a sphere's radius from its
// centre (away from the polygonal silhouette) with the reference at the sphere point they show:
// the front of the sphere, or where the front is cut away, the back face of the far side seen
// through the opening. Pixels within 0.02 of a step of the equation are left out too
// (lighting::discontinuity_distance: the terminator, where f_i switches a highlight off, and a
// spot's edge): there the tessellated sphere's normals place the step a pixel earlier or later;
// so are pixels within 0.03 rad of an opening's rim, whose polygon the mesh only approximates.
ReferenceError sphere_reference_error(const Image& frame, const OrthoView& view,
                                      const std::vector<SphereProbe>& spheres, double inner_fraction);

}  // namespace cglab
