// The font of every text cglab shows: DejaVu Sans (Debian's fonts-dejavu-core), which has the Greek
// letters and mathematical symbols of the lecture's formulas; CGLAB_FONT names another TrueType file.
#pragma once
#include <cstdlib>
#include <string>

namespace cglab {

inline std::string font_path() {
  const char* env = std::getenv("CGLAB_FONT");
  return env && *env ? env : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

}  // namespace cglab
