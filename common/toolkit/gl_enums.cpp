#include "toolkit/gl_enums.h"

#include <cctype>
#include <cstdio>

#include "backends/gl.h"

namespace cglab {

std::vector<Choice> stencil_funcs() {
  return {{"never", GL_NEVER},   {"less", GL_LESS},   {"lequal", GL_LEQUAL},     {"greater", GL_GREATER},
          {"gequal", GL_GEQUAL}, {"equal", GL_EQUAL}, {"notequal", GL_NOTEQUAL}, {"always", GL_ALWAYS}};
}

std::vector<Choice> stencil_ops() {
  return {{"keep", GL_KEEP},           {"zero", GL_ZERO}, {"replace", GL_REPLACE},     {"incr", GL_INCR},
          {"incr_wrap", GL_INCR_WRAP}, {"decr", GL_DECR}, {"decr_wrap", GL_DECR_WRAP}, {"invert", GL_INVERT}};
}

std::string gl_name(int value) {
  for (const auto& table : {stencil_funcs(), stencil_ops()}) {
    for (const Choice& c : table) {
      if (c.value != value) continue;
      std::string name = "GL_";
      for (char ch : c.name) name += char(std::toupper(static_cast<unsigned char>(ch)));
      return name;
    }
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", unsigned(value));
  return hex;
}

}  // namespace cglab
