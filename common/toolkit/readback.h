// Buffers read back from GL with glReadPixels, as the CPU sees them: the one place demos, metrics
// and tests read pixels from.
#pragma once
#include "core/image.h"

namespace cglab {

// The colour buffer (GL_RGB, 8 bits per channel) of the viewport-sized frame at the origin, top row first.
Image read_frame(int width, int height);

}  // namespace cglab
