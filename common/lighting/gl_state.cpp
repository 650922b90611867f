#include "lighting/gl_state.h"

#include "backends/gl.h"

namespace cglab::lighting {

namespace {

glm::dvec4 light_vec4(GLenum light, GLenum name) {
  GLfloat v[4] = {0, 0, 0, 0};
  glGetLightfv(light, name, v);
  return {v[0], v[1], v[2], v[3]};
}

double light_float(GLenum light, GLenum name) {
  GLfloat v = 0;
  glGetLightfv(light, name, &v);
  return v;
}

glm::dvec4 material_vec4(GLenum face, GLenum name) {
  GLfloat v[4] = {0, 0, 0, 0};
  glGetMaterialfv(face, name, v);
  return {v[0], v[1], v[2], v[3]};
}

Material read_material(GLenum face) {
  Material m;
  m.ambient = material_vec4(face, GL_AMBIENT);
  m.diffuse = material_vec4(face, GL_DIFFUSE);
  m.specular = material_vec4(face, GL_SPECULAR);
  m.emission = material_vec4(face, GL_EMISSION);
  GLfloat shininess = 0;
  glGetMaterialfv(face, GL_SHININESS, &shininess);
  m.shininess = shininess;
  return m;
}

}  // namespace

LightingState read_lighting_state() {
  LightingState state;
  GLfloat ambient[4] = {0, 0, 0, 0};
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, ambient);
  state.model.ambient = {ambient[0], ambient[1], ambient[2], ambient[3]};
  GLboolean flag = GL_FALSE;
  glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &flag);
  state.model.local_viewer = flag == GL_TRUE;
  glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &flag);
  state.model.two_side = flag == GL_TRUE;
  state.front = read_material(GL_FRONT);
  state.back = read_material(GL_BACK);
  for (int i = 0; i < 8; ++i) {
    const GLenum id = GLenum(GL_LIGHT0 + i);
    Light& light = state.lights[i];
    light.enabled = glIsEnabled(id) == GL_TRUE;
    light.ambient = light_vec4(id, GL_AMBIENT);
    light.diffuse = light_vec4(id, GL_DIFFUSE);
    light.specular = light_vec4(id, GL_SPECULAR);
    light.position = light_vec4(id, GL_POSITION);
    light.spot_direction = glm::dvec3(light_vec4(id, GL_SPOT_DIRECTION));
    light.spot_exponent = light_float(id, GL_SPOT_EXPONENT);
    light.spot_cutoff = light_float(id, GL_SPOT_CUTOFF);
    light.constant_attenuation = light_float(id, GL_CONSTANT_ATTENUATION);
    light.linear_attenuation = light_float(id, GL_LINEAR_ATTENUATION);
    light.quadratic_attenuation = light_float(id, GL_QUADRATIC_ATTENUATION);
  }
  return state;
}

}  // namespace cglab::lighting
