#include "core/params.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/errors.h"
#include "core/user_text.h"

namespace cglab {

namespace {

// Exactly the value (shortest round-trip text): near=100 and far=100.0001 stay apart.
std::string format_number(double v, bool integer) {
  return integer ? std::to_string(std::llround(v)) : shortest_number(v);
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

// The kinds of parameter the accessors read.
bool is_number(const ParamSpec& s) { return !s.is_choice; }
bool is_integer(const ParamSpec& s) { return !s.is_choice && s.integer; }
bool is_choice(const ParamSpec& s) { return s.is_choice; }
bool is_toggle(const ParamSpec& s) {  // what ParamSpec::toggle makes: the choices off and on
  return s.is_choice && s.choices.size() == 2 && s.choices[0].name == "off" && s.choices[1].name == "on";
}
std::string kind_of(const ParamSpec& s) {
  if (s.is_choice) return is_toggle(s) ? "a toggle" : "a choice";
  return s.integer ? "an integer" : "a number";
}

std::string choice_list(const std::vector<Choice>& choices) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c.name;
  return list;
}

std::vector<std::string> choice_names(const std::vector<Choice>& choices) {
  std::vector<std::string> names;
  for (const auto& c : choices) names.push_back(c.name);
  return names;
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
    throw UsageError("parameter " + name + ": " + quoted_input(text) + " is not one of " + choice_list(choices) +
                     did_you_mean(text, choice_names(choices)));
  }
  double v = 0;
  if (!parse_number(text, &v)) {
    throw UsageError("parameter " + name + ": " + quoted_input(text) + " is not a finite number");
  }
  if (integer && v != std::floor(v)) {
    throw UsageError("parameter " + name + ": " + quoted_input(text) + " is not an integer");
  }
  if (v < min || v > max) {
    throw UsageError("parameter " + name + ": " + quoted_input(text) + " is outside [" + format_number(min, integer) +
                     ", " + format_number(max, integer) + "]");
  }
  return format_number(v, integer);
}

std::string ParamSpec::listing(const std::string& value) const {
  if (is_choice) return name + "\t" + value + "\t" + choice_list(choices) + "\t\t" + meaning;
  return name + "\t" + value + "\t" + format_number(min, integer) + "\t" + format_number(max, integer) + "\t" + meaning;
}

ParamValues::ParamValues(const std::vector<ParamSpec>& specs) : specs_(&specs) { reset(); }

void ParamValues::reset() {
  values_.clear();
  for (const auto& s : *specs_) values_[s.name] = s.default_value;
}

const ParamSpec* ParamValues::find(const std::string& name) const {
  for (const auto& s : *specs_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string ParamValues::declared_names() const {
  std::string known;
  for (const auto& s : *specs_) known += (known.empty() ? "" : ", ") + s.name;
  return known.empty() ? "none" : known;
}

void ParamValues::set(const std::string& name, const std::string& text) {
  const ParamSpec* s = find(name);
  if (!s) {
    std::vector<std::string> names;
    for (const auto& spec : *specs_) names.push_back(spec.name);
    throw UsageError("unknown parameter " + quoted_input(name) + did_you_mean(name, names) +
                     " (known: " + declared_names() + ")");
  }
  values_[name] = s->validate(text);
}

std::pair<std::string, std::string> parse_assignment(const std::string& key_equals_value) {
  const auto eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw UsageError("--set expects KEY=VALUE, got " + quoted_input(key_equals_value));
  }
  return {key_equals_value.substr(0, eq), key_equals_value.substr(eq + 1)};
}

const ParamSpec& ParamValues::declared(const std::string& name, const char* accessor,
                                       bool (*fits)(const ParamSpec&)) const {
  const ParamSpec* s = find(name);
  const std::string call = std::string(accessor) + "(\"" + name + "\")";
  if (!s) throw InternalError(call + ": the demo declares no such parameter (declared: " + declared_names() + ")");
  if (!fits(*s)) throw InternalError(call + ": the parameter is " + kind_of(*s));
  return *s;
}

double ParamValues::num(const std::string& name) const {
  declared(name, "num", is_number);
  return std::strtod(values_.at(name).c_str(), nullptr);
}

int ParamValues::integer(const std::string& name) const {
  declared(name, "integer", is_integer);
  return static_cast<int>(std::llround(std::strtod(values_.at(name).c_str(), nullptr)));
}

const std::string& ParamValues::text(const std::string& name) const {
  declared(name, "text", [](const ParamSpec&) { return true; });
  return values_.at(name);
}

int ParamValues::choice_index(const std::string& name) const {
  const ParamSpec& s = declared(name, "choice_index", is_choice);
  return index_of_value(s);
}

int ParamValues::choice_value(const std::string& name) const {
  const ParamSpec& s = declared(name, "choice_value", is_choice);
  return s.choices[index_of_value(s)].value;
}

bool ParamValues::on(const std::string& name) const {
  const ParamSpec& s = declared(name, "on", is_toggle);
  return s.choices[index_of_value(s)].value != 0;
}

int ParamValues::index_of_value(const ParamSpec& s) const {
  const std::string& v = values_.at(s.name);
  for (size_t i = 0; i < s.choices.size(); ++i) {
    if (s.choices[i].name == v) return static_cast<int>(i);
  }
  throw InternalError("parameter " + s.name + " holds '" + v + "', none of its choices");  // set() validates
}

}  // namespace cglab
