// The pictures of demos/optics.cpp as CPU geometry (no GL): the ray diagram of one surface (where
// the hit point, the rays and the angle arcs go), the prism of the dispersion view and its three
// rays, the Fresnel curves of the plot, the texts beside the diagram, and the demo's metrics.
//
// Contract: positions are window pixels (y up) of a width × height frame; angles in degrees from
// the surface normal. The parameters read are view, alpha, n1, n2, n_red, n_green, n_blue and apex.
#pragma once
#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "color/optics.h"
#include "core/params.h"

namespace cglab::optics {

std::string degrees_text(double d);                   // one decimal and the degree sign
std::string number_text(double v, int decimals = 3);  // as color::format_decimal writes it

// A share of light as the grey a monitor shows at that luminance (sRGB-encoded, 0..1).
float shown(double share);

// The ray diagram: the surface through the centre, the normal up; a direction at angle a from the
// normal, on the side `sign` (-1 left, +1 right) and up (+1) or down (-1).
struct Diagram {
  int width, height;
  Vec2 hit() const { return {width / 2.0, height / 2.0}; }
  double ray_length() const { return std::min(width, height) * 0.42; }
  Vec2 point(double angle, int sign, int up, double length) const;
  // The arc around the hit point from the normal (up or down) to angle a, on side `sign`: 25 points.
  std::vector<Vec2> arc(double a, int sign, int up, double radius) const;
};

// The arrowhead halfway along the ray from a to b, pointing along the light: its tip and two corners.
std::array<Vec2, 3> arrow_head(Vec2 a, Vec2 b, double head);

// What the diagram shows: the same numbers as the metrics.
struct Rays {
  double alpha;
  std::optional<double> gamma;  // none: total internal reflection
  double reflected_share;       // R (1 for the mirror)
  double refracted_share;       // T
};
// The mirror's rays (view reflection) or the Fresnel shares of refraction from n1 into n2 at alpha.
Rays rays_of(const ParamValues& p);

// The text of the surface view: the lines at the top left, and the shares at the bottom right
// (the reflected one above the refracted one; empty where there is none).
struct SurfaceText {
  std::vector<std::string> lines;
  std::string reflected, refracted;
};
SurfaceText surface_text(const ParamValues& p, const Rays& rays);

// The prism of the dispersion view: equilateral-ish with the apex up, centred.
std::vector<Vec2> prism_corners(int width, int height, double apex);

// How far a ray from `from` (inside the frame) runs in `direction` before it comes within 1.5
// pixels of the frame's edge. Rays end there instead of being clipped by GL: where a line crosses
// the edge, the backends' clipping can differ in the last pixel.
double distance_to_edge(Vec2 from, Vec2 direction, int width, int height);

// The ray of the dispersion view enters the left face at its midpoint with incidence `alpha`,
// starting `length` before it.
struct PrismRay {
  Vec2 start, direction;
};
PrismRay prism_ray(const std::vector<Vec2>& corners, double alpha, double length);

inline const char* const kChannelNames[3] = {"red", "green", "blue"};
// The three paths through the prism, one per channel's index, from a start inside the frame.
std::vector<RayPath> dispersion_paths(const ParamValues& p, int width, int height);

// The path drawn for a ray of the prism: its points, and from the last one on to the frame's edge.
std::vector<Vec2> drawn_path(const RayPath& path, int width, int height);
// The dispersion view's line per channel: its index, and its deviation or that it is totally
// reflected inside.
std::vector<std::string> dispersion_lines(const ParamValues& p, int width, int height);

// The curves of the plot, sampled every quarter degree, and the colours of their lines.
struct FresnelCurves {
  std::vector<glm::dvec2> s, p, mean, schlick;
};
FresnelCurves fresnel_curves(double n1, double n2);
constexpr glm::vec3 kRsColour{1.0f, 0.6f, 0.2f}, kRpColour{0.3f, 0.8f, 1.0f}, kMeanColour{1, 1, 1},
    kSchlickColour{0.9f, 0.3f, 0.8f};

// A marked point of the plot with its label: Brewster's angle (where n1 != n2), the critical
// angle (where there is one) and R at the angle of incidence alpha.
struct PlotMark {
  glm::dvec2 at, label_at;
  std::string text;
  glm::vec3 colour;
  float size;
  bool label_left;
};
std::vector<PlotMark> fresnel_marks(double n1, double n2, double alpha);

// The demo's metrics: the dispersion's deviations and internal reflections per channel, or the
// surface's angles and Fresnel numbers (R_s, R_p, R, T, Schlick and its largest error, R at
// seven angles).
std::vector<std::pair<std::string, double>> optics_metrics(const ParamValues& p, int width, int height);

}  // namespace cglab::optics
