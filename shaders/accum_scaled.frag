// The emulated accumulation buffer (common/accum/accum_buffer.h): factor * a texture at this
// pixel, the copied colour buffer (GL_ACCUM, GL_LOAD) or the accumulation buffer (GL_RETURN).
#version 130
uniform sampler2D source;
uniform vec2 texel_size;  // 1/width, 1/height: pixel centres sample their own texel
uniform vec4 factor;

void main() { gl_FragColor = factor * texture2D(source, gl_FragCoord.xy * texel_size); }
