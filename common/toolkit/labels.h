// Text labels over a picture whose pixels a measurement counts: each label is drawn on a
// half-transparent box, moved inside the frame where it would stick out, and its box is
// remembered, so that the metrics can leave the pixels under it out.
//
// Contract: draws with text.h in window pixels (y up) of the current frame; needs nothing else of
// GL's state and leaves what text::draw leaves.
#pragma once
#include <string>
#include <vector>

#include "toolkit/text.h"

namespace cglab {

class LabelSet {
 public:
  // Forgets the last frame's labels; text `pixels` tall in a frame `frame_width` wide.
  void begin(int pixels, int frame_width);
  int pixels() const { return pixels_; }

  // `text` with its baseline at y, x its left end, centre or right end (as `align` says).
  void draw(const std::string& text, int x, int y, text::Align align = text::Align::left);

  // Whether window pixel (x, y) lies under a label drawn since begin().
  bool covers(int x, int y) const;

 private:
  struct Box {
    int x, y, width, height;
  };
  std::vector<Box> boxes_;
  int pixels_ = 12, frame_width_ = 0;
};

}  // namespace cglab
