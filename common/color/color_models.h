// The colour models of lecture 7.1 "Farbmodelle" and CIE L*a*b*, as plain functions on doubles.
//
// RGB channels are 0..1 (the slide's 0..255 is to_byte); CMY(K) 0..1; HSV with H in degrees
// [0, 360], S and V in 0..1; L*a*b* from sRGB (IEC 61966-2-1 transfer curve and matrix) with the
// white point that matrix gives for R = G = B = 1 (D65), so greys have a* = b* = 0 (to rounding).
//
// Defined cases where a model's inverse is not unique: grey (S = 0 or V = 0) has no hue and
// rgb_to_hsv reports H = 0 (and S = 0 for V = 0); black (K = 1) has no C, M, Y and rgb_to_cmyk
// reports 0, 0, 0. H = 360 is the same colour as H = 0.
#pragma once
#include <string>

namespace cglab::color {

struct Rgb {
  double r, g, b;
};
struct Cmy {
  double c, m, y;
};
struct Cmyk {
  double c, m, y, k;
};
struct Hsv {
  double h, s, v;
};
struct Lab {
  double l, a, b;
};
struct Rgb8 {
  int r, g, b;
};

// A channel 0..1 to the slide's 0..255: nearest integer, halves rounded up (127.5 -> 128, as the
// slide's worked example does). Values outside 0..1 are clamped first.
int to_byte(double channel);
Rgb8 to_bytes(const Rgb& rgb);
Rgb from_bytes(const Rgb8& bytes);

// The lecture's duality: C = 1 - R, M = 1 - G, Y = 1 - B and back.
Cmy rgb_to_cmy(const Rgb& rgb);
Rgb cmy_to_rgb(const Cmy& cmy);
// With the black part taken out: K = 1 - max(R, G, B), C = (1 - R - K) / (1 - K), ...
Cmyk rgb_to_cmyk(const Rgb& rgb);
Rgb cmyk_to_rgb(const Cmyk& cmyk);  // R = (1 - C)(1 - K), ...

// The lecture's conversion: C = V·S, X = C·(1 - |(H/60°) mod 2 - 1|), m = V - C, the sector table
// gives (R', G', B'), and the colour is (R' + m, G' + m, B' + m). The steps are kept so that a
// picture can show the slide's intermediate values.
struct HsvSteps {
  double c, x, m;
  Rgb primed;  // (R', G', B')
  Rgb rgb;     // (R' + m, G' + m, B' + m), 0..1
};
HsvSteps hsv_steps(const Hsv& hsv);
Rgb hsv_to_rgb(const Hsv& hsv);
Hsv rgb_to_hsv(const Rgb& rgb);  // H in [0, 360)

// The sRGB transfer curve (electro-optical and its inverse), per channel.
double srgb_to_linear(double encoded);
double linear_to_srgb(double linear);
Lab rgb_to_lab(const Rgb& srgb);
// May lie outside 0..1 for a L*a*b* colour outside the sRGB gamut.
Rgb lab_to_rgb(const Lab& lab);
// Whether every channel rounds into 0..255 (within half a step of the cube).
bool in_gamut(const Rgb& rgb);

// A colour in every model, from one exact colour: `rgb` is the colour itself, `bytes` its 8-bit
// rounding; the other models are converted from `rgb`, not from the rounded bytes.
struct AllModels {
  Rgb rgb;
  Rgb8 bytes;
  Cmyk cmyk;
  Hsv hsv;
  Lab lab;
};
AllModels all_models(const Rgb& rgb);

// `color_models --convert`: "MODEL=a,b,c[,d]" with MODEL rgb (0..255 each), cmyk (0..1 each),
// hsv (H 0..360, S and V 0..1) or lab (L 0..100, within the sRGB gamut). Throws UsageError
// naming the problem: an unknown model, a wrong count, a value that is not a finite number or out
// of range, a L*a*b* colour outside sRGB.
AllModels parse_conversion(const std::string& model_equals_values);
// The four lines "rgb=R,G,B", "cmyk=c,m,y,k", "hsv=H,S,V", "lab=L,a,b", each ending in '\n':
// integers for rgb, up to 4 decimals for cmyk, S and V, up to 2 for H and L*a*b* (trailing zeros
// dropped, never "-0").
std::string format_all(const AllModels& colour);
// A number with up to `decimals` decimals, trailing zeros dropped, never "-0" (as the lines use).
std::string format_decimal(double value, int decimals);
std::string format_rgb(const Rgb8& bytes);
std::string format_cmyk(const Cmyk& cmyk);
std::string format_hsv(const Hsv& hsv);
std::string format_lab(const Lab& lab);

}  // namespace cglab::color
