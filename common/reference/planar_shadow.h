// Planar projected shadows on the floor y = 0, as a CPU model (no GL calls): GL's shadow matrix,
// where a point's shadow falls, and whether a floor point lies in the shadow of a convex body
// (the convex hull of its projected corners). demos/soft_shadows.cpp draws with shadow_matrix and
// counts the hidden light points with in_convex_hull.
#pragma once
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace cglab::shadow {

// GL's planar projection onto the plane y = 0 from the point light L: M = (P·L)·I - L·Pᵀ with
// P = (0, 1, 0, 0), so a point p goes to where the line from L through p meets the floor.
glm::dmat4 shadow_matrix(const glm::dvec3& light);

// Where the line from `light` through p meets the floor y = 0, as (x, z); p below the light.
glm::dvec2 on_floor(const glm::dvec3& light, const glm::dvec3& p);

// Whether q lies in the convex hull of `points` (on its edge counts as inside).
bool in_convex_hull(std::vector<glm::dvec2> points, glm::dvec2 q);

}  // namespace cglab::shadow
