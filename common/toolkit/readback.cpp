#include "toolkit/readback.h"

#include <algorithm>
#include <vector>

#include "backends/gl.h"

namespace cglab {

Image read_frame(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<size_t>(width) * height * 3);
  std::vector<std::uint8_t> bottom_up(image.rgb.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(&bottom_up[(height - 1 - y) * row], row, &image.rgb[y * row]);
  }
  return image;
}

}  // namespace cglab
