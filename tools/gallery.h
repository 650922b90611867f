// The gallery as a lecture catalogue: out/gallery/index.html and report.json, written from the
// renders the suite made. Grouped by lecture section and demo, one row per variant with its text
// and the columns golden / one per backend / difference; failures first in a table of their own, a
// summary count at the top, a "failures only" filter, and a render that shows its golden while the
// pointer is over it. The folder is self-contained: the goldens it shows are copied into it, and
// every path in the page and in report.json is relative to the folder. The exercise page
// (docs/exercises.md) and the topic pages it links are converted to HTML beside it (cmark-gfm).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compare/compare.h"

namespace cglab::suite {

struct GalleryRender {
  std::string png;    // the render, inside the gallery folder
  std::string diff;   // its amplified difference from the golden, where compared
  std::string error;  // why it did not render or could not be compared; empty when it was
  std::optional<CompareResult> compared;
  double render_ms = 0;
  bool passed() const { return error.empty() && compared && compared->passed; }
  std::string status() const;  // "ok", "DIFFERS", "error"
};

struct GalleryRow {
  std::string demo, section, summary, variant, meaning;
  std::string golden;                            // the golden's copy inside the gallery folder
  std::optional<Tolerance> tolerance;            // from golden/tolerances.json
  std::map<std::string, GalleryRender> renders;  // by backend
  bool passed() const;
};

struct GalleryRun {
  std::string date;    // UTC, ISO 8601
  std::string commit;  // git describe of the checkout, "+changes" when it has uncommitted changes
  int size = 256;
  std::vector<std::string> backends;             // the columns, in order
  std::map<std::string, std::string> renderers;  // GL_RENDERER by backend
  std::vector<GalleryRow> rows;                  // in the demos' order
};

struct GalleryCounts {
  int variants = 0, passed = 0, failed = 0;
  int renders = 0, renders_passed = 0, renders_failed = 0;
};
GalleryCounts count(const GalleryRun& run);

// The lecture section's number: "6.3" of "6.3 Stencil Buffer: Hidden Line", "6" of "6 Depth-Buffer".
std::string section_number(const std::string& section);

// Writes <out>/index.html and <out>/report.json (paths relative to `out`).
void write_gallery(const GalleryRun& run, const std::string& out);

// Writes <out>/exercises.html from the exercise page, and <out>/<topic>.html for each docs page it
// links; the goldens they show (../golden/ from the docs folder) are copied into <out>/golden/.
void write_exercise_pages(const std::string& exercise_page, const std::string& out);

// Markdown (GitHub's flavour: tables) as an HTML document with this title.
std::string markdown_to_html(const std::string& markdown, const std::string& title);

}  // namespace cglab::suite
