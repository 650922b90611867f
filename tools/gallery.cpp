#include "gallery.h"

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "suite.h"

namespace cglab::suite {

namespace fs = std::filesystem;

namespace {

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// "6.3" < "6.4" < "7" < "7.1": numbers compared part by part.
bool section_before(const std::string& a, const std::string& b) {
  const auto parts = [](const std::string& s) {
    std::vector<int> v;
    std::istringstream in(s);
    for (std::string p; std::getline(in, p, '.');) v.push_back(p.empty() ? 0 : std::atoi(p.c_str()));
    return v;
  };
  return parts(a) < parts(b);
}

std::string lsb(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(v < 10 ? 1 : 0) << v;
  return s.str();
}

const char* kStyle =
    "body{font-family:'DejaVu Sans',sans-serif;margin:1em 2em;color:#222}"
    "table{border-collapse:collapse;margin-bottom:1.5em}th,td{padding:4px 6px;vertical-align:top;text-align:left}"
    "th{background:#eee;position:sticky;top:0}tr.ok{background:#f4fbf4}tr.bad{background:#fde4e4}"
    "td.text{max-width:22em;font-size:90%}td.cell{font-size:80%}"
    ".render{position:relative;display:inline-block;width:192px;height:192px}"
    ".render img{width:192px;height:192px;image-rendering:pixelated;display:block}"
    ".render img.golden{position:absolute;left:0;top:0;opacity:0}.render:hover img.golden{opacity:1}"
    ".summary{font-size:130%}.summary .failed{color:#b00}.meta{color:#555;font-size:85%}"
    "body.failures-only tr.ok,body.failures-only .catalogue{display:none}"
    "code{background:#f3f3f3;padding:0 2px}";

// Counts what the page shows once it has loaded, for the browser test: images that did not load,
// rows that passed and failed. The summary line is written by the suite, these by the browser.
const char* kScript =
    "<script>window.addEventListener('load',function(){"
    "var imgs=document.images,broken=0;for(var i=0;i<imgs.length;i++){"
    "if(!imgs[i].complete||imgs[i].naturalWidth===0)broken++;}"
    "var b=document.body;b.dataset.images=imgs.length;b.dataset.brokenImages=broken;"
    "b.dataset.rowsPassed=document.querySelectorAll('tr.ok').length;"
    "b.dataset.rowsFailed=document.querySelectorAll('tr.bad').length;b.dataset.loaded='yes';});"
    "function failuresOnly(on){document.body.classList.toggle('failures-only',on);}</script>";

std::string render_cell(const GalleryRow& row, const std::string& backend) {
  const auto found = row.renders.find(backend);
  if (found == row.renders.end()) return "<td class=cell>not built</td>";
  const GalleryRender& r = found->second;
  std::ostringstream h;
  h << "<td class=cell>";
  if (!r.png.empty() && r.error.empty()) {
    h << "<span class=render title=\"" << backend << " render; the golden while the pointer is here\"><img src=\""
      << html_escape(r.png) << "\" alt=\"" << backend << " render\">";
    if (!row.golden.empty()) h << "<img class=golden src=\"" << html_escape(row.golden) << "\" alt=\"golden\">";
    h << "</span><br>";
  }
  h << "<b>" << r.status() << "</b>";
  if (r.compared) {
    h << " max " << lsb(r.compared->max_error_lsb) << " LSB<br>" << r.compared->failing_pixels << " px unexplained, "
      << r.compared->edge_pixels << " edge px, " << r.compared->ramp_pixels << " ramp px<br>"
      << r.compared->differing_pixels << " px differ";
  }
  h << "<br>" << std::fixed << std::setprecision(1) << r.render_ms << " ms";
  if (!r.error.empty()) h << "<br>" << html_escape(r.error);
  h << "</td>";
  return h.str();
}

// The difference column: the backend with the largest error, or the first failure.
std::string difference_cell(const GalleryRow& row) {
  const GalleryRender* worst = nullptr;
  std::string worst_backend;
  for (const auto& [backend, r] : row.renders) {
    if (r.diff.empty() || !r.compared) continue;
    const bool worse = !worst || (!r.passed() && worst->passed()) ||
                       (r.passed() == worst->passed() && r.compared->max_error_lsb > worst->compared->max_error_lsb);
    if (worse) {
      worst = &r;
      worst_backend = backend;
    }
  }
  if (!worst) return "<td class=cell>none</td>";
  return "<td class=cell><span class=render><img src=\"" + html_escape(worst->diff) +
         "\" alt=\"difference\"></span><br>" + worst_backend +
         " − golden, ×32; red unexplained, yellow edge, blue ramp</td>";
}

std::string header(const GalleryRun& run, bool with_demo) {
  std::string h = "<tr><th>" + std::string(with_demo ? "demo / variant" : "variant") + "</th><th>golden</th>";
  for (const auto& b : run.backends) h += "<th>" + b + "</th>";
  return h + "<th>difference</th></tr>";
}

std::string row_html(const GalleryRun& run, const GalleryRow& row, bool with_demo) {
  std::ostringstream h;
  h << "<tr class=" << (row.passed() ? "ok" : "bad") << " id=\"" << row.demo << "-" << row.variant
    << "\"><td class=text><b>" << (with_demo ? row.demo + " / " : "") << row.variant << "</b><br>"
    << html_escape(row.meaning);
  if (row.tolerance) {
    h << "<br><span class=meta>tolerance " << row.tolerance->threshold_lsb << " LSB, "
      << row.tolerance->max_failing_pixels << " px unexplained, " << row.tolerance->max_edge_pixels << " edge px, "
      << row.tolerance->max_ramp_pixels << " ramp px: " << html_escape(row.tolerance->reason) << "</span>";
  }
  h << "</td><td class=cell>";
  if (!row.golden.empty()) {
    h << "<span class=render><img src=\"" << html_escape(row.golden) << "\" alt=\"golden\"></span>";
  } else {
    h << "no golden";
  }
  h << "</td>";
  for (const auto& b : run.backends) h << render_cell(row, b);
  h << difference_cell(row) << "</tr>";
  return h.str();
}

nlohmann::json render_json(const GalleryRender& r) {
  nlohmann::json j = {{"status", r.status()}, {"passed", r.passed()}, {"render_ms", r.render_ms}};
  if (!r.png.empty()) j["image"] = r.png;
  if (!r.diff.empty()) j["diff"] = r.diff;
  if (r.compared) {
    j["max_error_lsb"] = r.compared->max_error_lsb;
    j["rms_error_lsb"] = r.compared->rms_error_lsb;
    j["failing_pixels"] = r.compared->failing_pixels;
    j["edge_pixels"] = r.compared->edge_pixels;
    j["ramp_pixels"] = r.compared->ramp_pixels;
    j["differing_pixels"] = r.compared->differing_pixels;
  }
  if (!r.error.empty()) j["error"] = r.error;
  return j;
}

}  // namespace

std::string GalleryRender::status() const {
  if (!error.empty()) return "error";
  return compared && compared->passed ? "ok" : "DIFFERS";
}

bool GalleryRow::passed() const {
  return !renders.empty() &&
         std::all_of(renders.begin(), renders.end(), [](const auto& r) { return r.second.passed(); });
}

GalleryCounts count(const GalleryRun& run) {
  GalleryCounts c;
  for (const auto& row : run.rows) {
    ++c.variants;
    ++(row.passed() ? c.passed : c.failed);
    for (const auto& [backend, r] : row.renders) {
      ++c.renders;
      ++(r.passed() ? c.renders_passed : c.renders_failed);
    }
  }
  return c;
}

std::string section_number(const std::string& section) {
  static const std::regex number(R"(^\s*([0-9]+(\.[0-9]+)*))");
  std::smatch m;
  return std::regex_search(section, m, number) ? m[1].str() : "other";
}

void write_gallery(const GalleryRun& run, const std::string& out) {
  const GalleryCounts c = count(run);
  std::ostringstream h;
  h << "<!doctype html><html lang=en><meta charset=utf-8><title>cglab gallery</title><style>" << kStyle << "</style>"
    << kScript << "<body><h1>cglab gallery</h1><p class=summary><span class=passed>" << c.passed
    << " passed</span>, <span class=failed>" << c.failed << " failed</span> (variants; renders: " << c.renders_passed
    << " passed, " << c.renders_failed << " failed)</p><p class=meta>" << html_escape(run.date) << " · commit "
    << html_escape(run.commit) << " · " << run.size << "×" << run.size;
  for (const auto& b : run.backends) {
    const auto r = run.renderers.find(b);
    h << " · " << b << ": " << html_escape(r == run.renderers.end() ? "no render" : r->second);
  }
  h << "</p><p><a href=\"exercises.html\">The lecture's exercises, answered</a> · <a "
       "href=\"report.json\">report.json</a>"
       " · <label><input type=checkbox onchange=\"failuresOnly(this.checked)\"> failures only</label></p>"
       "<p class=meta>Point at a render to see its golden in its place. Difference: |render − golden| ×32, red where "
       "a pixel is over the tolerance.</p>";
  std::vector<const GalleryRow*> failed;
  for (const auto& row : run.rows)
    if (!row.passed()) failed.push_back(&row);
  if (!failed.empty()) {
    h << "<h2>Failures</h2><table>" << header(run, true);
    for (const GalleryRow* row : failed) h << row_html(run, *row, true);
    h << "</table>";
  }
  // The catalogue: lecture sections in order, demos in the build's order within a section.
  std::vector<std::string> sections;
  for (const auto& row : run.rows) {
    const std::string n = section_number(row.section);
    if (std::find(sections.begin(), sections.end(), n) == sections.end()) sections.push_back(n);
  }
  std::stable_sort(sections.begin(), sections.end(), section_before);
  h << "<div class=catalogue>";
  for (const auto& n : sections) {
    h << "<h2>Lecture section " << n << "</h2>";
    std::string demo;
    for (const auto& row : run.rows) {
      if (section_number(row.section) != n || !row.passed()) continue;
      if (row.demo != demo) {
        if (!demo.empty()) h << "</table>";
        demo = row.demo;
        h << "<h3 id=\"" << demo << "\">" << demo << " <span class=meta>— " << html_escape(row.section) << ": "
          << html_escape(row.summary) << "</span></h3><table>" << header(run, false);
      }
      h << row_html(run, row, false);
    }
    if (!demo.empty()) h << "</table>";
  }
  h << "</div></body></html>\n";
  write_text_atomic(out + "/index.html", h.str());

  nlohmann::json report = {{"date", run.date},
                           {"commit", run.commit},
                           {"size", {run.size, run.size}},
                           {"backends", run.backends},
                           {"GL_RENDERER", run.renderers},
                           {"counts",
                            {{"variants", c.variants},
                             {"passed", c.passed},
                             {"failed", c.failed},
                             {"renders", c.renders},
                             {"renders_passed", c.renders_passed},
                             {"renders_failed", c.renders_failed}}},
                           {"paths", "relative to this file"}};
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : run.rows) {
    nlohmann::json j = {{"demo", row.demo},
                        {"section", row.section},
                        {"variant", row.variant},
                        {"description", row.meaning},
                        {"passed", row.passed()}};
    if (!row.golden.empty()) j["golden"] = row.golden;
    if (row.tolerance) {
      j["tolerance"] = {{"threshold_lsb", row.tolerance->threshold_lsb},
                        {"max_failing_pixels", row.tolerance->max_failing_pixels},
                        {"ramp_step_lsb", row.tolerance->ramp_step_lsb},
                        {"max_ramp_pixels", row.tolerance->max_ramp_pixels},
                        {"max_edge_pixels", row.tolerance->max_edge_pixels},
                        {"edge_reach_px", row.tolerance->edge_reach_px},
                        {"reason", row.tolerance->reason}};
    }
    nlohmann::json renders = nlohmann::json::object();
    for (const auto& [backend, r] : row.renders) renders[backend] = render_json(r);
    j["renders"] = renders;
    rows.push_back(j);
  }
  report["rows"] = rows;
  write_text_atomic(out + "/report.json", report.dump(1) + "\n");
}

