#include "lighting/shading_views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "toolkit/text.h"

namespace cglab::shading {

namespace {

// The slide's comparison table, row by row: its heading, then one entry per method.
const char* const kTable[kTableRows][4] = {
    {"Verwendete Normale", "Flächennormale", "Vertexnormale", "interpoliert"},
    {"Beleuchtungsrechnung an", "einem Vertex", "allen Vertices", "jedem Pixel"},
    {"Farbe des Pixels", "konstant", "interpoliert", "je Pixel"},
};

// The exact picture as GL would store it: 8 bits, rounded.
Image rounded(const ExactFrame& exact) {
  Image image{exact.width(), exact.height(), std::vector<std::uint8_t>(size_t(exact.width()) * exact.height() * 3)};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int k = 0; k < 3; ++k) {
        image.pixel(x, y)[k] = std::uint8_t(std::lround(std::clamp(exact.colour(x, y)[k], 0.0, 1.0) * 255));
      }
    }
  }
  return image;
}

// The viewport's pixels of `from` into `into` (both of the frame's size).
void paste(const Image& from, const Viewport& v, Image& into) {
  for (int y = into.height - v.y - v.height; y < into.height - v.y; ++y) {
    std::copy_n(from.pixel(v.x, y), 3 * v.width, into.pixel(v.x, y));
  }
}

// The error heat map: navy (0) - blue - green - yellow - red (>= scale LSB).
glm::dvec3 heat(double fraction) {
  static const glm::dvec3 stops[5] = {
      {0.05, 0.05, 0.35}, {0.1, 0.45, 0.95}, {0.2, 0.8, 0.3}, {1, 0.85, 0.1}, {1, 0.1, 0.1}};
  const double f = std::clamp(fraction, 0.0, 1.0) * 4;
  const int i = std::min(3, int(f));
  return glm::mix(stops[i], stops[i + 1], f - i);
}

std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// The outline of the exact surface: covered pixels next to uncovered ones, drawn as pixel points.
void draw_exact_outline(const ExactFrame& exact, const Viewport& v) {
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, v.width, 0, v.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 0.9f, 0.2f);
  glBegin(GL_POINTS);
  for (int row = 0; row < v.height; ++row) {
    for (int column = 0; column < v.width; ++column) {
      const int x = v.x + column, y = exact.height() - 1 - (v.y + row);
      if (!exact.covered(x, y)) continue;
      const bool edge = column == 0 || row == 0 || column == v.width - 1 || row == v.height - 1 ||
                        !exact.covered(x - 1, y) || !exact.covered(x + 1, y) || !exact.covered(x, y - 1) ||
                        !exact.covered(x, y + 1);
      if (edge) glVertex2d(column + 0.5, row + 0.5);
    }
  }
  glEnd();
}

// The viewport's pixels of `image` become the heat map of the frame's difference from the exact
// picture; the background (neither covers the pixel) stays black.
void put_heat_map(const Image& frame, const ExactFrame& exact, const Viewport& v, double scale, Image& image) {
  for (int y = image.height - v.y - v.height; y < image.height - v.y; ++y) {
    for (int x = v.x; x < v.x + v.width; ++x) {
      const std::uint8_t* pixel = frame.pixel(x, y);
      if (!frame_covers(pixel, kBackground) && !exact.covered(x, y)) continue;
      const glm::dvec3 c = heat(pixel_error_lsb(pixel, exact.colour(x, y)) / scale);
      for (int k = 0; k < 3; ++k) image.pixel(x, y)[k] = std::uint8_t(std::lround(c[k] * 255));
    }
  }
}

