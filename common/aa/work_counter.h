// The work of the draws between begin() and end(), counted by GL itself:
// - samples_passed: an occlusion query (GL_SAMPLES_PASSED). In a multisampled buffer GL counts
//   every covered sample, so it measures storage touched, not shading done.
// - shader_invocations: GL_FRAGMENT_SHADER_INVOCATIONS_ARB of GL_ARB_pipeline_statistics_query
//   where the context has the extension (also for fixed-function drawing, which Mesa runs as a
//   generated shader); -1 elsewhere. The driver decides what one invocation is
//   (docs/anti_aliasing.md has what llvmpipe counts).
// Contract: one counter, one begin/end pair at a time; end() waits for the results. The queries
// are created on first use in the current context and freed by the destructor (same context).
#pragma once
#include "backends/gl.h"

namespace cglab::aa {

class WorkCounter {
 public:
  WorkCounter() = default;
  ~WorkCounter();
  WorkCounter(const WorkCounter&) = delete;
  WorkCounter& operator=(const WorkCounter&) = delete;

  void begin();
  void end();
  long long samples_passed() const { return samples_passed_; }
  long long shader_invocations() const { return shader_invocations_; }

 private:
  GLuint occlusion_ = 0, statistics_ = 0;
  bool has_statistics_ = false;
  long long samples_passed_ = 0, shader_invocations_ = -1;
};

}  // namespace cglab::aa
