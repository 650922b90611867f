// Halftoning, lecture 7.1 "Halbtonverfahren": an n×n cell of bi-level pixels shows n²+1 intensity
// levels; a dither matrix D (a permutation of 0 .. n²-1) orders the cell's pixels, and level k
// lights exactly the pixels with D < k, so each pattern contains the one before it and has the
// mean k/n². Ordered dithering of an image lights pixel (x, y) when D[y mod n][x mod n] < k(x, y),
// k the intensity's level.
//
// Coordinates are window pixels: x to the right, y up from the bottom row, as GL's polygon stipple
// and glBitmap address them. D is row-major, row 0 at the bottom.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace cglab::halftone {

struct DitherMatrix {
  int n = 0;
  std::vector<int> d;  // n*n entries, row-major, row 0 at the bottom
  int at(int x, int y) const { return d[std::size_t(y % n) * n + std::size_t(x % n)]; }
  // Whether level k (0 .. n²) lights window pixel (x, y).
  bool lit(int level, int x, int y) const { return at(x, y) < level; }
};

// n = 2^m: Bayer's matrix (D2 = [0 2; 3 1] from the top, D2n = 4·Dn + D2 per quadrant). Other n
// (2 .. 16): the n×n corner of the next larger Bayer matrix, its values replaced by their rank,
// which keeps the lit pixels spread out.
DitherMatrix dither_matrix(int n);

// The level 0 .. n² that shows `intensity` (0 .. 1): round(intensity·n²), halves up.
int level_of(double intensity, int n);

// glPolygonStipple's 32×32 mask of level k: 32 rows from the bottom, 4 bytes each, the leftmost
// pixel in the most significant bit (GL_UNPACK_LSB_FIRST false). Needs n dividing 32 so that the
// pattern repeats seamlessly across the window.
std::array<std::uint8_t, 128> stipple(const DitherMatrix& m, int level);

// glBitmap's bits for level k over width×height pixels, the pattern anchored at the bitmap's
// bottom-left pixel and each pattern pixel enlarged to zoom×zoom: rows from the bottom, each row
// padded to whole bytes (GL_UNPACK_ALIGNMENT 1), the leftmost pixel in the most significant bit.
std::vector<std::uint8_t> bitmap(const DitherMatrix& m, int level, int width, int height, int zoom);

}  // namespace cglab::halftone
