// Demo parameters: what a demo declares (name, default, range or choices, meaning) and the values a
// run uses. Values come from a variant's preset, then --set, then live edits in the window.
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cglab {

struct Choice {
  std::string name;  // what the user types, e.g. "lequal"
  int value;         // what GL gets, e.g. GL_LEQUAL
};

struct ParamSpec {
  std::string name;
  std::string meaning;
  std::string default_value;
  bool is_choice = false;
  double min = 0, max = 0;  // numbers only
  bool integer = false;     // numbers only
  std::vector<Choice> choices;

  static ParamSpec number(std::string name, double def, double min, double max, std::string meaning);
  static ParamSpec integral(std::string name, int def, int min, int max, std::string meaning);
  static ParamSpec choice(std::string name, std::string def, std::vector<Choice> choices, std::string meaning);
  static ParamSpec toggle(std::string name, bool def, std::string meaning);  // choice off|on

  // Parses and checks `text`; throws UsageError naming the parameter and the allowed values.
  std::string validate(const std::string& text) const;
  // The --list-params line: name, value, min, max, meaning (or name, value, a|b|c, "", meaning),
  // with the value a run uses (its variant's preset and --set over the default).
  std::string listing(const std::string& value) const;
};

using Settings = std::vector<std::pair<std::string, std::string>>;  // parameter name, value

// A named preset of parameter values: one picture of the lecture.
struct Variant {
  std::string name;
  std::string meaning;
  Settings preset;  // applied over the defaults; --set applies over this
};

// "KEY=VALUE" as given to --set; throws UsageError without a key or '='.
std::pair<std::string, std::string> parse_assignment(const std::string& key_equals_value);

// The current value of every parameter of a demo, always valid against its specs.
class ParamValues {
 public:
  explicit ParamValues(const std::vector<ParamSpec>& specs);

  // A value the user gave (--set, a batch line, the window's panel): throws UsageError for a name
  // the demo does not declare and for a value its spec rejects.
  void set(const std::string& name, const std::string& text);
  void reset();

  // What the demo's code reads. A name it never declared, or an accessor of another kind than
  // the parameter's, is the demo's programming error: InternalError, never blamed on the user.
  double num(const std::string& name) const;               // a number (integral or not)
  int integer(const std::string& name) const;              // an integral number
  bool on(const std::string& name) const;                  // a toggle
  const std::string& text(const std::string& name) const;  // any parameter, as its text
  int choice_value(const std::string& name) const;         // a choice: the GL enum of its value
  int choice_index(const std::string& name) const;         // a choice: the index of its value

  const std::vector<ParamSpec>& specs() const { return *specs_; }
  const std::map<std::string, std::string>& all() const { return values_; }

 private:
  const ParamSpec* find(const std::string& name) const;
  // The spec the demo's code reads through `accessor`, which reads parameters that `fit`;
  // throws InternalError.
  const ParamSpec& declared(const std::string& name, const char* accessor, bool (*fits)(const ParamSpec&)) const;
  std::string declared_names() const;
  int index_of_value(const ParamSpec& choice) const;

  const std::vector<ParamSpec>* specs_;
  std::map<std::string, std::string> values_;
};

}  // namespace cglab
