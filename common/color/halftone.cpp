#include "color/halftone.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cglab::halftone {

namespace {

// Bayer's matrix of side 2^m, row-major with row 0 at the top (as it is printed).
std::vector<int> bayer_top_first(int side) {
  std::vector<int> d = {0};
  for (int n = 1; n < side; n *= 2) {
    std::vector<int> next(size_t(4) * n * n);
    constexpr int kD2[2][2] = {{0, 2}, {3, 1}};
    for (int y = 0; y < 2 * n; ++y) {
      for (int x = 0; x < 2 * n; ++x) {
        next[size_t(y) * 2 * n + x] = 4 * d[size_t(y % n) * n + x % n] + kD2[y / n][x / n];
      }
    }
    d = std::move(next);
  }
  return d;
}

}  // namespace

DitherMatrix dither_matrix(int n) {
  if (n < 1 || n > 16) throw std::invalid_argument("dither_matrix: n must be 1..16");
  int side = 1;
  while (side < n) side *= 2;
  const std::vector<int> bayer = bayer_top_first(side);
  // The n×n corner, rows flipped so that row 0 is the bottom, values replaced by their rank.
  std::vector<int> corner(size_t(n) * n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) corner[size_t(n - 1 - y) * n + x] = bayer[size_t(y) * side + x];
  }
  std::vector<int> order(corner.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return corner[a] < corner[b]; });
  DitherMatrix m{n, std::vector<int>(corner.size())};
  for (size_t rank = 0; rank < order.size(); ++rank) m.d[order[rank]] = int(rank);
  return m;
}

int level_of(double intensity, int n) { return int(std::floor(std::clamp(intensity, 0.0, 1.0) * n * n + 0.5)); }

std::array<std::uint8_t, 128> stipple(const DitherMatrix& m, int level) {
  if (32 % m.n != 0) throw std::invalid_argument("stipple: n must divide 32");
  std::array<std::uint8_t, 128> mask{};
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      if (m.lit(level, x, y)) mask[size_t(y) * 4 + x / 8] |= std::uint8_t(0x80 >> (x % 8));
    }
  }
  return mask;
}

std::vector<std::uint8_t> bitmap(const DitherMatrix& m, int level, int width, int height, int zoom) {
  const int row_bytes = (width + 7) / 8;
  std::vector<std::uint8_t> bits(size_t(row_bytes) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (m.lit(level, x / zoom, y / zoom)) bits[size_t(y) * row_bytes + x / 8] |= std::uint8_t(0x80 >> (x % 8));
    }
  }
  return bits;
}

}  // namespace cglab::halftone
