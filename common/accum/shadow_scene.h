// The scene of demos/soft_shadows.cpp around its lesson (the stencilled planar shadow and the
// glAccum loop stay in the demo): the floor, the two boxes, the area light and its points, the
// camera, the lecture's k (how many light points a box hides from a floor point, from
// reference/planar_shadow.h) and the umbra and penumbra labels placed where k says they are.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "app/demo.h"

namespace cglab::soft_shadows {

constexpr double kFovY = 40, kNear = 1, kFar = 30, kFloorHalf = 6;
constexpr float kDarkness = 0.6f;  // the alpha of a shadow: the floor keeps 1 - 0.6 of its colour
constexpr float kFloor[3] = {0.82f, 0.80f, 0.72f};
const glm::dvec3 kLightCentre{-2.0, 5.0, -2.0}, kEye{0.6, 4.2, 6.5}, kLookAt{0.5, 0.2, 0.4};

// An axis-aligned box turned by `yaw` degrees about the vertical through its centre.
struct Box {
  glm::dvec3 centre, half;
  double yaw;
  float r, g, b;
};
inline const Box kBoxes[] = {{{0, 1.1, 0}, {0.5, 0.5, 0.5}, 30, 0.35f, 0.55f, 0.9f},
                             {{1.6, 0.6, -0.6}, {0.08, 0.6, 0.08}, 0, 0.85f, 0.4f, 0.25f}};

// The box's corners: corner i at ±half along x, y, z as bits 0, 1, 2 of i say, turned by yaw.
std::array<glm::dvec3, 8> corners(const Box& box);

// The light's points for n images: the jitter offsets scaled to the light's side, in its plane.
std::vector<glm::dvec3> light_points(int n, double size);

// How many of the light points a box hides from the floor point (x, 0, z): the lecture's k.
int hidden_points(const std::vector<glm::dvec3>& lights, glm::dvec2 floor_point);

// The camera (unjittered: the soft shadow comes from the light alone) into the projection and
// modelview GL has (jitter_view.h's jittered_perspective leaves the modelview current).
void use_camera(int width, int height);
// Window coordinates (pixels, y up) of a scene point through the same camera.
glm::dvec2 window_of(const glm::dvec3& p, int width, int height);

// The box as GL_QUADS in the current matrices, with face normals for lighting or without.
void draw_box(const Box& box, bool with_normals);

// Umbra and penumbra named where hidden_points finds them, on the line through the big box's
// shadow away from the light, each with its k of n, and the caption. Needs lighting and the
// depth test off; leaves a pixel ortho.
void draw_labels(const Frame& f, const std::vector<glm::dvec3>& lights, double size);

}  // namespace cglab::soft_shadows
