// Phong shading: the fixed-function lighting equation (GL 2.1, section 2.14.1) per pixel, reading
// the glLight/glMaterial/glLightModel state through gl_LightSource[], gl_FrontMaterial,
// gl_BackMaterial and gl_LightModel. What GLSL 1.20 has no built-in for comes as uniforms (set
// from glIsEnabled/glGet by PhongShader::use). The highlight is Blinn's (h.N)^S, as GL computes
// it, or the lecture's Phong term (r.a)^S with r = 2(l.N)N - l.
//
// Degenerate input gives no NaN (see common/lighting_model.h, which this mirrors): zero vectors
// normalize to zero, 0^0 = 1, a zero attenuation denominator counts as 1e-30.
#version 120

uniform bool light_enabled[8];
uniform bool local_viewer;       // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform bool two_side;           // GL_LIGHT_MODEL_TWO_SIDE
uniform bool phong_reflection;   // true: (r.a)^S, false: (h.N)^S
uniform bool color_material_front;  // GL_COLOR_MATERIAL for this face (glColorMaterial face)
uniform bool color_material_back;
uniform int color_material_mode;    // 0 ambient, 1 diffuse, 2 ambient and diffuse, 3 specular, 4 emission

varying vec3 eye_position;
varying vec3 eye_normal;

// v / |v|, scaled by its largest component first so huge or tiny coordinates do not overflow.
vec3 safe_normalize(vec3 v) {
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (m == 0.0) return vec3(0.0);
  v /= m;
  return v * inversesqrt(dot(v, v));
}

float safe_length(vec3 v) {
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (m == 0.0) return 0.0;
  return m * length(v / m);
}

// x^e for the clamped base, with 0^0 = 1 (GLSL leaves pow(0, e) undefined for e <= 0).
float power(float x, float e) {
  if (e == 0.0) return 1.0;
  return x <= 0.0 ? 0.0 : pow(x, e);
}

gl_MaterialParameters tracked(gl_MaterialParameters m) {
  vec4 c = gl_Color;
  if (color_material_mode == 0 || color_material_mode == 2) m.ambient = c;
  if (color_material_mode == 1 || color_material_mode == 2) m.diffuse = c;
  if (color_material_mode == 3) m.specular = c;
  if (color_material_mode == 4) m.emission = c;
  return m;
}

void main() {
  bool back = two_side && !gl_FrontFacing;
  gl_MaterialParameters m = back ? gl_BackMaterial : gl_FrontMaterial;
  if (back ? color_material_back : color_material_front) m = tracked(m);
  vec3 n = safe_normalize(eye_normal);
  if (back) n = -n;
  vec3 V = eye_position;
  vec3 e = local_viewer ? safe_normalize(-V) : vec3(0.0, 0.0, 1.0);

  vec4 colour = m.emission + m.ambient * gl_LightModel.ambient;
  for (int i = 0; i < 8; ++i) {
    if (!light_enabled[i]) continue;
    vec3 l;
    float attenuation = 1.0;
    if (gl_LightSource[i].position.w != 0.0) {
      vec3 VP = gl_LightSource[i].position.xyz / gl_LightSource[i].position.w - V;
      float d = safe_length(VP);
      float denominator = gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * d +
                          gl_LightSource[i].quadraticAttenuation * d * d;
      attenuation = 1.0 / max(denominator, 1e-30);
      l = safe_normalize(VP);
    } else {
      l = safe_normalize(gl_LightSource[i].position.xyz);
    }
    float spot = 1.0;
    if (gl_LightSource[i].spotCutoff != 180.0) {
      float cos_angle = dot(-l, safe_normalize(gl_LightSource[i].spotDirection));
      spot = cos_angle >= gl_LightSource[i].spotCosCutoff ? power(cos_angle, gl_LightSource[i].spotExponent) : 0.0;
    }
    float n_dot_l = dot(n, l);
    vec4 term = m.ambient * gl_LightSource[i].ambient + max(n_dot_l, 0.0) * m.diffuse * gl_LightSource[i].diffuse;
    if (n_dot_l > 0.0) {
      float base = phong_reflection ? dot(reflect(-l, n), e) : dot(n, safe_normalize(l + e));
      term += power(base, m.shininess) * m.specular * gl_LightSource[i].specular;
    }
    colour += attenuation * spot * term;
  }
  colour.a = m.diffuse.a;
  gl_FragColor = clamp(colour, 0.0, 1.0);
}
