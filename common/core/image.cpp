#include "core/image.h"

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/errors.h"

namespace cglab {

namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

void record_png_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void ignore_png_warning(png_structp, png_const_charp) {}

// libpng reports errors through longjmp; this keeps the setjmp frame free of C++ objects.
bool encode_png(const Image& image, FILE* file, std::string* error) {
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
  png_init_io(png, file);
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Decodes into `image`; on failure returns false with libpng's message in *error.
bool decode_png(FILE* file, Image* image, std::string* error) {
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
  png_init_io(png, file);
  png_read_info(png, info);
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

}  // namespace

Image read_png(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw RuntimeError("cannot read " + path + ": " + std::strerror(errno));
  Image image;
  std::string error;
  const bool ok = decode_png(file, &image, &error);
  std::fclose(file);
  if (!ok) throw RuntimeError("cannot read " + path + ": " + error);
  return image;
}

void check_writable(const std::string& path, const std::string& option) {
  struct stat st {};
  if (path.empty()) throw UsageError(option + ": empty path");
  // The file is replaced by a rename, so only a regular file (or a link to one) may stand there.
  if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw UsageError(option + " " + path + ": is not a regular file");
  }
  const std::string folder = folder_of(path);
  if (access(folder.c_str(), W_OK) != 0) {
    throw UsageError(option + " " + path + ": folder " + folder + " is not writable (" + std::strerror(errno) + ")");
  }
}

void write_png_atomic(const Image& image, const std::string& path) {
  // A link is followed: the file it names is replaced, with its permissions.
  char resolved[PATH_MAX];
  struct stat old {};
  const bool exists = stat(path.c_str(), &old) == 0;
  if (exists && !S_ISREG(old.st_mode)) throw RuntimeError("cannot write " + path + ": not a regular file");
  const std::string target = exists && realpath(path.c_str(), resolved) ? std::string(resolved) : path;
  const std::string temp = target + ".tmp." + std::to_string(getpid());
  FILE* file = std::fopen(temp.c_str(), "wb");
  if (!file) throw RuntimeError("cannot write " + path + ": " + std::strerror(errno));
  if (exists) fchmod(fileno(file), old.st_mode & 07777);
  std::string error;
  bool ok = encode_png(image, file, &error);
  if (std::fflush(file) != 0 || std::ferror(file)) {
    ok = false;
    error = std::strerror(errno);
  }
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    error = std::strerror(errno);
  }
  if (ok && std::rename(temp.c_str(), target.c_str()) != 0) {
    ok = false;
    error = std::strerror(errno);
  }
  if (!ok) {
    std::remove(temp.c_str());
    throw RuntimeError("cannot write " + path + ": " + error);
  }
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
