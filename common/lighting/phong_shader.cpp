#include "lighting/phong_shader.h"

#include "toolkit/shader.h"

namespace cglab {

namespace {

// glColorMaterial's mode as phong.frag numbers it.
GLint color_material_mode(GLint parameter) {
  switch (parameter) {
    case GL_AMBIENT: return 0;
    case GL_DIFFUSE: return 1;
    case GL_AMBIENT_AND_DIFFUSE: return 2;
    case GL_SPECULAR: return 3;
    default: return 4;  // GL_EMISSION
  }
}

}  // namespace

PhongShader::PhongShader() : program_(load_program("phong.vert", "phong.frag")) {
  light_enabled_ = glGetUniformLocation(program_, "light_enabled");
  local_viewer_ = glGetUniformLocation(program_, "local_viewer");
  two_side_ = glGetUniformLocation(program_, "two_side");
  phong_reflection_ = glGetUniformLocation(program_, "phong_reflection");
  color_material_front_ = glGetUniformLocation(program_, "color_material_front");
  color_material_back_ = glGetUniformLocation(program_, "color_material_back");
  color_material_mode_ = glGetUniformLocation(program_, "color_material_mode");
}

PhongShader::~PhongShader() { glDeleteProgram(program_); }

void PhongShader::use(lighting::SpecularTerm term) const {
  glUseProgram(program_);
  GLint enabled[8];
  for (int i = 0; i < 8; ++i) enabled[i] = glIsEnabled(GLenum(GL_LIGHT0 + i));
  glUniform1iv(light_enabled_, 8, enabled);
  GLint flag = 0;
  glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &flag);
  glUniform1i(local_viewer_, flag);
  glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &flag);
  glUniform1i(two_side_, flag);
  glUniform1i(phong_reflection_, term == lighting::SpecularTerm::phong);
  const bool tracking = glIsEnabled(GL_COLOR_MATERIAL) == GL_TRUE;
  GLint face = 0, parameter = 0;
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, &face);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &parameter);
  glUniform1i(color_material_front_, tracking && (face == GL_FRONT || face == GL_FRONT_AND_BACK));
  glUniform1i(color_material_back_, tracking && (face == GL_BACK || face == GL_FRONT_AND_BACK));
  glUniform1i(color_material_mode_, color_material_mode(parameter));
}

}  // namespace cglab
