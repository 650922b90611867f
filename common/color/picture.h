// What the colour demos' pictures share: rectangles in window pixels and the size of their text.
#pragma once
#include <algorithm>

namespace cglab::color {

struct Rect {
  int x, y, width, height;  // window pixels, y up
  bool contains(int px, int py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

// The text size of a frame `height` pixels tall: a 22nd of it, 10 to 28 pixels.
inline int text_pixels(int height) { return std::clamp(height / 22, 10, 28); }

}  // namespace cglab::color
