#include "compare/compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "compare/pixel_match.h"
#include "core/errors.h"
#include "core/files.h"

namespace cglab {

namespace {

constexpr std::size_t kMaxTableBytes = std::size_t(1) << 20;

Tolerance parse_tolerance(const nlohmann::json& entry, const Tolerance& base) {
  Tolerance t = base;
  // Read as numbers and range-checked before narrowing: a value like 1e20 must not wrap.
  const auto number = [&](const char* key, double base_value, double max) {
    const double v = entry.value(key, base_value);
    if (!(v >= 0 && v <= max) || v != std::floor(v))
      throw RuntimeError(std::string("tolerance table: ") + key + " must be an integer 0.." +
                         (max < 1e9 ? std::to_string(int(max)) : "1e9"));
    return v;
  };
  t.threshold_lsb = int(number("threshold_lsb", base.threshold_lsb, 255));
  t.max_failing_pixels = long(number("max_failing_pixels", double(base.max_failing_pixels), 1e9));
  t.ramp_step_lsb = int(number("ramp_step_lsb", base.ramp_step_lsb, 255));
  t.max_ramp_pixels = long(number("max_ramp_pixels", double(base.max_ramp_pixels), 1e9));
  t.max_edge_pixels = long(number("max_edge_pixels", double(base.max_edge_pixels), 1e9));
  t.edge_reach_px = int(number("edge_reach_px", base.edge_reach_px, 3));
  t.reason = entry.value("reason", base.reason);
  return t;
}

OIIO::ImageBuf wrap(const Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  return OIIO::ImageBuf(spec, const_cast<std::uint8_t*>(image.rgb.data()));
}

}  // namespace

Tolerance tolerance_for(const std::string& table_path, const std::string& demo, const std::string& variant) {
  const std::string text = read_input_file(table_path, kMaxTableBytes);
  nlohmann::json table;
  try {
    table = nlohmann::json::parse(text);
    Tolerance t = parse_tolerance(table.at("default"), Tolerance{});
    const auto& overrides = table.value("overrides", nlohmann::json::object());
    if (overrides.contains(demo)) t = parse_tolerance(overrides.at(demo), t);
    if (overrides.contains(demo + "/" + variant)) t = parse_tolerance(overrides.at(demo + "/" + variant), t);
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw RuntimeError("tolerance table " + table_path + ": " + e.what());
  }
}

CompareResult compare_images(const Image& frame, const Image& golden, const Tolerance& tolerance) {
  if (frame.width != golden.width || frame.height != golden.height) {
    throw RuntimeError("golden is " + std::to_string(golden.width) + "x" + std::to_string(golden.height) +
                       ", frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height));
  }
  CompareResult result;
  result.tolerance = tolerance;
  if (frame.rgb == golden.rgb) {  // most renders on the golden's own rasterizer: nothing to measure
    result.passed = true;
    return result;
  }
  const OIIO::ImageBuf a = wrap(frame), b = wrap(golden);
  // Half an LSB above the threshold so that a difference of exactly threshold_lsb passes.
  const float fail = (tolerance.threshold_lsb + 0.5f) / 255.0f;
  const float warn = 0.5f / 255.0f;  // any difference at all
  // OIIO sets r.error whenever a pixel fails; nwarn counts every pixel over `warn`, fails included.
  const auto r = OIIO::ImageBufAlgo::compare(a, b, fail, warn, OIIO::ROI::All(), 1);
  result.max_error_lsb = std::round(r.maxerror * 255.0);
  result.mean_error_lsb = r.meanerror * 255.0;
  result.rms_error_lsb = r.rms_error * 255.0;
  result.differing_pixels = static_cast<long>(r.nwarn);
  const PixelCounts counts =
      count_matches(frame, golden, tolerance.threshold_lsb, tolerance.ramp_step_lsb, tolerance.edge_reach_px);
  result.failing_pixels = counts.unexplained;
  result.ramp_pixels = counts.ramp;
  result.edge_pixels = counts.edge;
  result.passed = counts.unexplained <= tolerance.max_failing_pixels && counts.ramp <= tolerance.max_ramp_pixels &&
                  counts.edge <= tolerance.max_edge_pixels;
  return result;
}

Image amplified_difference(const Image& frame, const Image& golden, const Tolerance& tolerance) {
  // Over the threshold, the colour says what the comparison made of the pixel (pixel_match.h).
  static const std::uint8_t kClassColour[4][3] = {{0, 0, 0}, {0, 160, 255}, {255, 200, 0}, {255, 0, 0}};
  Image diff = frame;
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const std::uint8_t* a = frame.pixel(x, y);
      const std::uint8_t* b = golden.pixel(x, y);
      std::uint8_t* d = diff.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int e = std::abs(int(a[c]) - int(b[c]));
        worst = std::max(worst, e);
        d[c] = static_cast<std::uint8_t>(std::min(255, e * 32));
      }
      if (worst > tolerance.threshold_lsb) {
        const PixelMatch match =
            match_pixel(frame, golden, x, y, tolerance.threshold_lsb, tolerance.ramp_step_lsb, tolerance.edge_reach_px);
        std::copy_n(kClassColour[int(match)], 3, d);
      }
    }
  }
  return diff;
}

}  // namespace cglab

extern "C" const cglab::CompareApi* cglab_compare_api() {
  static const cglab::CompareApi api{cglab::tolerance_for, cglab::compare_images, cglab::amplified_difference};
  return &api;
}
