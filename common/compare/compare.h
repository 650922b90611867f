// Golden-image comparison with OpenImageIO (ImageBufAlgo::compare) and the tolerance table
// golden/tolerances.json. Lives in lib/libcglab_compare.so: OpenImageIO costs ~190 ms and 123 MB
// before main, so a render loads it only when it compares (--compare), and the suite and the tests
// load it once for all images.
#pragma once
#include <string>

#include "core/image.h"

namespace cglab {

// A pixel over threshold_lsb is explained as a ramp or an edge one pixel away, or a mix of the
// golden's values within edge_reach_px, where it can be (compare/pixel_match.h); the comparison fails when the
// unexplained pixels, the ramp pixels or the edge pixels are more than their budget.
struct Tolerance {
  int threshold_lsb = 0;        // a pixel differs when a channel differs by more than this
  long max_failing_pixels = 0;  // pixels that no position tolerance explains
  int ramp_step_lsb = 0;        // the largest step between neighbouring golden pixels that is a ramp
  long max_ramp_pixels = 0;     // pixels explained as a ramp shifted by up to one pixel
  long max_edge_pixels = 0;     // pixels explained as an edge or line moved within edge_reach_px
  int edge_reach_px = 1;        // how far the golden pixels lie that a mixed edge pixel may be between (pixel_match.h)
  std::string reason;           // why, from the table
};

struct CompareResult {
  bool passed = false;
  double max_error_lsb = 0;
  double mean_error_lsb = 0;
  double rms_error_lsb = 0;
  long failing_pixels = 0;    // pixels over threshold_lsb that no position tolerance explains
  long ramp_pixels = 0;       // pixels over threshold_lsb explained as a shifted ramp
  long edge_pixels = 0;       // pixels over threshold_lsb explained as an edge moved within edge_reach_px
  long differing_pixels = 0;  // pixels with any difference at all
  Tolerance tolerance;
};

// One line for a person: what failed against what was allowed, e.g. "0 px unexplained (0 allowed),
// 348 edge px (16 allowed), 0 ramp px (16 allowed), max 255 LSB".
inline std::string describe(const CompareResult& r) {
  const Tolerance& t = r.tolerance;
  return std::to_string(r.failing_pixels) + " px unexplained (" + std::to_string(t.max_failing_pixels) + " allowed), " +
         std::to_string(r.edge_pixels) + " edge px (" + std::to_string(t.max_edge_pixels) + " allowed), " +
         std::to_string(r.ramp_pixels) + " ramp px (" + std::to_string(t.max_ramp_pixels) + " allowed), max " +
         std::to_string(int(r.max_error_lsb)) + " LSB";
}

// The tolerance of golden/<demo>/<variant>.png: the override for "demo/variant" or for "demo",
// else the default. Throws RuntimeError when the table is missing or malformed.
Tolerance tolerance_for(const std::string& table_path, const std::string& demo, const std::string& variant);

// Compares a frame with its golden. Throws RuntimeError when their sizes differ.
CompareResult compare_images(const Image& frame, const Image& golden, const Tolerance& tolerance);

// |frame - golden| amplified 32 times (1 LSB becomes visible); a pixel over the threshold in the
// colour of what the comparison made of it: red unexplained, yellow an edge pixel, blue a ramp pixel.
Image amplified_difference(const Image& frame, const Image& golden, const Tolerance& tolerance);

// The entry points a demo finds with dlsym in libcglab_compare.so.
struct CompareApi {
  Tolerance (*tolerance_for)(const std::string&, const std::string&, const std::string&);
  CompareResult (*compare_images)(const Image&, const Image&, const Tolerance&);
  Image (*amplified_difference)(const Image&, const Image&, const Tolerance&);
};

}  // namespace cglab

extern "C" const cglab::CompareApi* cglab_compare_api();