std::string markdown_to_html(const std::string& markdown, const std::string& title) {
  cmark_gfm_core_extensions_ensure_registered();
  cmark_parser* parser = cmark_parser_new(CMARK_OPT_DEFAULT);
  for (const char* name : {"table", "autolink", "strikethrough"}) {
    if (cmark_syntax_extension* ext = cmark_find_syntax_extension(name))
      cmark_parser_attach_syntax_extension(parser, ext);
  }
  cmark_parser_feed(parser, markdown.data(), markdown.size());
  cmark_node* document = cmark_parser_finish(parser);
  char* body = cmark_render_html(document, CMARK_OPT_DEFAULT, cmark_parser_get_syntax_extensions(parser));
  std::string html = "<!doctype html><html lang=en><meta charset=utf-8><title>" + html_escape(title) +
                     "</title><style>" + kStyle + "td img{width:192px;image-rendering:pixelated}</style>" + kScript +
                     "<body><p><a href=\"index.html\">gallery</a> · <a href=\"exercises.html\">exercises</a></p>" +
                     body + "</body></html>\n";
  std::free(body);
  cmark_node_free(document);
  cmark_parser_free(parser);
  return html;
}

void write_exercise_pages(const std::string& exercise_page, const std::string& out) {
  static const std::regex golden_ref(R"(\]\(\.\./golden/([^)\s]+\.png)\))");
  static const std::regex doc_link(R"(\]\(([A-Za-z0-9_-]+)\.md(#[^)\s]*)?\))");
  const fs::path docs = fs::path(exercise_page).parent_path();
  // The page, then each docs page it links (once), each with its goldens copied and links rewritten.
  std::vector<std::string> pages = {fs::path(exercise_page).stem().string()};
  std::set<std::string> seen(pages.begin(), pages.end());
  for (size_t i = 0; i < pages.size(); ++i) {
    const std::string source = (docs / (pages[i] + ".md")).string();
    std::string text = read_text(source);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), golden_ref); it != std::sregex_iterator(); ++it) {
      // ../golden/X.png as the page links it, from the docs folder.
      const fs::path from = docs / ".." / "golden" / (*it)[1].str(), to = fs::path(out) / "golden" / (*it)[1].str();
      if (fs::exists(to)) continue;
      fs::create_directories(to.parent_path());
      fs::copy_file(from, to);
    }
    for (auto it = std::sregex_iterator(text.begin(), text.end(), doc_link); it != std::sregex_iterator(); ++it) {
      const std::string linked = (*it)[1].str();
      if (fs::is_regular_file(docs / (linked + ".md")) && seen.insert(linked).second) pages.push_back(linked);
    }
    text = std::regex_replace(text, golden_ref, "](golden/$1)");
    text = std::regex_replace(text, doc_link, "]($1.html$2)");
    write_text_atomic(out + "/" + pages[i] + ".html", markdown_to_html(text, "cglab: " + pages[i]));
  }
}

}  // namespace cglab::suite
