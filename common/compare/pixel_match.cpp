#include "compare/pixel_match.h"

#include <algorithm>
#include <cstdlib>

namespace cglab {

namespace {

int largest_channel_difference(const std::uint8_t* a, const std::uint8_t* b) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
  return worst;
}

// Whether some s in [0, 1] puts every channel of v within t of p + s·(q − p).
bool on_blend(const std::uint8_t* v, const std::uint8_t* p, const std::uint8_t* q, int t) {
  double lo = 0, hi = 1;
  for (int c = 0; c < 3; ++c) {
    const int step = int(q[c]) - int(p[c]), off = int(v[c]) - int(p[c]);
    if (step == 0) {
      if (std::abs(off) > t) return false;
      continue;
    }
    double s0 = double(off - t) / step, s1 = double(off + t) / step;
    if (s0 > s1) std::swap(s0, s1);
    lo = std::max(lo, s0);
    hi = std::min(hi, s1);
  }
  return lo <= hi;
}

// Whether every channel of v lies within t of [min, max] of `reference` within `reach` of (x, y).
bool in_neighbourhood_range(const std::uint8_t* v, const Image& reference, int x, int y, int t, int reach) {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  for (int qy = std::max(0, y - reach); qy <= std::min(reference.height - 1, y + reach); ++qy) {
    for (int qx = std::max(0, x - reach); qx <= std::min(reference.width - 1, x + reach); ++qx) {
      const std::uint8_t* q = reference.pixel(qx, qy);
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], int(q[c]));
        hi[c] = std::max(hi[c], int(q[c]));
      }
    }
  }
  for (int c = 0; c < 3; ++c) {
    if (v[c] < lo[c] - t || v[c] > hi[c] + t) return false;
  }
  return true;
}

PixelMatch match_one_way(const Image& image, const Image& reference, int x, int y, int t, int ramp_step, int reach) {
  const std::uint8_t* v = image.pixel(x, y);
  const std::uint8_t* p = reference.pixel(x, y);
  if (largest_channel_difference(v, p) <= t) return PixelMatch::exact;
  PixelMatch best = PixelMatch::unexplained;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if ((dx == 0 && dy == 0) || qx < 0 || qy < 0 || qx >= image.width || qy >= image.height) continue;
      const std::uint8_t* q = reference.pixel(qx, qy);
      if (!on_blend(v, p, q, t)) continue;
      if (largest_channel_difference(p, q) <= ramp_step) return PixelMatch::ramp;
      best = PixelMatch::edge;
    }
  }
  if (best == PixelMatch::unexplained && in_neighbourhood_range(v, reference, x, y, t, reach)) best = PixelMatch::edge;
  return best;
}

}  // namespace

PixelMatch match_pixel(const Image& image, const Image& reference, int x, int y, int threshold_lsb, int ramp_step_lsb,
                       int reach_px) {
  return std::max(match_one_way(image, reference, x, y, threshold_lsb, ramp_step_lsb, reach_px),
                  match_one_way(reference, image, x, y, threshold_lsb, ramp_step_lsb, reach_px));
}

PixelCounts count_matches(const Image& image, const Image& reference, int threshold_lsb, int ramp_step_lsb,
                          int reach_px) {
  PixelCounts counts;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const PixelMatch m = match_pixel(image, reference, x, y, threshold_lsb, ramp_step_lsb, reach_px);
      if (m == PixelMatch::exact) continue;
      ++counts.over_threshold;
      if (m == PixelMatch::ramp) ++counts.ramp;
      if (m == PixelMatch::edge) ++counts.edge;
      if (m == PixelMatch::unexplained) ++counts.unexplained;
    }
  }
  return counts;
}

}  // namespace cglab
