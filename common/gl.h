// GL for demos: the glad2 loader (compatibility profile) and the error check every frame passes.
#pragma once
#include <glad/gl.h>

#include <string>

namespace cglab {

const char* gl_error_name(GLenum error);
// Throws RuntimeError naming every pending GL error and `where`.
void check_gl_errors(const std::string& where);

}  // namespace cglab
