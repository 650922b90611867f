// The lighting state GL holds, read back with glGet*: what the reference (lighting_model.h)
// evaluates to check a frame, so that a scene's glLight/glMaterial calls are made once, in the demo.
#pragma once
#include "reference/lighting_model.h"

namespace cglab::lighting {

// GL_LIGHT0..7 (enabled flag, colours, eye-coordinate position and spot direction, spot and
// attenuation factors), both materials and the light model. The specular term is Blinn's, GL's.
LightingState read_lighting_state();

}  // namespace cglab::lighting
