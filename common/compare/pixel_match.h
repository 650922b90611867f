// The position-tolerant part of the golden comparison, in the spirit of dEQP's fuzzy and
// position-deviation compares: what another conformant rasterizer may change in a picture. GL
// leaves open which pixels an edge through (or within the sub-pixel precision of) a pixel centre
// covers, lets a line fragment lie one pixel from the diamond-exit rule's, and leaves the precision
// of interpolation to the implementation. So a pixel that differs from its golden by more than the
// threshold is still explained when it lies (per channel, within the threshold) on the blend from
// its golden pixel to one of the golden's 8 neighbours: across a step larger than ramp_step_lsb
// that is an edge one pixel away, across a smaller one an interpolated ramp shifted by at most
// one pixel. Where several edges or lines meet, cross or are blended, or where an edge is averaged
// over jittered images (the accumulation buffer), a sub-pixel move gives a mix of more than two of
// the golden's values: such a pixel is still an edge pixel when each channel lies within the
// threshold of [min, max] of the golden's pixels within `reach_px` (1: the 3×3 neighbourhood; 2
// where both pictures may put a line one pixel from the ideal one, in opposite directions). On a
// flat area there is no blend to lie on and no range, so the threshold alone decides. The check
// runs both ways (frame against golden and golden against frame), so a thin line that vanishes is
// not explained by the background beside it.
#pragma once
#include "core/image.h"

namespace cglab {

enum class PixelMatch { exact, ramp, edge, unexplained };

struct PixelCounts {
  long over_threshold = 0;  // pixels with a channel more than threshold_lsb from the golden
  long ramp = 0;            // of those, explained as an interpolated ramp shifted by up to one pixel
  long edge = 0;            // explained as an edge or line moved (or mixed) within reach_px
  long unexplained = 0;     // the rest
};

// How pixel (x, y) of `image` matches `reference` (same size), the worse of both directions.
PixelMatch match_pixel(const Image& image, const Image& reference, int x, int y, int threshold_lsb, int ramp_step_lsb,
                       int reach_px = 1);

// match_pixel over the whole frame. The images must have the same size.
PixelCounts count_matches(const Image& image, const Image& reference, int threshold_lsb, int ramp_step_lsb,
                          int reach_px = 1);

}  // namespace cglab
