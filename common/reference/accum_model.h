// CPU models of one channel of the accumulation buffer, to check real glAccum read-backs against:
// lecture 6.4 "Accumulation Buffer", the table of glAccum(operation, f):
//
//   GL_ACCUM   C'acc = f·Ccol + Cacc        GL_LOAD  C'acc = f·Ccol
//   GL_ADD     C'acc = f + Cacc             GL_MULT  C'acc = f·Cacc
//   GL_RETURN  Ccol  = f·Cacc, clamped to [0, 1] (the colour buffer holds [0, 1])
//
// and glClearAccum(c): Cacc = c clamped to [-1, 1] (the GL specification clamps clear values).
//
// Formula: the table in exact arithmetic (double), what the emulation's float32 buffer approximates.
// Mesa16: Mesa's native buffer as measured on Mesa 22.3 (OSMesa and GLX on llvmpipe; the tests in
// tests/gl/test_accum.cpp check it, docs/accumulation.md shows the numbers). It stores a signed
// 16-bit integer a per channel, meaning a/32767, and truncates every term toward zero in float32:
//   ACCUM a += trunc(Ccol·(f·32767))   LOAD a = trunc(Ccol·(f·32767))
//   ADD   a += trunc(f·32767)          MULT a = trunc(a·f)
//   RETURN Ccol = clamp(a·(f/32767), 0, 1);  clear a = trunc(c·32767)
// Every store keeps the low 16 bits (two's complement), so a sum past +1 wraps to about -1 and
// back (1.6 reads back as -0.4): the GL specification leaves values outside [-1, 1] undefined.
// A colour buffer value is k/255 for an 8-bit channel k; RETURN writes round(Ccol·255).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "backends/gl.h"

namespace cglab::accum_model {

constexpr float kNative16Scale = 32767.0f;

// The 8-bit colour buffer: the value of channel k, and the channel a value in [0, 1] is stored as.
inline double colour_of(int k) { return k / 255.0; }
inline int channel_of(double value) { return int(std::lround(std::clamp(value, 0.0, 1.0) * 255.0)); }

inline double clear_value(double c) { return std::clamp(c, -1.0, 1.0); }

// One channel under the lecture's table. `colour` is the colour buffer's value; GL_RETURN writes it.
struct Formula {
  double acc = 0;
  double colour = 0;

  void clear(double c) { acc = clear_value(c); }
  void apply(GLenum op, double f) {
    switch (op) {
      case GL_ACCUM: acc = f * colour + acc; break;
      case GL_LOAD: acc = f * colour; break;
      case GL_ADD: acc = f + acc; break;
      case GL_MULT: acc = f * acc; break;
      case GL_RETURN: colour = std::clamp(f * acc, 0.0, 1.0); break;
      default: break;
    }
  }
};

// One channel of Mesa's native 16-bit buffer (see the top of this file).
struct Mesa16 {
  std::int16_t acc = 0;
  double colour = 0;

  double value() const { return acc / double(kNative16Scale); }
  void clear(double c) { acc = store(truncate(float(clear_value(c)) * kNative16Scale)); }
  void apply(GLenum op, float f) {
    const float col = float(colour);
    switch (op) {
      case GL_ACCUM: acc = store(acc + store(truncate(col * (f * kNative16Scale)))); break;
      case GL_LOAD: acc = store(truncate(col * (f * kNative16Scale))); break;
      case GL_ADD: acc = store(acc + store(truncate(f * kNative16Scale))); break;
      case GL_MULT: acc = store(truncate(float(acc) * f)); break;
      case GL_RETURN: colour = std::clamp(double(float(acc) * (f / kNative16Scale)), 0.0, 1.0); break;
      default: break;
    }
  }

 private:
  // float to int as x86's cvttss2si does it: toward zero; out of range (or NaN) gives INT32_MIN.
  static std::int64_t truncate(float x) {
    if (!(std::fabs(x) < 2147483648.0f)) return INT32_MIN;
    return std::int64_t(x);
  }
  // The low 16 bits, as a store into a GLshort keeps them.
  static std::int16_t store(std::int64_t v) { return std::int16_t(std::uint16_t(std::uint64_t(v) & 0xFFFF)); }
};

}  // namespace cglab::accum_model
