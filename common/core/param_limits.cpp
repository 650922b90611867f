#include "core/param_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/errors.h"

namespace cglab {

namespace {

// Every digit of `value`: ParamValues::set rounds it to the form it keeps.
std::string number_text(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

std::string set_towards(ParamValues& params, const std::string& name, const std::string& text,
                        const std::function<void()>& check) {
  std::string reason;
  const auto accepts = [&](const std::string& value) {
    try {
      params.set(name, value);
      check();
      return true;
    } catch (const UsageError& e) {
      reason = e.what();
      return false;
    }
  };
  const std::string before = params.text(name);
  if (accepts(text)) return "";
  const std::string refused = reason;
  const ParamSpec& spec =
      *std::find_if(params.specs().begin(), params.specs().end(), [&](const ParamSpec& s) { return s.name == name; });
  double bad = 0;
  if (spec.is_choice || std::sscanf(text.c_str(), "%lf", &bad) != 1 || !std::isfinite(bad)) {
    accepts(before);
    return refused;
  }
  double good = std::strtod(before.c_str(), nullptr);
  // Bisection on the value asked; set() stores each try rounded, so good converges to
  // the last value whose stored form the demo accepts; 64 halvings are more than six digits need.
  for (int step = 0; step < 64; ++step) {
    const double mid = spec.integer ? std::trunc((good + bad) / 2) : good + (bad - good) / 2;
    if (mid == good || mid == bad) break;
    (accepts(number_text(mid)) ? good : bad) = mid;
  }
  if (!accepts(number_text(good))) accepts(before);
  if (params.text(name) == before) return refused;
  return "stopped at " + params.text(name) + ": " + refused;
}

std::string set_towards(ParamValues& params, const std::string& name, double value,
                        const std::function<void()>& check) {
  return set_towards(params, name, number_text(value), check);
}

}  // namespace cglab
