// Golden-image comparison with OpenImageIO (ImageBufAlgo::compare) and the tolerance table
// golden/tolerances.json. Lives in lib/libcglab_compare.so: OpenImageIO costs ~190 ms and 123 MB
// before main, so a render loads it only when it compares (--compare), and the suite and the tests
// load it once for all images.
#pragma once
#include <string>

#include "core/image.h"

namespace cglab {

struct Tolerance {
  int threshold_lsb = 0;        // a pixel fails when a channel differs by more than this
  long max_failing_pixels = 0;  // the comparison fails when more pixels than this fail
  std::string reason;           // why, from the table
};

struct CompareResult {
  bool passed = false;
  double max_error_lsb = 0;
  double mean_error_lsb = 0;
  double rms_error_lsb = 0;
  long failing_pixels = 0;    // pixels over threshold_lsb
  long differing_pixels = 0;  // pixels with any difference at all
  Tolerance tolerance;
};

// The tolerance of golden/<demo>/<variant>.png: the override for "demo/variant" or for "demo",
// else the default. Throws RuntimeError when the table is missing or malformed.
Tolerance tolerance_for(const std::string& table_path, const std::string& demo, const std::string& variant);

// Compares a frame with its golden. Throws RuntimeError when their sizes differ.
CompareResult compare_images(const Image& frame, const Image& golden, const Tolerance& tolerance);

// |frame - golden| amplified 32 times (1 LSB becomes visible), pixels over the threshold in red.
Image amplified_difference(const Image& frame, const Image& golden, const Tolerance& tolerance);

// The entry points a demo finds with dlsym in libcglab_compare.so.
struct CompareApi {
  Tolerance (*tolerance_for)(const std::string&, const std::string&, const std::string&);
  CompareResult (*compare_images)(const Image&, const Image&, const Tolerance&);
  Image (*amplified_difference)(const Image&, const Image&, const Tolerance&);
};

}  // namespace cglab

extern "C" const cglab::CompareApi* cglab_compare_api();
