#include "core/image.h"

#include <png.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/errors.h"
#include "core/files.h"

namespace cglab {

namespace {

// Larger goldens than an 8192x8192 frame (192 MiB of RGB) plus PNG's overhead are no goldens.
constexpr std::size_t kMaxPngBytes = std::size_t(256) << 20;

void record_png_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void ignore_png_warning(png_structp, png_const_charp) {}

void append_png_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

struct PngSource {
  const std::string& bytes;
  size_t offset = 0;
};

void read_png_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (length > source->bytes.size() - source->offset) png_error(png, "truncated file");
  std::memcpy(data, source->bytes.data() + source->offset, length);
  source->offset += length;
}

// libpng reports errors through longjmp; this keeps the setjmp frame free of C++ objects.
bool encode_png(const Image& image, std::string* bytes, std::string* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, record_png_error, ignore_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    *error = "out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {  // *error holds libpng's message
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, bytes, append_png_bytes, flush_nothing);
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Decodes into `image`; on failure returns false with the reason in *error. The size the header
// declares is checked before any pixel memory is taken.
bool decode_png(PngSource* source, Image* image, std::string* error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, record_png_error, ignore_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    *error = "out of memory";
    return false;
  }
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, source, read_png_bytes);
  png_read_info(png, info);
  const png_uint_32 declared_width = png_get_image_width(png, info), declared_height = png_get_image_height(png, info);
  if (declared_width > png_uint_32(kMaxImageSide) || declared_height > png_uint_32(kMaxImageSide)) {
    *error = "its header declares " + std::to_string(declared_width) + "x" + std::to_string(declared_height) +
             ", more than " + std::to_string(kMaxImageSide) + " pixels on a side";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  image->width = static_cast<int>(png_get_image_width(png, info));
  image->height = static_cast<int>(png_get_image_height(png, info));
  image->rgb.resize(static_cast<size_t>(image->width) * image->height * 3);
  rows.resize(image->height);
  for (int y = 0; y < image->height; ++y) rows[y] = image->pixel(0, y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool ends_with_png(const std::string& path) {
  if (path.size() < 4) return false;
  std::string suffix = path.substr(path.size() - 4);
  for (char& c : suffix) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return suffix == ".png";
}

}  // namespace

Image read_png(const std::string& path) {
  const std::string bytes = read_input_file(path, kMaxPngBytes);
  PngSource source{bytes};
  Image image;
  std::string error;
  if (!decode_png(&source, &image, &error)) throw RuntimeError("cannot read " + path + ": " + error);
  return image;
}

void check_png_output(const std::string& path, const std::string& option) {
  // The bytes are PNG whatever the name says: another extension would be a lie.
  if (!path.empty() && !ends_with_png(path)) throw UsageError(option + " " + path + ": the name must end in .png");
  check_output_file(path, option);
}

void write_png_atomic(const Image& image, const std::string& path) {
  std::string bytes, error;
  if (!encode_png(image, &bytes, &error)) throw RuntimeError("cannot write " + path + ": " + error);
  write_file_atomic(path, bytes);
}

ImageError image_error(const Image& a, const Image& reference) {
  if (a.width != reference.width || a.height != reference.height) {
    throw RuntimeError("image_error: frames differ in size");
  }
  ImageError e;
  double sum = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    const int d = std::abs(int(a.rgb[i]) - int(reference.rgb[i]));
    sum += double(d) * d;
    if (d > e.max_lsb) e.max_lsb = d;
  }
  e.rms_lsb = a.rgb.empty() ? 0 : std::sqrt(sum / a.rgb.size());
  return e;
}

}  // namespace cglab
