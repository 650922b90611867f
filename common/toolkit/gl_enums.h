// GL enums as parameter choices, named as the lecture writes them without the GL_ prefix.
#pragma once
#include <vector>

#include "core/params.h"

namespace cglab {

std::vector<Choice> stencil_funcs();  // never less lequal greater gequal equal notequal always
std::vector<Choice> stencil_ops();    // keep zero replace incr incr_wrap decr decr_wrap invert

}  // namespace cglab
