#include "exercise_page.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>

#include "core/errors.h"

namespace cglab::suite {

namespace {

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::pair<std::string, std::string> demo_variant(const std::string& word) {
  const auto slash = word.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == word.size())
    throw RuntimeError("'" + word + "' is not DEMO/VARIANT");
  return {word.substr(0, slash), word.substr(slash + 1)};
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  std::string s = text;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.00"
  return s;
}

// A description inside a table cell: a '|' would end the cell.
std::string cell(const std::string& text) { return std::regex_replace(text, std::regex("\\|"), "\\|"); }

std::string trim_blank_lines(const std::string& text) {
  const auto first = text.find_first_not_of('\n');
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of('\n');
  return text.substr(first, last - first + 1);
}

class Expander {
 public:
  explicit Expander(const ExerciseSources& sources) : sources_(sources) {}

  std::string directive(const std::string& name, const std::string& args) {
    const auto w = words(args);
    if (name == "metric") {
      if (w.size() != 3) throw RuntimeError("metric takes DEMO/VARIANT NAME DIGITS");
      const auto [demo, variant] = demo_variant(w[0]);
      const nlohmann::json& metrics = render(demo, variant).at("metrics");
      if (!metrics.contains(w[1]) || !metrics[w[1]].is_number())
        throw RuntimeError(w[0] + " has no metric " + w[1] + " (its metrics: " + metrics.dump() + ")");
      const int digits = std::stoi(w[2]);
      if (digits < 0 || digits > 9) throw RuntimeError("DIGITS must be 0..9");
      return fixed(metrics[w[1]].get<double>(), digits);
    }
    if (name == "param") {
      if (w.size() != 2) throw RuntimeError("param takes DEMO/VARIANT NAME");
      const auto [demo, variant] = demo_variant(w[0]);
      const nlohmann::json& params = render(demo, variant).at("params");
      if (!params.contains(w[1])) throw RuntimeError(w[0] + " has no parameter " + w[1]);
      return params[w[1]].is_string() ? params[w[1]].get<std::string>() : params[w[1]].dump();
    }
    if (name == "pictures") {
      if (w.empty()) throw RuntimeError("pictures takes DEMO/VARIANT ...");
      // Side by side: the goldens in the header row, each variant's text under its picture.
      std::string images = "|", rule = "|", texts = "|";
      for (const auto& word : w) {
        const auto [demo, variant] = demo_variant(word);
        const nlohmann::json& j = render(demo, variant);
        images += " ![" + word + "](../golden/" + word + ".png) |";
        rule += "---|";
        texts += " `" + word + "`: " + cell(j.value("variant_meaning", "")) + " |";
      }
      return images + "\n" + rule + "\n" + texts;
    }
    if (name == "live") {
      if (w.size() != 1) throw RuntimeError("live takes DEMO/VARIANT");
      const auto [demo, variant] = demo_variant(w[0]);
      render(demo, variant);  // the variant exists
      return "`build/bin/" + demo + " --variant " + variant + "`";
    }
    if (name == "demos") {
      if (w.size() != 1) throw RuntimeError("demos takes SECTION");
      std::string list;
      for (const auto& demo : sources_.demos()) {
        const nlohmann::json& j = render(demo, "");
        const std::string section = j.at("section").get<std::string>();
        if (section.rfind(w[0], 0) != 0) continue;
        list += "- `" + demo + "` (lecture " + section + "): " + j.value("summary", "") + "\n";
      }
      if (list.empty()) return "*No built demo has lecture section " + w[0] + " yet.*";
      list.pop_back();
      return list;
    }
    throw RuntimeError("unknown placeholder {{" + name + "}}");
  }

 private:
  const nlohmann::json& render(const std::string& demo, const std::string& variant) {
    const std::string key = demo + "/" + variant;
    auto found = cache_.find(key);
    if (found == cache_.end()) found = cache_.emplace(key, sources_.render(demo, variant)).first;
    return found->second;
  }

  const ExerciseSources& sources_;
  std::map<std::string, nlohmann::json> cache_;
};

// GitHub's anchor of a heading: lower case, spaces to '-', punctuation other than '-' and '_' dropped.
std::string anchor(const std::string& heading) {
  std::string out;
  for (const unsigned char c : heading) {
    if (c == ' ') {
      out += '-';
    } else if (c >= 0x80 || std::isalnum(c) || c == '-' || c == '_') {
      out += static_cast<char>(c >= 0x80 ? c : std::tolower(c));
    }
  }
  return out;
}

}  // namespace

std::optional<std::string> markdown_section(const std::string& text, const std::string& heading) {
  std::istringstream in(text);
  std::string line, body;
  bool inside = false, fenced = false;
  for (; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    const bool top_heading = !fenced && (line.rfind("# ", 0) == 0 || line.rfind("## ", 0) == 0);
    if (inside && top_heading) break;
    if (inside) body += line + "\n";
    if (top_heading && line.substr(line.find(' ') + 1) == heading) inside = true;
  }
  if (!inside) return std::nullopt;
  return trim_blank_lines(body);
}

std::string expand_exercise_page(const std::string& template_text, const ExerciseSources& sources) {
  static const std::regex placeholder(R"(\{\{([a-z]+)(?: ([^}]*))?\}\})");
  static const std::regex topic_line(R"(\{\{topic (\S+) ([^}]+)\}\})");
  Expander expander(sources);
  std::vector<std::string> lines;
  {
    std::istringstream in(template_text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  std::string page;
  const auto fail = [](size_t index, const std::string& what) {
    return RuntimeError("exercise template line " + std::to_string(index + 1) + ": " + what);
  };
  // Expands the placeholders of lines [from, to) into the page.
  const auto expand = [&](size_t from, size_t to) {
    for (size_t i = from; i < to; ++i) {
      const std::string& line = lines[i];
      const auto literal = [&](auto first, auto last) {
        const std::string text(first, last);
        if (text.find("{{") != std::string::npos) throw fail(i, "a '{{' that is no placeholder here");
        page += text;
      };
      auto begin = line.cbegin();
      for (std::smatch m; std::regex_search(begin, line.cend(), m, placeholder); begin = m[0].second) {
        literal(begin, m[0].first);
        try {
          page += expander.directive(m[1], m[2]);
        } catch (const std::exception& e) {
          throw fail(i, e.what());
        }
      }
      literal(begin, line.cend());
      page += "\n";
    }
  };
  size_t start = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, topic_line)) continue;
    expand(start, i);
    // {{topic FILE HEADING}} [lines] {{otherwise}} [lines] {{end}}: the topic page's section where it
    // has one, else the lines after {{otherwise}}.
    size_t otherwise = 0, end = 0;
    for (size_t j = i + 1; j < lines.size() && !end; ++j) {
      if (lines[j] == "{{otherwise}}") otherwise = j;
      if (lines[j] == "{{end}}") end = j;
    }
    if (!end || !otherwise) throw fail(i, "{{topic}} needs {{otherwise}} and {{end}} lines after it");
    const std::string file = m[1], heading = m[2];
    const auto doc = sources.read_doc(file);
    const auto body = doc ? markdown_section(*doc, heading) : std::nullopt;
    if (body) {
      page += "*From [" + file + "](" + file + "#" + anchor(heading) + "), written with its demo:*\n\n" + *body + "\n";
    } else {
      page += "*The topic page docs/" + file +
              (doc ? " has no section \"" + heading + "\" yet" : " does not exist yet") +
              "; the answer here is this page's own.*\n\n";
      expand(otherwise + 1, end);
    }
    start = end + 1;
    i = end;
  }
  expand(start, lines.size());
  return page;
}

}  // namespace cglab::suite
