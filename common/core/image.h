// An 8-bit RGB frame as read back from GL (rows top to bottom), and the atomic PNG writer used for
// every image the project writes: a failed write leaves no half-written file behind.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace cglab {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, top row first

  std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// The largest side of a frame (--size) and of a PNG read_png accepts.
constexpr int kMaxImageSide = 8192;

// Writes `image` to `path` atomically (core/files.h write_file_atomic: no half-written file).
// Throws RuntimeError with the reason when the folder is missing or not writable.
void write_png_atomic(const Image& image, const std::string& path);

// Reads a PNG as 8-bit RGB (grey and alpha are converted). Throws RuntimeError naming the file and
// the reason when it is missing, not a regular file (core/files.h read_input_file), corrupt,
// truncated or declares more than kMaxImageSide pixels on a side; libpng itself prints nothing.
Image read_png(const std::string& path);

// Throws UsageError when a PNG cannot be written to `path`: a name not ending in .png, or what
// core/files.h check_output_file refuses (missing or read-only folder, a folder, a dangling link).
void check_png_output(const std::string& path, const std::string& option);

struct ImageError {
  double rms_lsb = 0;  // root mean square over all channels, in 1/255 steps
  int max_lsb = 0;     // largest channel difference
};
// The difference of two frames of equal size (a bench's error against its reference).
ImageError image_error(const Image& a, const Image& reference);

}  // namespace cglab
