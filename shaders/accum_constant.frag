// The emulated accumulation buffer (common/accum/accum_buffer.h): the constant factor that
// GL_ADD adds to and GL_MULT multiplies onto the accumulation buffer by blending.
#version 130
uniform vec4 factor;

void main() { gl_FragColor = factor; }
