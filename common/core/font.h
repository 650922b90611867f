// The font of every text cglab shows: DejaVu Sans (Debian's fonts-dejavu-core), which has the Greek
// letters and mathematical symbols of the lecture's formulas; CGLAB_FONT names another TrueType file.
#pragma once
#include <cstdlib>
#include <string>

#include "core/errors.h"
#include "core/files.h"

namespace cglab {

inline std::string font_path() {
  const char* env = std::getenv("CGLAB_FONT");
  return env && *env ? env : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

constexpr const char* kFontAdvice = " (install fonts-dejavu-core, or set CGLAB_FONT to a TrueType file)";

// What `who` (the part of cglab that shows text) says about a font file that is no font.
inline RuntimeError font_error(const std::string& who) {
  return RuntimeError(who + ": cannot load the font " + font_path() + kFontAdvice);
}

// The font file's bytes, through the one input reader (a regular file of at most 64 MiB, so a
// CGLAB_FONT that names a FIFO or a device cannot block); RuntimeError("WHO: cannot read PATH:
// reason (advice)") where it cannot be read. Whether the bytes are a font is for the caller's font
// library to say (then font_error).
inline std::string read_font_file(const std::string& who) {
  try {
    return read_input_file(font_path(), std::size_t{64} << 20);
  } catch (const RuntimeError& e) {
    throw RuntimeError(who + ": " + e.what() + kFontAdvice);
  }
}

}  // namespace cglab
