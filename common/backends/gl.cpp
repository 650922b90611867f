#include "backends/gl.h"

#include "core/errors.h"

namespace cglab {

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: return "unknown GL error";
  }
}

FramebufferGot load_gl(const Backend& backend, const FramebufferNeeds& needs) {
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(backend.proc_loader()))) {
    throw RuntimeError("glad could not load OpenGL through the backend");
  }
  if (needs.glsl && !GLAD_GL_VERSION_2_0) throw RuntimeError("this scene needs GLSL (OpenGL 2.0)");
  FramebufferGot got;
  glGetIntegerv(GL_DEPTH_BITS, &got.depth_bits);
  glGetIntegerv(GL_STENCIL_BITS, &got.stencil_bits);
  glGetIntegerv(GL_ACCUM_RED_BITS, &got.accum_bits);
  glGetIntegerv(GL_SAMPLES, &got.samples);
  GLboolean flag = GL_FALSE;
  glGetBooleanv(GL_STEREO, &flag);
  got.stereo = flag == GL_TRUE;
  glGetBooleanv(GL_DOUBLEBUFFER, &flag);
  got.double_buffered = flag == GL_TRUE;
  check_gl_errors("while creating the context");
  if (got.depth_bits < needs.depth_bits || got.stencil_bits < needs.stencil_bits || got.accum_bits < needs.accum_bits ||
      got.samples < needs.samples) {
    throw RuntimeError("the context lacks a buffer the scene needs (got depth " + std::to_string(got.depth_bits) +
                       ", stencil " + std::to_string(got.stencil_bits) + ", accum " + std::to_string(got.accum_bits) +
                       ", samples " + std::to_string(got.samples) + ")");
  }
  return got;
}

void check_gl_errors(const std::string& where) {
  std::string errors;
  // A lost context keeps reporting; 16 distinct flags is more than GL defines.
  for (int i = 0; i < 16; ++i) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    errors += (errors.empty() ? "" : ", ") + std::string(gl_error_name(e));
  }
  if (!errors.empty()) throw RuntimeError(errors + " " + where);
}

}  // namespace cglab
