#include "core/params.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"

namespace cglab {

namespace {

std::string format_number(double v, bool integer) {
  std::ostringstream out;
  if (integer) {
    out << static_cast<long long>(std::llround(v));
  } else {
    out << v;
  }
  return out.str();
}

// Strict number parsing: the whole text must be a finite number.
bool parse_number(const std::string& text, double* out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

std::string choice_list(const std::vector<Choice>& choices) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c.name;
  return list;
}

}  // namespace

ParamSpec ParamSpec::number(std::string name, double def, double min, double max, std::string meaning) {
  ParamSpec s;
  s.name = std::move(name);
  s.meaning = std::move(meaning);
  s.min = min;
  s.max = max;
  s.default_value = format_number(def, false);
  return s;
}

ParamSpec ParamSpec::integral(std::string name, int def, int min, int max, std::string meaning) {
  ParamSpec s = number(std::move(name), def, min, max, std::move(meaning));
  s.integer = true;
  s.default_value = format_number(def, true);
  return s;
}

ParamSpec ParamSpec::choice(std::string name, std::string def, std::vector<Choice> choices, std::string meaning) {
  ParamSpec s;
  s.name = std::move(name);
  s.meaning = std::move(meaning);
  s.is_choice = true;
  s.choices = std::move(choices);
  s.default_value = std::move(def);
  return s;
}

ParamSpec ParamSpec::toggle(std::string name, bool def, std::string meaning) {
  return choice(std::move(name), def ? "on" : "off", {{"off", 0}, {"on", 1}}, std::move(meaning));
}

std::string ParamSpec::validate(const std::string& text) const {
  if (is_choice) {
    for (const auto& c : choices) {
      if (c.name == text) return text;
    }
    throw UsageError("parameter " + name + ": '" + text + "' is not one of " + choice_list(choices));
  }
  double v = 0;
  if (!parse_number(text, &v)) {
    throw UsageError("parameter " + name + ": '" + text + "' is not a finite number");
  }
  if (integer && v != std::floor(v)) {
    throw UsageError("parameter " + name + ": '" + text + "' is not an integer");
  }
  if (v < min || v > max) {
    throw UsageError("parameter " + name + ": " + text + " is outside [" + format_number(min, integer) + ", " +
                     format_number(max, integer) + "]");
  }
  return format_number(v, integer);
}

std::string ParamSpec::listing() const {
  if (is_choice) return name + "\t" + default_value + "\t" + choice_list(choices) + "\t\t" + meaning;
  return name + "\t" + default_value + "\t" + format_number(min, integer) + "\t" + format_number(max, integer) + "\t" +
         meaning;
}

ParamValues::ParamValues(const std::vector<ParamSpec>& specs) : specs_(&specs) { reset(); }

void ParamValues::reset() {
  values_.clear();
  for (const auto& s : *specs_) values_[s.name] = s.default_value;
}

const ParamSpec& ParamValues::spec(const std::string& name) const {
  for (const auto& s : *specs_) {
    if (s.name == name) return s;
  }
  std::string known;
  for (const auto& s : *specs_) known += (known.empty() ? "" : ", ") + s.name;
  throw UsageError("unknown parameter '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
}

void ParamValues::set(const std::string& name, const std::string& text) { values_[name] = spec(name).validate(text); }

std::pair<std::string, std::string> parse_assignment(const std::string& key_equals_value) {
  const auto eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw UsageError("--set expects KEY=VALUE, got '" + key_equals_value + "'");
  }
  return {key_equals_value.substr(0, eq), key_equals_value.substr(eq + 1)};
}

double ParamValues::num(const std::string& name) const {
  spec(name);
  return std::strtod(values_.at(name).c_str(), nullptr);
}

int ParamValues::integer(const std::string& name) const { return static_cast<int>(std::llround(num(name))); }

const std::string& ParamValues::text(const std::string& name) const {
  spec(name);
  return values_.at(name);
}

int ParamValues::choice_index(const std::string& name) const {
  const ParamSpec& s = spec(name);
  const std::string& v = values_.at(name);
  for (size_t i = 0; i < s.choices.size(); ++i) {
    if (s.choices[i].name == v) return static_cast<int>(i);
  }
  throw RuntimeError("parameter " + name + " is not a choice");
}

int ParamValues::choice_value(const std::string& name) const { return spec(name).choices.at(choice_index(name)).value; }

bool ParamValues::on(const std::string& name) const { return choice_value(name) != 0; }

}  // namespace cglab
