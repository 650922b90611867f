// Loading GLSL programs from the shader folder: $CGLAB_SHADER_DIR, else the source tree's shaders/.
// A shader that does not compile or link is a runtime error whose one line names the file and
// quotes the first line of GL's info log.
#pragma once
#include <string>

#include "backends/gl.h"

namespace cglab {

// $CGLAB_SHADER_DIR when set and not empty, else the source tree's shaders/ folder.
std::string shader_dir();

// Compiles shader_dir()/vertex_file and shader_dir()/fragment_file and links them. Throws
// RuntimeError when a file cannot be read, a shader does not compile or the program does not link.
GLuint load_program(const std::string& vertex_file, const std::string& fragment_file);

}  // namespace cglab
