// The per-pixel Phong-shading program (shaders/phong.vert + phong.frag) and the uniforms that
// carry what GLSL 1.20 has no built-in for. The scene sets glLight/glMaterial/glLightModel once;
// fixed-function GL and this program both read that state.
#pragma once
#include "backends/gl.h"
#include "reference/lighting_model.h"

namespace cglab {

class PhongShader {
 public:
  PhongShader();  // loads the program; throws RuntimeError with the info log's first line
  ~PhongShader();
  PhongShader(const PhongShader&) = delete;
  PhongShader& operator=(const PhongShader&) = delete;

  // glUseProgram, then the uniforms from the current GL state: which GL_LIGHTi are enabled,
  // GL_LIGHT_MODEL_LOCAL_VIEWER and _TWO_SIDE, GL_COLOR_MATERIAL; and the specular term.
  void use(lighting::SpecularTerm term) const;

 private:
  GLuint program_;
  GLint light_enabled_, local_viewer_, two_side_, phong_reflection_;
  GLint color_material_front_, color_material_back_, color_material_mode_;
};

}  // namespace cglab
