// Text in a picture: labels, axis titles, legends, numbers. DejaVu Sans (Debian's fonts-dejavu-core:
// Latin, Greek, arrows, maths symbols such as Δ, α, ², ≤) rasterised by FreeType and drawn with
// glWindowPos + glDrawPixels, blended over the frame. Positions are whole window pixels and nothing
// is filtered, so a label has the same pixels on every rasteriser.
//
// Contract: draw() brackets the state it touches (SavedState: glPushAttrib/glPushClientAttrib; the
// bound program) and leaves the context as it found it; it ignores the matrices, the depth and stencil
// tests and lighting. The font is loaded once per process, from $CGLAB_FONT if set; a missing or
// unreadable font is a RuntimeError naming the file.
#pragma once
#include <string_view>

namespace cglab::text {

enum class Align { left, centre, right };

struct Style {
  int pixels = 14;            // the em size
  float r = 1, g = 1, b = 1;  // text colour
  Align align = Align::left;  // where x is: the text's left end, centre or right end
  float box_alpha = 0;        // > 0: a box of box colour behind the text, this opaque
  float box_r = 0, box_g = 0, box_b = 0;
};

// The advance width of `utf8` in pixels at `pixels` em size.
int width(std::string_view utf8, int pixels);
// Ascent and descent of the font at `pixels` em size (both >= 0): a line spans y - descent .. y + ascent.
int ascent(int pixels);
int descent(int pixels);

// Draws `utf8` with its baseline on window row `y` (0 = bottom row) and x placed by style.align.
// Throws RuntimeError for text that is not UTF-8 (it would be a bug in the caller).
void draw(std::string_view utf8, int x, int y, const Style& style = {});

}  // namespace cglab::text
