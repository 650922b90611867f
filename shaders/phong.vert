// Phong shading (lecture 7.4): the vertex stage only hands the eye-coordinate position and
// normal to the fragment stage, which evaluates the lighting equation per pixel.
#version 120

varying vec3 eye_position;
varying vec3 eye_normal;

void main() {
  vec4 eye = gl_ModelViewMatrix * gl_Vertex;
  eye_position = eye.xyz / eye.w;
  eye_normal = gl_NormalMatrix * gl_Normal;  // normalized per pixel: interpolation shortens it
  gl_FrontColor = gl_Color;                  // for GL_COLOR_MATERIAL
  gl_Position = ftransform();                // the same positions as fixed-function GL
}
