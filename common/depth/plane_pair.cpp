#include "depth/plane_pair.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "reference/depth_precision.h"
#include "toolkit/region.h"
#include "toolkit/threshold.h"
#include "toolkit/view.h"

namespace cglab::zfighting {

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

PlanePair PlanePair::from(const ParamValues& p) {
  return {p.num("near"),
          p.num("far"),
          p.num("distance"),
          p.num("separation"),
          p.num("tilt") * std::numbers::pi / 180,
          p.text("corners") == "float"};
}

double PlanePair::nearest() const { return distance - kHalfHeight * distance * std::sin(tilt); }
double PlanePair::farthest() const { return distance + kHalfHeight * distance * std::sin(tilt); }

glm::dvec3 PlanePair::point(double u, double v, double toward_eye, bool single) const {
  if (single) {
    const float w = float(kHalfWidth * distance), h = float(kHalfHeight * distance), t = float(tilt);
    const float fu = float(u), fv = float(v);
    return {fu * w, fv * h * std::cos(t), -(float(distance) + fv * h * std::sin(t)) + float(toward_eye)};
  }
  const double w = kHalfWidth * distance, h = kHalfHeight * distance;
  return {u * w, v * h * std::cos(tilt), -(distance + v * h * std::sin(tilt)) + toward_eye};
}

double PlanePair::depth_on_row(double y, int height) const {
  return depth::tilted_plane_distance(distance, tilt, std::tan(kFovY / 2), 2 * y / height - 1);
}

double PlanePair::row_at_depth(double d, int height) const {
  return ((1 - distance / d) / (std::tan(kFovY / 2) * std::tan(tilt)) + 1) / 2 * height;
}

std::string PlanePair::error(int bits) const {
  if (near <= 0) return "near must be > 0: the perspective divides by the eye distance";
  if (far <= near) return "far (" + number(far) + ") must be greater than near (" + number(near) + ")";
  if (std::string e = perspective_error(near, far, std::tan(kFovY / 2)); !e.empty()) return e;
  if (farthest() >= far) return "the planes reach to z = " + number(farthest()) + ", beyond far = " + number(far);
  const double nearest_green = nearest() - separation;
  if (nearest_green <= near) {
    return "the green plane comes to z = " + number(nearest_green) + ", in front of near = " + number(near) +
           ": lower separation or tilt";
  }
  const double z_w = depth::window_depth(-nearest_green, near, far), steps = depth::steps(bits);
  if (float(z_w) >= 1.0f || z_w * steps > steps - 0.5) {
    return "near " + number(near) + ", far " + number(far) + ", " + std::to_string(bits) +
           " bits: every depth of the planes rounds to the cleared 1.0 and fails GL_LESS, nothing would be visible";
  }
  return "";
}

double PlanePair::room_for_separation() const { return (nearest() - near) * 0.999; }

double PlanePair::predicted_separation(int bits, int height) const {
  // The topmost row whose centre lies kInside below the far edge (v = 1, horizontal on screen).
  const glm::dvec3 far_edge = point(0, 1, 0);
  const double edge_row = (far_edge.y / (-far_edge.z * std::tan(kFovY / 2)) + 1) / 2 * height;
  const double d = depth_on_row(std::floor(edge_row - kInside - 0.5) + 0.5, height);
  return depth::nearer_by(d, near, far, depth::resolvable_window_depth(bits)) * distance / d;
}

double PlanePair::resolved_up_to(int bits) const {
  return depth::farthest_resolved(separation / distance, near, far, depth::resolvable_window_depth(bits));
}

double PlanePair::nearest_tie(int bits, int height) const {
  // The step a depth is stored in: the window depth in floats (as llvmpipe computes it), times the
  // steps in floats, rounded to the nearest whole step.
  const float n = float(depth::steps(bits));
  const auto stored = [&](double d) { return std::round(float(depth::window_depth(-d, near, far)) * n); };
  // The rows whose centres lie kInside inside the planes' near and far edges, as look_at counts.
  const double lowest = row_at_depth(nearest(), height) + kInside, highest = row_at_depth(farthest(), height) - kInside;
  double tie = NAN;
  for (int row = int(std::ceil(lowest - 0.5)); row + 0.5 <= highest; ++row) {
    const double d = depth_on_row(row + 0.5, height);
    if (stored(d - depth::ray_gap(separation, d, distance)) >= stored(d)) tie = std::fmin(tie, d);
  }
  return tie;
}

double Overlap::fighting_fraction() const { return red + green ? double(red) / double(red + green) : NAN; }
double Overlap::visible_fraction() const { return inside ? double(red + green) / double(inside) : 0; }

Overlap look_at(const Image& image, const PlanePair& s) {
  const double t = std::tan(kFovY / 2), aspect = double(image.width) / image.height;
  std::vector<glm::dvec2> corners;
  for (const auto& [u, v] : {std::pair{-kOverlap, -1.0}, {kOverlap, -1.0}, {kOverlap, 1.0}, {-kOverlap, 1.0}}) {
    const glm::dvec3 e = s.point(u, v, 0);
    corners.push_back({(e.x / (-e.z * t * aspect) + 1) / 2 * image.width, (e.y / (-e.z * t) + 1) / 2 * image.height});
  }
  Overlap o;
  o.nearest_red_depth = NAN;
  for_pixels_inside(image, corners, kInside, [&](int, int row, const std::uint8_t* rgb) {
    ++o.inside;
    if (rgb[0] > 100 && rgb[0] > rgb[1]) {
      ++o.red;
      o.nearest_red_depth = std::fmin(o.nearest_red_depth, s.depth_on_row(image.height - row - 0.5, image.height));
    }
    if (rgb[1] > 100 && rgb[1] > rgb[0]) ++o.green;
  });
  return o;
}

double measured_separation(PlanePair s, int bits, int height, const std::function<Image(const PlanePair&)>& render) {
  return smallest_passing(s.predicted_separation(bits, height), s.room_for_separation(), [&](double separation) {
    s.separation = separation;
    return look_at(render(s), s).red > 0;
  });
}

std::vector<glm::dvec2> predicted_curve(const PlanePair& s, int bits, int height) {
  std::vector<glm::dvec2> curve;
  for (int i = 20; i <= 120; ++i) {
    PlanePair at = s;
    at.near = s.far / std::pow(10.0, i / 20.0);
    curve.push_back({std::pow(10.0, i / 20.0), at.predicted_separation(bits, height) / s.distance});
  }
  return curve;
}

std::vector<glm::dvec2> measured_curve(const PlanePair& s, int bits, int height,
                                       const std::function<Image(const PlanePair&)>& render) {
  std::vector<glm::dvec2> curve;
  for (int i = 3; i <= 12; ++i) {
    PlanePair at = s;
    at.near = s.far / std::pow(10.0, i / 2.0);
    const double found = measured_separation(at, bits, height, render);
    if (!std::isnan(found)) curve.push_back({std::pow(10.0, i / 2.0), found / s.distance});
  }
  return curve;
}

}  // namespace cglab::zfighting
