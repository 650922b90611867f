// The one test scene of every scene anti-aliasing technique (ssaa, msaa, post_aa, accumulation):
// flat-coloured convex polygons on a light background, none overlapping another, so that its exact
// box-filtered image is box_filter(aa_test_scene(w, h)) (reference/box_filter.h).
//
// What it holds, in shares of the window (it scales with the frame):
// - a Siemens star: 16 dark wedges of 11.25° around a centre, thinner than a pixel near it;
// - 12 squares turned by 0°, 7.5°, ..., 82.5°: hard edges at many angles;
// - a bar whose lower edge climbs 1 pixel in 30 (near-horizontal), and a sliver (a triangle 1.5 %
//   of the height at one end, 0 at the other) that falls apart into dashes without anti-aliasing.
#pragma once
#include "reference/box_filter.h"

namespace cglab::aa {

FlatScene aa_test_scene(int width, int height);

}  // namespace cglab::aa
