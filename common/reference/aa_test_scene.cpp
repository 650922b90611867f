#include "reference/aa_test_scene.h"

#include <cmath>
#include <numbers>

namespace cglab::aa {

namespace {

constexpr Rgb8 kBackground{235, 232, 220};
constexpr Rgb8 kStar{20, 20, 36};
constexpr Rgb8 kSquareA{200, 40, 30};
constexpr Rgb8 kSquareB{30, 70, 170};
constexpr Rgb8 kBar{25, 95, 60};
constexpr Rgb8 kSliver{150, 30, 120};

}  // namespace

FlatScene aa_test_scene(int width, int height) {
  FlatScene scene{width, height, kBackground, {}};
  const double w = width, h = height;
  const auto at = [&](double u, double v) { return Point{u * w, v * h}; };

  // Siemens star: 16 wedges, each spanning 360°/32, separated by gaps of the same angle.
  constexpr int kWedges = 16;
  const double cx = 0.30 * w, cy = 0.64 * h, r = 0.27 * std::min(w, h);
  for (int i = 0; i < kWedges; ++i) {
    const double a0 = 2 * std::numbers::pi * (2 * i) / (2 * kWedges);
    const double a1 = 2 * std::numbers::pi * (2 * i + 1) / (2 * kWedges);
    scene.polygons.push_back(
        {{{cx, cy}, {cx + r * std::cos(a0), cy + r * std::sin(a0)}, {cx + r * std::cos(a1), cy + r * std::sin(a1)}},
         kStar});
  }

  // 12 squares in a 3 x 4 grid, square k turned by 7.5°·k; the half diagonal (0.0495 of the frame)
  // stays inside half the grid step (0.06 across, 0.0625 down), so no two overlap.
  constexpr double kHalfSide = 0.035;
  for (int k = 0; k < 12; ++k) {
    const double u = 0.69 + 0.12 * (k % 3), v = 0.90 - 0.125 * (k / 3);
    const double a = 7.5 * k * std::numbers::pi / 180;
    FlatPolygon square{{}, k % 2 == 0 ? kSquareA : kSquareB};
    for (const auto& [su, sv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double x = su * kHalfSide, y = sv * kHalfSide;
      square.vertices.push_back(at(u + x * std::cos(a) - y * std::sin(a), v + x * std::sin(a) + y * std::cos(a)));
    }
    scene.polygons.push_back(square);
  }

  // The bar: its lower edge rises by 1/30 of the width across the frame (1 pixel in 30).
  const double rise = (0.90 * w) / 30;
  scene.polygons.push_back(
      {{{0.05 * w, 0.10 * h}, {0.95 * w, 0.10 * h + rise}, {0.95 * w, 0.16 * h + rise}, {0.05 * w, 0.16 * h}}, kBar});
  // The sliver: from a point on the left to 1.5 % of the height on the right.
  scene.polygons.push_back({{at(0.05, 0.25), at(0.95, 0.235), at(0.95, 0.25)}, kSliver});
  return scene;
}

}  // namespace cglab::aa