// The heat map's scale, 0 to error_scale LSB: a bar along the top of a single picture, along the
// bottom of several (their titles are on top).
void draw_colour_bar(const ParamValues& p, int width, int height) {
  const int font = font_pixels(height), bar_height = std::max(4, font / 2);
  const int y = p.text("layout") == "single" ? height - text::ascent(font) - 4 : text::descent(font) + 2;
  const Viewport bar{width / 4, y, width / 2, bar_height};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 16; ++i) {
    const glm::dvec3 c = heat(i / 16.0);
    glColor3d(c.r, c.g, c.b);
    glVertex2d(bar.x + bar.width * i / 16.0, bar.y);
    glVertex2d(bar.x + bar.width * i / 16.0, bar.y + bar.height);
  }
  glEnd();
  const text::Style label{.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f, .align = text::Align::right};
  text::draw("0", bar.x - 3, bar.y, label);
  text::draw("≥ " + fixed(p.num("error_scale"), 0) + " LSB", bar.x + bar.width + 3, bar.y,
             {.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f});
}

}  // namespace

void draw_overlay(const ParamValues& p, const Panel& panel, const Mesh& mesh, SceneCache& cache) {
  const std::string& overlay = panel.overlay;
  if (overlay == "silhouette") return draw_exact_outline(cache.exact_frame(p, panel.viewport), panel.viewport);
  if (overlay == "none") return;
  glDepthFunc(GL_LEQUAL);
  glColor3f(0.85f, 0.85f, 0.85f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  draw_mesh(mesh);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  const auto vertex = [&](const Mesh& m, size_t corner) {
    const size_t v = m.indices.empty() ? corner : m.indices[corner];
    return glm::dvec3(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
  };
  const auto normal = [&](const Mesh& m, size_t corner) {
    const size_t v = m.indices.empty() ? corner : m.indices[corner];
    return glm::dvec3(m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]);
  };
  const bool first = p.text("provoking") == "first";
  if (overlay == "provoking") {
    glPointSize(std::max(4.0f, panel.viewport.height / 64.0f));
    glColor3f(1, 0.85f, 0.2f);
    glBegin(GL_POINTS);
    for (size_t t = 0; t < mesh.triangles(); ++t) {
      const glm::dvec3 a = vertex(mesh, 3 * t), b = vertex(mesh, 3 * t + 1), c = vertex(mesh, 3 * t + 2);
      const glm::dvec3 corner = first ? a : c, dot = corner + 0.25 * ((a + b + c) / 3.0 - corner);
      glVertex3d(dot.x, dot.y, dot.z);
    }
    glEnd();
    glPointSize(1);
  }
  if (overlay == "normals") {
    const double length = 0.25;
    glColor3f(1, 0.85f, 0.2f);
    glBegin(GL_LINES);
    const auto arrow = [&](const glm::dvec3& at, const glm::dvec3& n) {
      const glm::dvec3 tip = at + length * glm::normalize(n);
      glVertex3d(at.x, at.y, at.z);
      glVertex3d(tip.x, tip.y, tip.z);
    };
    for (size_t t = 0; t < mesh.triangles(); ++t) {
      const glm::dvec3 a = vertex(mesh, 3 * t), b = vertex(mesh, 3 * t + 1), c = vertex(mesh, 3 * t + 2);
      if (panel.method == "flat") {
        const glm::dvec3 corner = first ? a : c;
        arrow(corner + 0.25 * ((a + b + c) / 3.0 - corner), normal(mesh, 3 * t));
      } else if (panel.method == "gouraud") {
        for (int k = 0; k < 3; ++k) arrow(vertex(mesh, 3 * t + k), normal(mesh, 3 * t + k));
      } else {
        // Phong: at every pixel; drawn at a few points per triangle, the interpolated normal renormalised.
        for (const glm::dvec3 w : {glm::dvec3(1, 1, 1) / 3.0, glm::dvec3(4, 1, 1) / 6.0, glm::dvec3(1, 4, 1) / 6.0,
                                   glm::dvec3(1, 1, 4) / 6.0}) {
          arrow(w.x * a + w.y * b + w.z * c,
                w.x * normal(mesh, 3 * t) + w.y * normal(mesh, 3 * t + 1) + w.z * normal(mesh, 3 * t + 2));
        }
      }
    }
    glEnd();
  }
  glDepthFunc(GL_LESS);
}

std::vector<ExactError> put_reference_pictures(const ParamValues& p, const std::vector<Panel>& panels,
                                               const Image& frame, SceneCache& cache, Image& composed) {
  std::vector<ExactError> errors;
  const bool error_view = p.text("view") == "error";
  for (const Panel& panel : panels) {
    if (panel.method == "exact") {
      paste(rounded(cache.exact_frame(p, panel.viewport)), panel.viewport, composed);
    } else if (error_view) {
      const ExactFrame& exact = cache.exact_frame(p, panel.viewport);
      errors.push_back(exact_error(frame, exact, panel.viewport, kBackground));
      put_heat_map(frame, exact, panel.viewport, p.num("error_scale"), composed);
    }
  }
  return errors;
}

void draw_labels(const ParamValues& p, int width, int height, const std::vector<Panel>& panels,
                 const std::vector<ExactError>& errors, SceneCache& cache) {
  const std::string& layout = p.text("layout");
  const int font = font_pixels(height), band = text_band(height);
  const text::Style title{.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f, .align = text::Align::centre};
  const text::Style caption{.pixels = font, .r = 0.9f, .g = 0.9f, .b = 0.9f};
  const int baseline = text::descent(font) + 2;  // of a band's text
  const bool error_view = p.text("view") == "error";
  size_t error_index = 0;
  for (const Panel& panel : panels) {
    const Viewport& v = panel.viewport;
    std::string line = panel.title;
    if (error_view && panel.method != "exact") {
      const ExactError& e = errors[error_index++];
      if (layout == "single") {
        text::draw(std::string(kTitles[method_index(panel.method)]) + ": RMSE " + fixed(e.inside.rms_lsb, 1) +
                       " LSB, max " + fixed(e.inside.max_lsb, 0) + "; silhouette " + fixed(e.silhouette.rms_lsb, 0),
                   4, baseline, caption);
      } else {
        line += (line.empty() ? "" : ": ") + std::string("RMSE ") + fixed(e.inside.rms_lsb, 1);
      }
    }
    if (!line.empty()) text::draw(line, v.x + v.width / 2, v.y + v.height + baseline, title);
  }
  if (layout == "single" && !error_view) {
    const Panel& panel = panels.front();
    text::draw(std::string(kTitles[method_index(panel.method)]) + ", " +
                   std::to_string(cache.arrays(p, panel.method, panel.tessellation).triangles()) + " triangles",
               4, baseline, caption);
  }
  if (layout == "grid") {
    const int w = width / 3, h = (height - band) / 3;
    for (int column = 0; column < 3; ++column) {
      const int tessellation = p.integer("tessellation") << column;
      text::draw(std::to_string(cache.arrays(p, "gouraud", tessellation).triangles()) + " triangles",
                 column * w + w / 2, 3 * h + baseline, title);
    }
    for (int row = 0; row < 3; ++row) text::draw(kTitles[row], 3, (2 - row) * h + h - text::ascent(font) - 2, caption);
  }
  if (layout == "table") {
    const int w = width / 3;
    for (int row = 0; row < kTableRows; ++row) {
      const int heading = (2 * (kTableRows - row) - 1) * band, entries = heading - band;
      text::draw(kTable[row][0], width / 2, heading + baseline,
                 {.pixels = font, .r = 1, .g = 0.85f, .b = 0.3f, .align = text::Align::centre});
      for (int column = 0; column < 3; ++column) {
        text::draw(kTable[row][column + 1], column * w + w / 2, entries + baseline, title);
      }
    }
  }
  if (error_view) draw_colour_bar(p, width, height);
}

Metrics panel_metrics(const ParamValues& p, const Image& frame, const std::vector<Panel>& panels, SceneCache& cache) {
  const std::string& layout = p.text("layout");
  Metrics m;
  for (const Panel& panel : panels) {
    if (panel.method == "exact" || panel.overlay != "none") continue;
    const ExactError e = exact_error(frame, cache.exact_frame(p, panel.viewport), panel.viewport, kBackground);
    std::string prefix;
    if (layout == "grid") prefix = panel.method + "_" + std::to_string(panel.tessellation) + "_";
    if (layout == "methods" || layout == "table") prefix = panel.method + "_";
    const double triangles = double(cache.arrays(p, panel.method, panel.tessellation).triangles());
    m.insert(m.end(), {{prefix + "rmse_lsb", e.inside.rms_lsb},
                       {prefix + "max_error_lsb", e.inside.max_lsb},
                       {prefix + "silhouette_rmse_lsb", e.silhouette.rms_lsb},
                       {prefix + "inside_pixels", double(e.inside.pixels)},
                       {prefix + "silhouette_pixels", double(e.silhouette.pixels)},
                       {prefix + "triangles", triangles}});
  }
  return m;
}

// The rows: triangles and vertices (flat's three per triangle, the smooth methods' shared ones),
// the error inside the silhouette (rmse_lsb, inside_max_error_lsb) and on it (silhouette_rmse_lsb,
// silhouette_pixels). The fixed columns compare the whole picture, background included, with the
// exact one rounded to 8 bits.
void bench_methods(BenchRunner& runner, SceneCache& cache) {
  const std::vector<ParamSpec> specs = scene_params();  // params refers to them
  Settings defaults;                                    // every parameter at its default, whatever the variant
  for (const ParamSpec& spec : specs) defaults.emplace_back(spec.name, spec.default_value);
  const auto settings = [&](const std::string& method, int tessellation) {
    Settings s = defaults;
    s.insert(s.end(), {{"method", method}, {"tessellation", std::to_string(tessellation)}});
    return s;
  };
  std::map<std::pair<std::string, int>, BenchSample> fastest;
  for (int round = 0; round < kBenchRounds; ++round) {
    for (int tessellation : kBenchTessellations) {
      for (const std::string& method : kMethods) {
        BenchSample sample = runner.measure(settings(method, tessellation));
        auto [it, first] = fastest.try_emplace({method, tessellation}, sample);
        if (!first && sample.ms_per_frame < it->second.ms_per_frame) it->second.ms_per_frame = sample.ms_per_frame;
      }
    }
  }
  ParamValues params(specs);
  std::optional<ExactFrame> exact;
  Image exact_image;
  for (const std::string& method : kMethods) {  // rows grouped by method: one line each in the plot
    for (int tessellation : kBenchTessellations) {
      const BenchSample& sample = fastest.at({method, tessellation});
      for (const auto& [name, value] : settings(method, tessellation)) params.set(name, value);
      const Panel panel = layout_panels(params, sample.image.width, sample.image.height).front();
      if (!exact) {  // the same for every method and tessellation
        exact.emplace(sample.image.width, sample.image.height, glm::dvec3(0));
        exact->render(cache.surface(params), projection_matrix(panel.viewport), model_matrix(params),
                      lighting_state(params, 0), panel.viewport);
        exact_image = rounded(*exact);
      }
      const ExactError e = exact_error(sample.image, *exact, panel.viewport, kBackground);
      Image reference = sample.image;  // the caption below the picture as drawn
      paste(exact_image, panel.viewport, reference);
      const Mesh& mesh = cache.arrays(params, method, tessellation);
      runner.row(method, std::to_string(tessellation), sample, reference,
                 {{"tessellation", tessellation},
                  {"triangles", double(mesh.triangles())},
                  {"vertices", double(mesh.positions.size() / 3)},  // GL lights each once per frame
                  {"rmse_lsb", e.inside.rms_lsb},
                  {"inside_max_error_lsb", e.inside.max_lsb},
                  {"silhouette_rmse_lsb", e.silhouette.rms_lsb},
                  {"silhouette_pixels", double(e.silhouette.pixels)}});
    }
  }
}

}  // namespace cglab::shading
