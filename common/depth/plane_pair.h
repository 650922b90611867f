// The chapter-6 depth kit: the z-fighting scene of demos/zfighting.cpp, its geometry, what a
// measurement counts and what reference/depth_precision.h predicts for it. The demo keeps the
// lesson (the projection, the depth test and the two planes drawn from PlanePair::point).
//
// Contract:
// - Two planes of half size kHalfWidth·D × kHalfHeight·D around the view axis at eye distance D,
//   leaning back by `tilt` about the horizontal axis; plane coordinates (u, v) in [-1, 1], v > 0
//   recedes. The red plane covers u in [-1, kOverlap], the green one u in [-kOverlap, 1], moved
//   `separation` nearer along the view axis; the perspective has a vertical field of view kFovY.
// - look_at() counts the overlap's pixel centres at least kInside pixels inside its projection, so
//   no edge pixel (whose coverage depends on the rasteriser) ever counts.
// - The planes' depth changes only from row to row: each screen row is one sample of where the
//   two depths fall between two steps of the buffer. predicted_separation() is the separation at
//   which the ray gap s·d/D reaches the nearest resolvable depth in the farthest counted row (one
//   step of the buffer plus the float rounding of the depths, depth::resolvable_window_depth):
//   from there on no pixel can fight, so a measured clean separation is at most this, and comes
//   closer with more rows (--size). nearest_tie() predicts the row where red shows first, which
//   depends on --size for the same reason.
#pragma once
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/image.h"
#include "core/params.h"

namespace cglab::zfighting {

constexpr double kFovY = std::numbers::pi / 4;           // 45 degrees
constexpr double kHalfWidth = 0.25, kHalfHeight = 0.45;  // in units of the distance D
constexpr double kOverlap = 0.4;                         // the planes overlap for u in [-kOverlap, kOverlap]
constexpr double kInside = 1.5;                          // pixels

struct PlanePair {
  double near, far, distance, separation, tilt;  // tilt in radians: 0 faces the eye
  bool single_precision;                         // the green plane's corners computed in floats

  // From the parameters near, far, distance, separation, tilt (degrees) and corners (double|float).
  static PlanePair from(const ParamValues& p);

  double nearest() const;   // the eye distance of the planes' near edge (v = -1)
  double farthest() const;  // ... and of their far edge (v = 1)
  // The eye-space point of plane coordinates (u, v), moved `toward_eye` along the view axis,
  // computed in double precision, or with single_precision in float arithmetic throughout.
  glm::dvec3 point(double u, double v, double toward_eye, bool single_precision = false) const;
  // The red plane's eye distance on the ray through window row y (pixels, y up) of `height` rows.
  double depth_on_row(double y, int height) const;
  // The inverse: the window row (y up, continuous) where the red plane lies at eye distance d.
  double row_at_depth(double d, int height) const;
  // Why these planes cannot be shown with `bits` depth bits, as a usage error's text (empty: they
  // can): near and far as GL gets them, the planes inside [near, far], and not every depth rounding
  // to the cleared 1.0 (then GL_LESS would drop everything).
  std::string error(int bits) const;
  // The largest separation that keeps the green plane behind the near plane.
  double room_for_separation() const;
  // The separation above which no counted pixel can fight, at a frame `height` rows tall.
  double predicted_separation(int bits, int height) const;
  // The eye distance up to which the separation's ray gap spans the resolvable depth.
  double resolved_up_to(int bits) const;
  // Where the first red stripe lies in a frame `height` rows tall: the eye distance of the nearest
  // counted row whose two depths at the pixel centre, each computed in floats and rounded to the
  // nearest of the 2^bits - 1 steps, fall on one step or the green one's on a farther step (NaN: no
  // row ties). It models the double corners (not `corners=float`) and rounds as llvmpipe does
  // where no row's depth lies within llvmpipe's float interpolation error of a step's edge.
  double nearest_tie(int bits, int height) const;
};

// A value as the messages and variant texts write it: 6 significant digits.
std::string number(double v);

// What the overlap shows: its counted pixels, how many show red and green, the nearest red row.
struct Overlap {
  long inside = 0, red = 0, green = 0;
  double nearest_red_depth = 0;      // NaN without red
  double fighting_fraction() const;  // red among the visible (red or green) pixels; NaN if none
  double visible_fraction() const;   // visible among the counted pixels
};

Overlap look_at(const Image& image, const PlanePair& s);

// The smallest separation whose frame `render(planes)` shows no red in the overlap, searched from
// the prediction (toolkit/threshold.h); NaN when even room_for_separation() fights.
double measured_separation(PlanePair s, int bits, int height, const std::function<Image(const PlanePair&)>& render);

// The plot's curves over far/near (far fixed, near = far / ratio), as (far/near, separation / D):
// the prediction for ratios 10 .. 10^6 in steps of 10^0.05, and the measured_separation() for
// 10^1.5 .. 10^6 in half decades (ratios where even the room fights are left out).
std::vector<glm::dvec2> predicted_curve(const PlanePair& s, int bits, int height);
std::vector<glm::dvec2> measured_curve(const PlanePair& s, int bits, int height,
                                       const std::function<Image(const PlanePair&)>& render);

}  // namespace cglab::zfighting
