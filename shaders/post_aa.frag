// Post-rendering anti-aliasing (common/aa/post_filter.h has the description and the values'
// sources): the local luma contrast decides whether a pixel is an edge; at an edge, a fetch moved
// across it by how far the pixel lies from the nearer end of the edge's span.
#version 130
uniform sampler2D image;  // the finished frame, GL_LINEAR, clamped to the edge
uniform vec2 texel;       // 1/width, 1/height
uniform int mark_edges;   // 1: the edge pass (red, discard below the threshold); 0: smoothing
uniform float edge_threshold, edge_threshold_min, subpix;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float luma_at(vec2 uv) { return luma(texture(image, uv).rgb); }

void main() {
  vec2 uv = gl_FragCoord.xy * texel;  // this pixel's centre
  vec4 centre = texture(image, uv);
  float m = luma(centre.rgb);
  float n = luma_at(uv + vec2(0.0, texel.y)), s = luma_at(uv - vec2(0.0, texel.y));
  float e = luma_at(uv + vec2(texel.x, 0.0)), w = luma_at(uv - vec2(texel.x, 0.0));
  float hi = max(max(max(n, s), max(e, w)), m);
  float range = hi - min(min(min(n, s), min(e, w)), m);
  if (range < max(edge_threshold_min, hi * edge_threshold)) {  // below the threshold: the input
    if (mark_edges == 1) discard;
    gl_FragColor = centre;
    return;
  }
  if (mark_edges == 1) {
    gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0);
    return;
  }
  float nw = luma_at(uv + vec2(-texel.x, texel.y)), ne = luma_at(uv + texel);
  float sw = luma_at(uv - texel), se = luma_at(uv + vec2(texel.x, -texel.y));

  // The edge's direction: luma changing more from row to row than from column to column means
  // a horizontal edge.
  float across_rows = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
  float across_columns = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
  bool horizontal = across_rows >= across_columns;
  float below = horizontal ? s : w, above = horizontal ? n : e;
  bool towards_below = abs(below - m) >= abs(above - m);
  float gradient = max(abs(below - m), abs(above - m));
  float step_across = (horizontal ? texel.y : texel.x) * (towards_below ? -1.0 : 1.0);
  float edge_mean = 0.5 * (m + (towards_below ? below : above));

  // Along the edge, on the line between this pixel and its neighbour across it, until the luma
  // leaves the edge's mean by a quarter of the gradient (FXAA quality preset 12's steps).
  vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
  vec2 on_edge = uv + (horizontal ? vec2(0.0, 0.5 * step_across) : vec2(0.5 * step_across, 0.0));
  const float steps[5] = float[5](1.0, 1.5, 2.0, 4.0, 12.0);
  vec2 back = on_edge - along, ahead = on_edge + along;
  float end_back = luma_at(back) - edge_mean, end_ahead = luma_at(ahead) - edge_mean;
  bool done_back = abs(end_back) >= 0.25 * gradient, done_ahead = abs(end_ahead) >= 0.25 * gradient;
  for (int i = 1; i < 5; ++i) {
    if (done_back && done_ahead) break;
    if (!done_back) {
      back -= along * steps[i];
      end_back = luma_at(back) - edge_mean;
      done_back = abs(end_back) >= 0.25 * gradient;
    }
    if (!done_ahead) {
      ahead += along * steps[i];
      end_ahead = luma_at(ahead) - edge_mean;
      done_ahead = abs(end_ahead) >= 0.25 * gradient;
    }
  }
  float to_back = horizontal ? uv.x - back.x : uv.y - back.y;
  float to_ahead = horizontal ? ahead.x - uv.x : ahead.y - uv.y;
  bool m_below_mean = m - edge_mean < 0.0;
  // The nearer end counts only where the luma there lies on the other side of the mean than here.
  bool good = to_back < to_ahead ? (end_back < 0.0) != m_below_mean : (end_ahead < 0.0) != m_below_mean;
  float offset = good ? 0.5 - min(to_back, to_ahead) / (to_back + to_ahead) : 0.0;

  // Sub-pixel term: how far the pixel stands out of its 3x3 neighbourhood.
  float mean3x3 = (2.0 * (n + s + e + w) + nw + ne + sw + se) / 12.0;
  float lone = clamp(abs(mean3x3 - m) / range, 0.0, 1.0);
  lone = (-2.0 * lone + 3.0) * lone * lone;
  offset = max(offset, lone * lone * subpix);

  gl_FragColor = texture(image, uv + (horizontal ? vec2(0.0, offset * step_across) : vec2(offset * step_across, 0.0)));
}
