// GL enums with their names: as parameter choices, named as the lecture writes them without the GL_
// prefix, and the other way round, an enum's GL name for messages and tests.
#pragma once
#include <string>
#include <vector>

#include "core/params.h"

namespace cglab {

std::vector<Choice> stencil_funcs();  // never less lequal greater gequal equal notequal always
std::vector<Choice> stencil_ops();    // keep zero replace incr incr_wrap decr decr_wrap invert

// The GL name of a comparison or stencil operation of the tables above ("GL_INCR_WRAP"); other
// values as hexadecimal ("0x1234").
std::string gl_name(int value);

}  // namespace cglab
