#include "color/color_models.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/errors.h"
#include "core/params.h"

namespace cglab::color {

namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

// IEC 61966-2-1: linear sRGB to CIE XYZ.
constexpr Matrix kRgbToXyz = {{{0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}}};

constexpr Matrix inverse(const Matrix& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Matrix r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // cofactor of m[j][i]
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      r[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
    }
  }
  return r;
}
constexpr Matrix kXyzToRgb = inverse(kRgbToXyz);

std::array<double, 3> apply(const Matrix& m, const std::array<double, 3>& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// The white the matrix maps R = G = B = 1 to (D65 as the matrix's four digits give it).
const std::array<double, 3> kWhite = apply(kRgbToXyz, {1, 1, 1});

constexpr double kDelta = 6.0 / 29.0;  // CIE: the cube root's linear segment starts at delta^3

double lab_f(double t) { return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3 * kDelta * kDelta) + 4.0 / 29.0; }
double lab_f_inverse(double f) { return f > kDelta ? f * f * f : 3 * kDelta * kDelta * (f - 4.0 / 29.0); }

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Fixed decimals with trailing zeros (and a trailing point) dropped; never "-0".
}  // namespace

std::string format_decimal(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {

std::string join(const std::vector<double>& values, int decimals) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : ",") + format_decimal(v, decimals);
  return s;
}

struct ModelSyntax {
  const char* name;
  std::vector<ParamSpec> values;  // name and range of each value, in order
};

const std::vector<ModelSyntax>& models() {
  static const std::vector<ModelSyntax> list = {
      {"rgb",
       {ParamSpec::number("R", 0, 0, 255, "red"), ParamSpec::number("G", 0, 0, 255, "green"),
        ParamSpec::number("B", 0, 0, 255, "blue")}},
      {"cmyk",
       {ParamSpec::number("C", 0, 0, 1, "cyan"), ParamSpec::number("M", 0, 0, 1, "magenta"),
        ParamSpec::number("Y", 0, 0, 1, "yellow"), ParamSpec::number("K", 0, 0, 1, "black")}},
      {"hsv",
       {ParamSpec::number("H", 0, 0, 360, "hue in degrees"), ParamSpec::number("S", 0, 0, 1, "saturation"),
        ParamSpec::number("V", 0, 0, 1, "value")}},
      {"lab",
       {ParamSpec::number("L", 0, 0, 100, "lightness L*"), ParamSpec::number("a", 0, -500, 500, "a*"),
        ParamSpec::number("b", 0, -500, 500, "b*")}}};
  return list;
}

}  // namespace

int to_byte(double channel) { return int(std::floor(clamp01(channel) * 255 + 0.5)); }
Rgb8 to_bytes(const Rgb& c) { return {to_byte(c.r), to_byte(c.g), to_byte(c.b)}; }
Rgb from_bytes(const Rgb8& b) { return {b.r / 255.0, b.g / 255.0, b.b / 255.0}; }

Cmy rgb_to_cmy(const Rgb& c) { return {1 - c.r, 1 - c.g, 1 - c.b}; }
Rgb cmy_to_rgb(const Cmy& c) { return {1 - c.c, 1 - c.m, 1 - c.y}; }

Cmyk rgb_to_cmyk(const Rgb& c) {
  const double k = 1 - std::max({c.r, c.g, c.b});
  if (k >= 1) return {0, 0, 0, 1};
  const Cmy cmy = rgb_to_cmy(c);
  return {(cmy.c - k) / (1 - k), (cmy.m - k) / (1 - k), (cmy.y - k) / (1 - k), k};
}

Rgb cmyk_to_rgb(const Cmyk& c) { return {(1 - c.c) * (1 - c.k), (1 - c.m) * (1 - c.k), (1 - c.y) * (1 - c.k)}; }

HsvSteps hsv_steps(const Hsv& hsv) {
  const double h = hsv.h >= 360 ? hsv.h - 360 : hsv.h;  // 360° is 0°: the table's last row ends below 360
  const double c = hsv.v * hsv.s;
  const double x = c * (1 - std::fabs(std::fmod(h / 60, 2.0) - 1));
  const double m = hsv.v - c;
  Rgb p{};  // (R', G', B')
  switch (std::min(int(h / 60), 5)) {
    case 0: p = {c, x, 0}; break;
    case 1: p = {x, c, 0}; break;
    case 2: p = {0, c, x}; break;
    case 3: p = {0, x, c}; break;
    case 4: p = {x, 0, c}; break;
    default: p = {c, 0, x}; break;
  }
  return {c, x, m, p, {p.r + m, p.g + m, p.b + m}};
}

Rgb hsv_to_rgb(const Hsv& hsv) { return hsv_steps(hsv).rgb; }

