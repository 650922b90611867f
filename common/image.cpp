#include "image.h"

#include <png.h>
#include <unistd.h>
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "errors.h"

namespace cglab {

namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// libpng reports errors through longjmp; this keeps the setjmp frame free of C++ objects.
bool encode_png(const Image& image, FILE* file, std::string* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    *error = "out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    *error = "libpng failed to encode";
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

}  // namespace

void check_writable(const std::string& path, const std::string& option) {
  struct stat st {};
  if (path.empty()) throw UsageError(option + ": empty path");
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw UsageError(option + " " + path + ": is a folder, not a file");
  }
  const std::string folder = folder_of(path);
  if (access(folder.c_str(), W_OK) != 0) {
    throw UsageError(option + " " + path + ": folder " + folder + " is not writable (" +
                     std::strerror(errno) + ")");
  }
}

void write_png_atomic(const Image& image, const std::string& path) {
  const std::string temp = path + ".tmp." + std::to_string(getpid());
  FILE* file = std::fopen(temp.c_str(), "wb");
  if (!file) throw RuntimeError("cannot write " + path + ": " + std::strerror(errno));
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
  if (ok && std::rename(temp.c_str(), path.c_str()) != 0) {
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
