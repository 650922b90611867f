// Achromatic light, lecture 7.1 "Achromatisches Licht": intensity 0 (black) .. 1 (white), shown in
// `count` steps. Linear steps are equally spaced; logarithmic steps grow by a constant ratio, as
// the eye's sensitivity to a relative change suggests (Foley et al.: I_j = I_0·r^j, r = (1/I_0)^(1/(count-1)),
// I_0 the darkest level the display shows, I_(count-1) = 1).
#pragma once
#include <vector>

namespace cglab::intensity {

// j / (count - 1), j = 0 .. count-1; count >= 2.
std::vector<double> linear_levels(int count);
// i0 · r^j with r = (1/i0)^(1/(count-1)); count >= 2, 0 < i0 < 1. The last level is exactly 1.
std::vector<double> logarithmic_levels(int count, double i0);

// How an intensity reaches the framebuffer: as light (the sRGB curve turns luminance into the
// value a monitor shows at that luminance) or written as it is (the monitor's curve then applies).
enum class Encoding { luminance, framebuffer };
double framebuffer_value(double intensity, Encoding encoding);

}  // namespace cglab::intensity