Hsv rgb_to_hsv(const Rgb& c) {
  const double v = std::max({c.r, c.g, c.b});
  const double chroma = v - std::min({c.r, c.g, c.b});
  if (chroma <= 0) return {0, 0, v};  // grey: no hue, no saturation
  double h = 0;
  if (v == c.r) {
    h = 60 * ((c.g - c.b) / chroma);
    if (h < 0) h += 360;
  } else if (v == c.g) {
    h = 60 * ((c.b - c.r) / chroma + 2);
  } else {
    h = 60 * ((c.r - c.g) / chroma + 4);
  }
  if (h >= 360) h -= 360;
  return {h, chroma / v, v};
}

double srgb_to_linear(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }
double linear_to_srgb(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055; }

Lab rgb_to_lab(const Rgb& c) {
  const auto xyz = apply(kRgbToXyz, {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)});
  const double fx = lab_f(xyz[0] / kWhite[0]), fy = lab_f(xyz[1] / kWhite[1]), fz = lab_f(xyz[2] / kWhite[2]);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

Rgb lab_to_rgb(const Lab& lab) {
  const double fy = (lab.l + 16) / 116;
  const std::array<double, 3> xyz = {kWhite[0] * lab_f_inverse(fy + lab.a / 500), kWhite[1] * lab_f_inverse(fy),
                                     kWhite[2] * lab_f_inverse(fy - lab.b / 200)};
  const auto linear = apply(kXyzToRgb, xyz);
  // The transfer curve is odd-symmetric here so that out-of-gamut values stay ordered.
  auto encode = [](double l) { return l < 0 ? -linear_to_srgb(-l) : linear_to_srgb(l); };
  return {encode(linear[0]), encode(linear[1]), encode(linear[2])};
}

bool in_gamut(const Rgb& c) {
  constexpr double lo = -0.5 / 255, hi = 1 + 0.5 / 255;
  for (double v : {c.r, c.g, c.b}) {
    if (!(v >= lo && v < hi)) return false;  // also rejects NaN
  }
  return true;
}

AllModels all_models(const Rgb& rgb) {
  return {rgb, to_bytes(rgb), rgb_to_cmyk(rgb), rgb_to_hsv(rgb), rgb_to_lab(rgb)};
}

AllModels parse_conversion(const std::string& text) {
  const std::string where = "--convert " + text + ": ";
  const auto eq = text.find('=');
  const std::string model = text.substr(0, eq);
  const auto syntax =
      std::find_if(models().begin(), models().end(), [&](const ModelSyntax& m) { return model == m.name; });
  if (eq == std::string::npos || syntax == models().end()) {
    throw UsageError(where + "expects MODEL=a,b,c[,d] with MODEL one of rgb, cmyk, hsv, lab");
  }
  std::vector<std::string> fields;
  for (size_t start = eq + 1;;) {
    const auto comma = text.find(',', start);
    fields.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::string names;
  for (const auto& spec : syntax->values) names += (names.empty() ? "" : ",") + spec.name;
  if (fields.size() != syntax->values.size()) {
    throw UsageError(where + model + " takes " + std::to_string(syntax->values.size()) + " values " + names + ", got " +
                     std::to_string(fields.size()));
  }
  std::vector<double> v;
  for (size_t i = 0; i < fields.size(); ++i) {
    try {
      syntax->values[i].validate(fields[i]);  // strict: a finite number within the range
    } catch (const UsageError& e) {
      throw UsageError(where + e.what());
    }
    v.push_back(std::strtod(fields[i].c_str(), nullptr));
  }
  Rgb rgb{};
  if (model == "rgb") rgb = {v[0] / 255, v[1] / 255, v[2] / 255};
  if (model == "cmyk") rgb = cmyk_to_rgb({v[0], v[1], v[2], v[3]});
  if (model == "hsv") rgb = hsv_to_rgb({v[0], v[1], v[2]});
  if (model == "lab") {
    rgb = lab_to_rgb({v[0], v[1], v[2]});
    if (!in_gamut(rgb)) {
      throw UsageError(
          where + "this L*a*b* colour lies outside the sRGB gamut (r,g,b = " + join({rgb.r, rgb.g, rgb.b}, 3) + ")");
    }
    rgb = {clamp01(rgb.r), clamp01(rgb.g), clamp01(rgb.b)};
  }
  return all_models(rgb);
}

std::string format_rgb(const Rgb8& b) { return "rgb=" + join({double(b.r), double(b.g), double(b.b)}, 0); }
std::string format_cmyk(const Cmyk& c) { return "cmyk=" + join({c.c, c.m, c.y, c.k}, 4); }
std::string format_hsv(const Hsv& c) {
  std::string h = format_decimal(c.h, 2);
  if (h == "360") h = "0";  // H just below 360 rounds to 360, the same hue as 0
  return "hsv=" + h + "," + format_decimal(c.s, 4) + "," + format_decimal(c.v, 4);
}
std::string format_lab(const Lab& c) { return "lab=" + join({c.l, c.a, c.b}, 2); }

std::string format_all(const AllModels& c) {
  return format_rgb(c.bytes) + "\n" + format_cmyk(c.cmyk) + "\n" + format_hsv(c.hsv) + "\n" + format_lab(c.lab) + "\n";
}

}  // namespace cglab::color
