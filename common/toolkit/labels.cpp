#include "toolkit/labels.h"

#include <algorithm>

namespace cglab {

void LabelSet::begin(int pixels, int frame_width) {
  boxes_.clear();
  pixels_ = pixels;
  frame_width_ = frame_width;
}

void LabelSet::draw(const std::string& label, int x, int y, text::Align align) {
  const int w = text::width(label, pixels_);
  int left = align == text::Align::left ? x : align == text::Align::right ? x - w : x - w / 2;
  left = std::clamp(left, 2, std::max(2, frame_width_ - 2 - w));
  boxes_.push_back(
      {left - 2, y - text::descent(pixels_) - 2, w + 4, text::ascent(pixels_) + text::descent(pixels_) + 4});
  text::draw(label, left, y, {.pixels = pixels_, .box_alpha = 0.55f});
}

bool LabelSet::covers(int x, int y) const {
  return std::any_of(boxes_.begin(), boxes_.end(),
                     [&](const Box& r) { return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height; });
}

}  // namespace cglab
