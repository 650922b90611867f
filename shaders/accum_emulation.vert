// The emulated accumulation buffer (common/accum/accum_buffer.h): one quad over the whole window.
#version 130
void main() { gl_Position = gl_Vertex; }
