// glAccum on every backend (lecture 6.4 "Accumulation Buffer"). Demo code calls glClearAccum,
// glClear(GL_ACCUM_BUFFER_BIT) and glAccum(op, f) exactly as on the slide; AccumBuffer decides
// what answers those calls in the current context:
//
// - native: the context's own accumulation buffer (OSMesa asked for 16 bits per channel, a GLX
//   visual with one). glad's glAccum entry then goes through a guard that refuses a NaN or
//   infinite f with GL_INVALID_VALUE (GL leaves it undefined; Mesa 22.3 stores 0 or nothing) and
//   otherwise calls the real glAccum.
// - emulated: where the context has none (EGL never offers one; Mesa 25.1 removed OSMesa) or its
//   colour buffer is sRGB-encoded (Mesa's glAccum then converts to linear and back although
//   GL_FRAMEBUFFER_SRGB is off: measured with the GLX visuals of Xvfb), glad's
//   glAccum, glClearAccum and glClear entries point at an emulation with a GL_RGBA32F framebuffer
//   object of the frame's size. Each operation is one quad over the window drawn by a small
//   shader (shaders/accum_*.frag): GL_ACCUM and GL_LOAD first copy the read buffer into an RGBA8
//   texture through a pixel buffer object and draw f·copy, blended (ONE, ONE) for GL_ACCUM;
//   GL_ADD draws f blended (ONE, ONE), GL_MULT f blended (ZERO, SRC_COLOR); GL_RETURN draws
//   f·Cacc into the current draw buffers, where the fixed-point colour buffer clamps it to [0, 1].
//
// What the emulation keeps of GL's definition of glAccum: the scissor box limits every operation
// and the accumulation-buffer clear; GL_RETURN writes through the colour mask, the scissor test
// and dithering only (no blending, depth, stencil or alpha test); glClearAccum clamps to [-1, 1];
// an unknown op is GL_INVALID_ENUM, a bound framebuffer object GL_INVALID_OPERATION, a NaN or
// infinite f GL_INVALID_VALUE, each leaving the buffer unchanged. Where it differs: values past
// ±1 (undefined in GL) are kept in float32, where Mesa's 16-bit buffer wraps; every term is exact
// to float32 rounding, where Mesa truncates each to 1/32767 (docs/accumulation.md has the
// measurements); glGet of GL_ACCUM_*_BITS and GL_ACCUM_CLEAR_VALUE still reports the context's
// own (none); the copy of the read buffer needs glPixelTransfer and glPixelMap at their defaults.
// It brackets what it touches: framebuffer and pixel-buffer bindings, the program, texture unit
// 0's 2D binding and the active unit by hand, the rest with toolkit/saved_state.h (ENABLE,
// COLOR_BUFFER, VIEWPORT, POLYGON and CLIENT_PIXEL_STORE attributes, the matrices).
//
// Lifetime: a demo owns one AccumBuffer and calls use(frame) at the start of every draw() that
// accumulates. Its destructor frees the emulation's GL objects and gives glad its entries back, so
// it must run while its context is current (FrameRunner destroys the demo before the context).
#pragma once
#include <memory>
#include <string>

#include "app/demo.h"
#include "core/framebuffer.h"
#include "core/params.h"

namespace cglab::accum {

enum class Path { none, native, emulated };
const char* path_name(Path path);

// accum=auto|native|emulated, the parameter of every accumulation demo: auto takes the context's
// accumulation buffer where it has one and the emulation elsewhere.
ParamSpec path_param();

// What accumulating asks of the framebuffer, added to `needs`: for accum=auto an accumulation
// buffer where the backend has one (accum_if_offered), for native one of 16 bits per channel, for
// emulated nothing. A scene that renders one pass (`accumulates` false) asks for nothing.
void add_needs(FramebufferNeeds& needs, const ParamValues& params, bool accumulates);

class Emulation;

class AccumBuffer {
 public:
  AccumBuffer();
  ~AccumBuffer();
  AccumBuffer(const AccumBuffer&) = delete;
  AccumBuffer& operator=(const AccumBuffer&) = delete;

  // Points glad's entries at the path frame.params' accum asks for in the current context (again
  // after a reload of glad). Throws RuntimeError for accum=native in a context without an
  // accumulation buffer or with an sRGB colour buffer, or when the emulation's shaders,
  // framebuffer object or float texture cannot be had.
  void use(const Frame& frame);
  Path path() const { return path_; }
  // Bits per channel: the context's (16 on Mesa) or 32 for the emulation's float32; 0 before use().
  int bits() const { return bits_; }
  // accum_native (1 or 0), accum_bits, and the context's own accumulation bits and sRGB encoding
  // (accum_context_bits, accum_context_srgb), for a demo's metrics.
  Metrics metrics() const;

 private:
  void release();

  Path path_ = Path::none;
  int bits_ = 0;
  int context_bits_ = 0;
  bool srgb_ = false;  // the context's colour buffer is sRGB-encoded
  std::unique_ptr<Emulation> emulation_;
};

}  // namespace cglab::accum
