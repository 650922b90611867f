// GL for demos: the glad2 loader (compatibility profile) and the error check every frame passes.
#pragma once
#include <glad/gl.h>

#include <string>

#include "backends/backend.h"

namespace cglab {

// Loads GL through the backend's GetProcAddress and reads back what the context really has.
// Throws RuntimeError when GL cannot be loaded or a buffer the scene needs is missing or smaller.
FramebufferGot load_gl(const Backend& backend, const FramebufferNeeds& needs);

// One integer of GL state (glGetIntegerv).
inline GLint gl_integer(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

const char* gl_error_name(GLenum error);
// Throws RuntimeError naming every pending GL error and `where`.
void check_gl_errors(const std::string& where);

}  // namespace cglab
