// The exercise page, docs/exercises.md, generated from docs/exercises.md.in: the template's
// placeholders name demos, variants and metrics, so every number, picture and command on the page
// comes from the demos themselves (`--json` of a headless render at the golden size), and a test
// fails when the committed page differs from a fresh generation.
//
// Placeholders, anywhere in a line:
//   {{metric DEMO/VARIANT NAME DIGITS}}  the metric NAME of that render, DIGITS decimals
//   {{param DEMO/VARIANT NAME}}          the value of parameter NAME in that render
//   {{pictures DEMO/VARIANT ...}}        a table: the goldens side by side, each variant's text below
//   {{live DEMO/VARIANT}}                the command that shows it in a window
//   {{demos SECTION}}                    the built demos whose lecture section starts with SECTION
// and one block, each of its three lines alone on its line:
//   {{topic FILE HEADING}} ... {{otherwise}} FALLBACK {{end}}
//     the body of "## HEADING" in docs/FILE where the topic page has it (the answer is written once,
//     with its demo), else a line saying so and the FALLBACK lines (what is between {{topic}} and
//     {{otherwise}} is a note for the template's reader and never printed).
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cglab::suite {

struct ExerciseSources {
  // The demo's --json for that variant (throws RuntimeError when the demo or variant is unknown).
  std::function<nlohmann::json(const std::string& demo, const std::string& variant)> render;
  std::function<std::vector<std::string>()> demos;  // build/demos.txt
  // docs/FILE, or nothing where it does not exist.
  std::function<std::optional<std::string>(const std::string& file)> read_doc;
};

// The page for `template_text`. Throws RuntimeError naming the template line of a bad placeholder
// (unknown directive, demo, variant or metric).
std::string expand_exercise_page(const std::string& template_text, const ExerciseSources& sources);

// The body of the section headed "## HEADING" in a Markdown text (up to the next heading of level
// 1 or 2), without its heading and surrounding blank lines; nothing where there is no such heading.
std::optional<std::string> markdown_section(const std::string& text, const std::string& heading);

}  // namespace cglab::suite
