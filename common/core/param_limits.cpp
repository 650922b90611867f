#include "core/param_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/errors.h"

namespace cglab {

namespace {

// Every digit of `value` (ParamValues keeps a number exactly).
std::string number_text(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// The value to stop at, for a person to read: `good` (accepted, next to the limit towards `bad`,
// reached from `before`) with six significant digits, rounded to nearest or else one step in the sixth
// digit back towards `before`, whichever is accepted and nearer to the limit than `before`; every
// digit of `good` where neither is.
std::string shortest_accepted(double before, double good, double bad,
                              const std::function<bool(const std::string&)>& accepts) {
  if (good == 0 || !std::isfinite(good)) return number_text(good);
  const double unit = std::pow(10.0, std::floor(std::log10(std::fabs(good))) - 5);
  const double back = bad > good ? std::floor(good / unit) * unit : std::ceil(good / unit) * unit;
  for (const double candidate : {good, back}) {
    char text[40];
    std::snprintf(text, sizeof text, "%.6g", candidate);
    if (std::fabs(std::strtod(text, nullptr) - good) < std::fabs(good - before) && accepts(text)) return text;
  }
  return number_text(good);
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
  const double start = std::strtod(before.c_str(), nullptr);
  double good = start;
  // Bisection on the value asked: good converges to the limit from the accepted side; 64 halvings
  // end far closer to it than the six digits shown.
  for (int step = 0; step < 64; ++step) {
    const double mid = spec.integer ? std::trunc((good + bad) / 2) : good + (bad - good) / 2;
    if (mid == good || mid == bad) break;
    (accepts(number_text(mid)) ? good : bad) = mid;
  }
  if (!accepts(spec.integer ? number_text(good) : shortest_accepted(start, good, bad, accepts))) accepts(before);
  if (params.text(name) == before) return refused;
  return "stopped at " + params.text(name) + ": " + refused;
}

std::string set_towards(ParamValues& params, const std::string& name, double value,
                        const std::function<void()>& check) {
  return set_towards(params, name, number_text(value), check);
}

}  // namespace cglab
