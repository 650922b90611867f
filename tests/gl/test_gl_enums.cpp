// toolkit/gl_enums.h: the parameter choices carry GL's values under the lecture's names, and
// gl_name gives each value back its GL name.
#include <gtest/gtest.h>

#include "backends/gl.h"
#include "toolkit/gl_enums.h"

namespace cglab {
namespace {

TEST(GLEnums, ChoicesCarryGLsValues) {
  ASSERT_EQ(stencil_funcs().size(), 8u);
  ASSERT_EQ(stencil_ops().size(), 8u);
  EXPECT_EQ(stencil_funcs()[2].name, "lequal");
  EXPECT_EQ(stencil_funcs()[2].value, GL_LEQUAL);
  EXPECT_EQ(stencil_ops()[4].name, "incr_wrap");
  EXPECT_EQ(stencil_ops()[4].value, GL_INCR_WRAP);
}

TEST(GLEnums, EveryChoiceHasItsGLName) {
  for (const auto& table : {stencil_funcs(), stencil_ops()}) {
    for (const Choice& c : table) {
      std::string upper;
      for (char ch : c.name) upper += char(std::toupper(static_cast<unsigned char>(ch)));
      EXPECT_EQ(gl_name(c.value), "GL_" + upper);
    }
  }
  EXPECT_EQ(gl_name(GL_DECR_WRAP), "GL_DECR_WRAP");
  EXPECT_EQ(gl_name(0x1234), "0x1234");
}

}  // namespace
}  // namespace cglab
