// SSAA (common/aa/supersample.h): this pixel is the mean of its factor x factor sub-pixels.
#version 130
uniform sampler2D subpixels;
uniform int factor;
void main() {
  ivec2 first = ivec2(gl_FragCoord.xy) * factor;
  vec4 sum = vec4(0.0);
  for (int j = 0; j < factor; ++j) {
    for (int i = 0; i < factor; ++i) sum += texelFetch(subpixels, first + ivec2(i, j), 0);
  }
  gl_FragColor = sum / float(factor * factor);
}
