#include "aa/work_counter.h"

#include <cstring>

namespace cglab::aa {

namespace {

// GL_ARB_pipeline_statistics_query brings no entry points, only query targets for the core
// glBeginQuery; the loader is generated without it, so its one target used here is named here.
constexpr GLenum kFragmentShaderInvocations = 0x82F4;  // GL_FRAGMENT_SHADER_INVOCATIONS_ARB

bool has_pipeline_statistics() {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (name != nullptr && std::strcmp(name, "GL_ARB_pipeline_statistics_query") == 0) return true;
  }
  return false;
}

}  // namespace

WorkCounter::~WorkCounter() {
  if (occlusion_ != 0) glDeleteQueries(1, &occlusion_);
  if (statistics_ != 0) glDeleteQueries(1, &statistics_);
}

void WorkCounter::begin() {
  if (occlusion_ == 0) {
    glGenQueries(1, &occlusion_);
    has_statistics_ = has_pipeline_statistics();
    if (has_statistics_) glGenQueries(1, &statistics_);
  }
  glBeginQuery(GL_SAMPLES_PASSED, occlusion_);
  if (has_statistics_) glBeginQuery(kFragmentShaderInvocations, statistics_);
}

void WorkCounter::end() {
  glEndQuery(GL_SAMPLES_PASSED);
  if (has_statistics_) glEndQuery(kFragmentShaderInvocations);
  GLuint value = 0;
  glGetQueryObjectuiv(occlusion_, GL_QUERY_RESULT, &value);
  samples_passed_ = value;
  shader_invocations_ = -1;
  if (has_statistics_) {
    glGetQueryObjectuiv(statistics_, GL_QUERY_RESULT, &value);
    shader_invocations_ = value;
  }
}

}  // namespace cglab::aa
