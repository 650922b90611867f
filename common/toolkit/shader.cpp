#include "toolkit/shader.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "core/files.h"

namespace cglab {

namespace {

constexpr std::size_t kMaxShaderBytes = std::size_t(1) << 20;

// The first non-empty line of an info log: the error a student needs, on the one line run_demo prints.
std::string first_line(const std::string& log) {
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
  }
  return "(empty info log)";
}

// Empty when `status` (GL_COMPILE_STATUS, GL_LINK_STATUS) is GL_TRUE, else the info log's first
// line: get_iv and get_info_log are glGetShaderiv and glGetShaderInfoLog, or the program's.
template <typename GetIv, typename GetInfoLog>
std::string failure(GLuint object, GLenum status, GetIv get_iv, GetInfoLog get_info_log) {
  GLint ok = GL_FALSE;
  get_iv(object, status, &ok);
  if (ok == GL_TRUE) return "";
  GLint length = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(size_t(std::max(length, 1)), '\0');
  get_info_log(object, GLsizei(log.size()), nullptr, log.data());
  return first_line(log.data());
}

GLuint compile(GLenum stage, const std::string& path) {
  const std::string source = read_input_file(path, kMaxShaderBytes);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  const std::string error = failure(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog);
  if (!error.empty()) {
    glDeleteShader(shader);
    throw RuntimeError(path + " does not compile: " + error);
  }
  return shader;
}

}  // namespace

std::string shader_dir() {
  const char* dir = std::getenv("CGLAB_SHADER_DIR");
  return dir && *dir ? dir : CGLAB_DEFAULT_SHADER_DIR;
}

GLuint load_program(const std::string& vertex_file, const std::string& fragment_file) {
  const std::string dir = shader_dir();
  const GLuint vertex = compile(GL_VERTEX_SHADER, dir + "/" + vertex_file);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, dir + "/" + fragment_file);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);  // the program keeps them while attached
  glDeleteShader(fragment);
  const std::string error = failure(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog);
  if (!error.empty()) {
    glDeleteProgram(program);
    throw RuntimeError(dir + "/" + vertex_file + " + " + fragment_file + " do not link: " + error);
  }
  return program;
}

}  // namespace cglab
