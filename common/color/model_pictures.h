// The pictures of demos/color_models.cpp as CPU geometry (no GL): the orbit view of the 3D models,
// the RGB and CMY cubes, the HSV hexcone, the CIE L*a*b* slice and the slide's HSV example, and the
// colour the model gives every point of them, which the demo's metrics check real pixels against.
//
// Contract: the demo draws with the same numbers (OrbitView's glOrtho and rotations, the corners,
// the grid); window coordinates are pixels with y up, window depth 0..1 as glDepthRange's default.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "color/color_models.h"
#include "color/picture.h"
#include "core/image.h"
#include "core/params.h"

namespace cglab::color {

struct Vec3 {
  double x, y, z;
};

// The 3D models' view: glOrtho over x in [-aspect, aspect], y and z in [-1, 1]·(1, 3), the model
// turned by rot_x about x after rot_y about y. The same transform on the CPU places the labels
// and takes pixels back to model coordinates.
struct OrbitView {
  int width, height;
  double rot_x, rot_y;  // degrees
  double aspect() const { return double(width) / height; }
  Vec3 eye_of(Vec3 m) const;    // model to eye coordinates (the rotations)
  Vec3 model_of(Vec3 e) const;  // and back
  // Window pixels (y up) and window depth 0..1.
  Vec3 window_of(Vec3 m) const;
  Vec3 model_at(double wx, double wy, double depth) const;
  bool faces_eye(Vec3 normal) const { return eye_of(normal).z > 1e-9; }
};

// The cube around the origin, kCubeSide wide; corner k has coordinates (k & 1, k >> 1 & 1, k >> 2 & 1).
constexpr double kCubeSide = 0.85;
inline Vec3 corner_coordinates(int k) { return {double(k & 1), double(k >> 1 & 1), double(k >> 2 & 1)}; }
constexpr int kCubeFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};

// RGB cube: position (r, g, b) - 0.5 has colour (r, g, b). CMY cube: position (c, m, y) - 0.5 has
// colour (1 - c, 1 - m, 1 - y), the lecture's duality.
Rgb cube_colour(bool cmy, Vec3 c);

// The hexcone: apex (black, V = 0) at y = kApex, the hexagon V = 1 at y = kTop with radius kRadius;
// corner i has hue 60°·i, counter-clockwise seen from above.
constexpr double kApex = -0.55, kTop = 0.5, kRadius = 0.62;
Vec3 hexagon_corner(int i);
// The HSV colour of a point of the solid hexcone: V from the height, then H and S from where the
// point lies in the hexagon of that height (S = 1 on its rim).
Rgb hexcone_colour(Vec3 p);

// The L*a*b* slice: a* to the right, b* up, each over [-kLabRange, kLabRange].
constexpr double kLabRange = 110;
double lab_axis(double fraction);  // a* or b* at `fraction` (0..1) of the square's side
// The slice's square: the largest that leaves room for the title above and the axis labels.
Rect lab_square(int width, int height, int text_px);

// Grid vertex (i, j) of `cells`, and whether each cell is drawn: all four corners inside sRGB.
struct LabGrid {
  int cells;
  std::vector<Rgb> vertex;   // (cells+1)² colours, row by row from the bottom
  std::vector<bool> inside;  // (cells+1)² in-gamut flags
  LabGrid(double lightness, int cells);
  bool cell_drawn(int i, int j) const;
};

// The slide's example (or any H, S, V) worked through the lecture's steps, with the calculator's lines.
std::vector<std::string> swatch_lines(const Hsv& hsv);
// Top left, the worked steps below it.
Rect swatch_rect(int width, int height);

// The 8-bit differences of compared pixels from the model's colours, over all three channels.
struct ErrorSum {
  double max = 0, total = 0;
  long count = 0;
  void add(const std::uint8_t* got, const Rgb8& want);
  double mean() const { return count ? total / (3.0 * count) : 0; }
};

// The cubes and the hexcone (`model` rgb_cube, cmy_cube or hsv_hexcone): every pixel the depth
// buffer covers (`depth`, bottom row first, < 1) and `skip` leaves in, its centre taken back
// through the depth to model coordinates, against the model's colour there.
ErrorSum compare_solid(const Image& image, const std::vector<float>& depth, const std::string& model,
                       const OrbitView& view, const std::function<bool(int, int)>& skip);

// The slice: every in-gamut pixel of the square against the exact colour at its centre (cells
// with a corner outside sRGB are not drawn: counted, not compared), and the gamut's extent.
struct LabCheck {
  ErrorSum error;
  long in_gamut = 0, in_gamut_not_drawn = 0;
  double gamut_fraction = 0, a_min = 1e9, a_max = -1e9, b_min = 1e9, b_max = -1e9;
};
LabCheck compare_lab_slice(const Image& image, double lightness, int cells, int text_px,
                           const std::function<bool(int, int)>& skip);

// A label of the pictures: `text` with its baseline at window pixel row y, x its left end, centre or
// right end. The demo draws them in order, each moved inside the frame where it would stick out.
struct Label {
  enum class Align { left, centre, right };
  std::string text;
  int x, y;
  Align align = Align::left;
};
// The visible corners of a cube with their names and coordinates, and the title.
std::vector<Label> cube_labels(const OrbitView& view, bool cmy, int text_px);
// The six hues at the hexagon's corners, the black apex, the title and what H, S, V are.
std::vector<Label> hexcone_labels(const OrbitView& view, int text_px);
// The a* and b* ticks around the slice's square and the title.
std::vector<Label> lab_labels(const Rect& square, double lightness, int width, int height, int text_px);
// The swatch's heading and the lecture's steps below it.
std::vector<Label> swatch_labels(const Rect& swatch, const Hsv& hsv, int text_px);

// The demo's metrics for the parameters model, rot_x, rot_y, lightness, cells, hue, saturation and
// value: the solids' and the slice's errors as above (max_error_lsb, mean_error_lsb,
// compared_pixels; the slice's gamut besides), the swatch's centre pixel against the bytes of its
// HSV colour and the steps C, X, m. `depth` is the depth buffer, bottom row first.
std::vector<std::pair<std::string, double>> model_metrics(const ParamValues& p, const Image& image,
                                                          const std::vector<float>& depth, int text_px,
                                                          const std::function<bool(int, int)>& skip);

}  // namespace cglab::color
