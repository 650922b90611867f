// A CPU model of the stencil test and its operations for an 8-bit stencil buffer, independent of
// GL, to check the real stencil buffer against: lecture 6.3 "Stencil Buffer", glStencilFunc(func,
// ref, mask), glStencilOp(sfail, dpfail, dppass) and glStencilMask(write_mask), as the GL 2.1
// specification (sections 4.1.5 and 4.2.2) defines them:
//
// - The test compares (ref & mask) OP (stored & mask); GL_LESS passes when (ref & mask) is less
//   than (stored & mask), so the reference value stands on the left.
// - Which operation runs: sfail when the stencil test fails, dpfail when it passes and the depth
//   test fails, dppass when both pass (or there is no depth test).
// - INCR and DECR saturate at 255 and 0; INCR_WRAP and DECR_WRAP wrap around (255 + 1 = 0,
//   0 - 1 = 255); INVERT flips every bit; REPLACE writes ref.
// - Only the bits set in the write mask change: (stored & ~write_mask) | (result & write_mask).
#pragma once
#include <cstdint>

#include "backends/gl.h"

namespace cglab::stencil {

constexpr int kMax = 255;  // an 8-bit stencil buffer

struct State {
  GLenum func = GL_ALWAYS;
  int ref = 0;  // 0..255
  std::uint8_t value_mask = 0xFF;
  std::uint8_t write_mask = 0xFF;
  GLenum sfail = GL_KEEP;
  GLenum dpfail = GL_KEEP;
  GLenum dppass = GL_KEEP;
};

// glStencilFunc: does a fragment pass against the `stored` value?
inline bool test_passes(GLenum func, int ref, std::uint8_t value_mask, std::uint8_t stored) {
  const int r = ref & value_mask;
  const int s = stored & value_mask;
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return r < s;
    case GL_LEQUAL: return r <= s;
    case GL_GREATER: return r > s;
    case GL_GEQUAL: return r >= s;
    case GL_EQUAL: return r == s;
    case GL_NOTEQUAL: return r != s;
    default: return true;  // GL_ALWAYS
  }
}

// One glStencilOp action on `stored`, before the write mask.
inline std::uint8_t apply_op(GLenum op, std::uint8_t stored, int ref) {
  switch (op) {
    case GL_ZERO: return 0;
    case GL_REPLACE: return std::uint8_t(ref);
    case GL_INCR: return stored == kMax ? stored : std::uint8_t(stored + 1);
    case GL_INCR_WRAP: return std::uint8_t(stored + 1);
    case GL_DECR: return stored == 0 ? stored : std::uint8_t(stored - 1);
    case GL_DECR_WRAP: return std::uint8_t(stored - 1);
    case GL_INVERT: return std::uint8_t(~stored);
    default: return stored;  // GL_KEEP
  }
}

// The operation glStencilOp selects for a fragment.
inline GLenum selected_op(const State& s, bool stencil_passed, bool depth_passed) {
  if (!stencil_passed) return s.sfail;
  return depth_passed ? s.dppass : s.dpfail;
}

// The stencil value after one fragment with `state` reached the stencil test over `stored`.
inline std::uint8_t after_fragment(const State& state, std::uint8_t stored, bool depth_passed) {
  const bool passed = test_passes(state.func, state.ref, state.value_mask, stored);
  const std::uint8_t result = apply_op(selected_op(state, passed, depth_passed), stored, state.ref);
  return std::uint8_t((stored & ~state.write_mask) | (result & state.write_mask));
}

}  // namespace cglab::stencil
