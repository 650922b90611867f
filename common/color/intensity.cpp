#include "color/intensity.h"

#include <cmath>

#include "color/color_models.h"

namespace cglab::intensity {

std::vector<double> linear_levels(int count) {
  std::vector<double> levels(count);
  for (int j = 0; j < count; ++j) levels[j] = double(j) / (count - 1);
  return levels;
}

std::vector<double> logarithmic_levels(int count, double i0) {
  std::vector<double> levels(count);
  // r^j as exp(j·ln r) with ln r = -ln(i0)/(count-1): the last level is exp(-ln i0)·i0 = 1 up to
  // rounding, and is set to 1 exactly.
  const double log_ratio = -std::log(i0) / (count - 1);
  for (int j = 0; j < count; ++j) levels[j] = i0 * std::exp(j * log_ratio);
  levels[count - 1] = 1;
  return levels;
}

double framebuffer_value(double intensity, Encoding encoding) {
  return encoding == Encoding::luminance ? color::linear_to_srgb(intensity) : intensity;
}

}  // namespace cglab::intensity
