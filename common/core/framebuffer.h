// What a scene asks of the framebuffer. A backend creates exactly this (or the smallest
// configuration its driver offers that contains it) and nothing more.
#pragma once

namespace cglab {

struct FramebufferNeeds {
  int depth_bits = 0;              // 0: no depth buffer
  int stencil_bits = 0;            // 0: no stencil buffer
  int accum_bits = 0;              // bits per channel of the accumulation buffer; 0: none
  bool accum_if_offered = false;   // a 16-bit accumulation buffer where the backend has one (not EGL)
  int samples = 0;                 // multisample count; 0: single-sampled
  bool glsl = false;               // the scene compiles shaders (needs GL 2.0)
  bool single_buffered = false;    // window: draw straight into the front buffer
  bool stereo_if_offered = false;  // window: quad-buffered stereo where the display has it

  bool operator==(const FramebufferNeeds& o) const {
    return depth_bits == o.depth_bits && stencil_bits == o.stencil_bits && accum_bits == o.accum_bits &&
           accum_if_offered == o.accum_if_offered && samples == o.samples && glsl == o.glsl &&
           single_buffered == o.single_buffered && stereo_if_offered == o.stereo_if_offered;
  }
  bool operator!=(const FramebufferNeeds& o) const { return !(*this == o); }
};

// What the context really has, read back with glGetIntegerv after creation.
struct FramebufferGot {
  int depth_bits = 0;
  int stencil_bits = 0;
  int accum_bits = 0;
  int samples = 0;
  bool stereo = false;
  bool double_buffered = false;
};

}  // namespace cglab
