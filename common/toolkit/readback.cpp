#include "toolkit/readback.h"

#include <algorithm>

#include "backends/gl.h"
#include "toolkit/saved_state.h"

namespace cglab {

namespace {

// The pixel-store parameters of tightly packed rows, restored when it goes out of scope.
class TightPixelStore {
 public:
  TightPixelStore() {
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    for (GLenum alignment : {GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT}) glPixelStorei(alignment, 1);
    for (GLenum zero : {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_UNPACK_ROW_LENGTH,
                        GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS}) {
      glPixelStorei(zero, 0);
    }
  }
  ~TightPixelStore() { glPopClientAttrib(); }
  TightPixelStore(const TightPixelStore&) = delete;
  TightPixelStore& operator=(const TightPixelStore&) = delete;
};

// The rows of an 8-bit RGB frame in the other order (top first <-> bottom first).
std::vector<std::uint8_t> flip_rows(const std::vector<std::uint8_t>& rgb, int width, int height) {
  std::vector<std::uint8_t> flipped(rgb.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y) std::copy_n(&rgb[(height - 1 - y) * row], row, &flipped[y * row]);
  return flipped;
}

template <typename T>
BufferValues<T> read_buffer(int width, int height, GLenum format, GLenum type) {
  BufferValues<T> out{width, height, std::vector<T>(static_cast<size_t>(width) * height)};
  const TightPixelStore store;
  glReadPixels(0, 0, width, height, format, type, out.values.data());
  return out;
}

// glDrawPixels at the window origin with the per-fragment tests that would alter it switched off.
void draw_pixels(int width, int height, GLenum format, GLenum type, const void* data) {
  const SavedState saved(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_PIXEL_MODE_BIT);
  const TightPixelStore store;
  for (GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_ALPHA_TEST, GL_SCISSOR_TEST, GL_BLEND, GL_TEXTURE_2D}) {
    glDisable(cap);
  }
  glPixelZoom(1, 1);
  glWindowPos2i(0, 0);
  glDrawPixels(width, height, format, type, data);
}

}  // namespace

Image read_frame(int width, int height) {
  std::vector<std::uint8_t> bottom_up(static_cast<size_t>(width) * height * 3);
  GLint read_binding = 0, sample_buffers = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_binding);
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sample_buffers);
  GLuint resolved = 0, colour = 0;
  if (read_binding == 0 && sample_buffers > 0) {
    // A multisampled default framebuffer (a window's, GLUT_MULTISAMPLE): glReadPixels of it gives
    // one sample per pixel on Mesa 22.3 under Xvfb (docs/anti_aliasing.md), so it is resolved into a
    // one-sample framebuffer object by glBlitFramebuffer first, as the screen shows it.
    GLint draw_binding = 0, renderbuffer_binding = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_binding);
    glGetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer_binding);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, GLuint(renderbuffer_binding));
    glGenFramebuffers(1, &resolved);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_binding));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved);
  }
  {
    const TightPixelStore store;
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  }
  if (resolved != 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &resolved);
    glDeleteRenderbuffers(1, &colour);
  }
  return Image{width, height, flip_rows(bottom_up, width, height)};
}

BufferValues<std::uint8_t> read_stencil(int width, int height) {
  return read_buffer<std::uint8_t>(width, height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE);
}

BufferValues<float> read_depth(int width, int height) {
  return read_buffer<float>(width, height, GL_DEPTH_COMPONENT, GL_FLOAT);
}

int stencil_at(int x, int y) {
  const TightPixelStore store;
  GLubyte s = 0;
  glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  return s;
}

double depth_at(int x, int y) {
  const TightPixelStore store;
  GLuint z = 0;
  glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
  return double(z) / 4294967295.0;
}

void draw_frame(const Image& image) {
  const std::vector<std::uint8_t> bottom_up = flip_rows(image.rgb, image.width, image.height);
  draw_pixels(image.width, image.height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
}

void draw_grey(const BufferValues<float>& grey) {
  draw_pixels(grey.width, grey.height, GL_LUMINANCE, GL_FLOAT, grey.values.data());
}

}  // namespace cglab
