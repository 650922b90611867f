// The picture of demos/accum_ops.cpp around its glAccum calls: where the three rows of five grey
// patches go, the table's value of every patch (reference/accum_model.h), the labels with the
// lecture's formulas and the GL calls, and the benchmark's reference picture.
//
// Contract: Layout places everything in window pixels (y up) of a width × height frame; the
// functions that draw need a pixel ortho of that frame (toolkit/view.h use_pixel_ortho) and leave
// the colour state as text.h does. The parameters read are op, f, clear, preload and passes.
#pragma once
#include <string>
#include <vector>

#include "backends/gl.h"
#include "core/image.h"
#include "core/params.h"

namespace cglab::accum_ops {

constexpr int kPatches = 5;
constexpr double kColours[kPatches] = {0.2, 0.4, 0.6, 0.8, 1.0};  // k/255 for k = 51, 102, 153, 204, 255
enum Row { kColourRow = 0, kBeforeRow = 1, kAfterRow = 2 };

struct Box {
  int x, y, width, height;  // window pixels, y up
  // A pixel of the patch that no label covers (labels sit in the middle).
  int probe_x() const { return x + width / 8; }
  int probe_y() const { return y + height / 10; }
};

// Where everything goes in a width × height frame: a title band, three rows of five patches with
// their labels on the left, the GL calls at the bottom.
struct Layout {
  Layout(int width, int height);
  // Patch `col` of `row`, rows counted from the top.
  Box cell(int row, int col) const {
    return {label_width + col * patch_step, rows_bottom + (2 - row) * row_height, patch_width, patch_height};
  }
  int width, height, font, margin;
  int label_width, row_height, rows_bottom, patch_width, patch_step, patch_height;
};

// The table's value for each patch after the whole operation (for GL_RETURN before the colour
// buffer clamps it).
std::vector<double> table(const ParamValues& p);

// `image` with the result row's patches at the table's values: the reference of the benchmark.
Image table_picture(const Image& image, const ParamValues& p);

// The call and its formula on top, each row's name and every patch's value (with its 8-bit
// channel below the first row), the set-up calls at the bottom.
void draw_labels(const Layout& l, const ParamValues& p, GLenum op);

}  // namespace cglab::accum_ops
