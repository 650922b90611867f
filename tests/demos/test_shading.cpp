// shading on real GL pixels, against the lecture's description of each method. A CPU rasteriser
// finds, for every pixel centre, the front triangle of the mesh that covers it and the pixel's
// barycentric weights in it (glOrtho: screen-space weights are the surface's). Then
//  - flat: every pixel of a triangle has one colour, the reference lit at the provoking vertex
//    (the last, or the first with glProvokingVertex) with the face normal;
//  - Gouraud: the weighted mean of the reference lit at the three vertices with their normals;
//  - Phong: the reference lit at the pixel with the interpolated, renormalised normal;
// each within 2 LSB, and a wrong vertex, normal or method fails the same check. The exact
// reference agrees with fine meshes; the lecture's weaknesses of Gouraud shading are measured.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/normals.h"
#include "lighting/gl_state.h"
#include "support/demo_harness.h"
#undef CGLAB_DEMO
#define CGLAB_DEMO(DemoClass) using ShadingDemo = DemoClass;
#include "shading.cpp"

namespace {

using cglab::testing::DemoHarness;
constexpr int kSize = 192;

struct Coverage {
  int triangle = -1;         // front-most triangle whose interior holds the pixel centre
  glm::dvec3 weights{0};     // barycentric, for corners 0, 1, 2
  double edge_distance = 0;  // pixels from the centre to the triangle's nearest edge
};

// The mesh as the demo draws it, rasterised on the CPU with the demo's own matrices.
struct Raster {
  std::vector<glm::dvec3> eye_positions;  // per corner (3 per triangle)
  std::vector<glm::dvec3> eye_normals;    // per corner, GL's normal transformation, unit
  std::vector<Coverage> pixels;           // top row first
};

glm::dvec3 corner_vector(const std::vector<GLfloat>& values, const cglab::Mesh& mesh, size_t corner) {
  const size_t v = mesh.indices.empty() ? corner : mesh.indices[corner];
  return {values[3 * v], values[3 * v + 1], values[3 * v + 2]};
}

Raster rasterise(const cglab::Mesh& mesh, const glm::dmat4& modelview, const glm::dmat4& projection,
                 const cglab::Viewport& viewport) {
  Raster r;
  r.pixels.resize(size_t(kSize) * kSize);
  std::vector<double> depth(r.pixels.size(), -INFINITY);  // eye z: larger is nearer
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(modelview)));
  for (size_t t = 0; t < mesh.triangles(); ++t) {
    glm::dvec2 window[3];
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 eye(modelview * glm::dvec4(corner_vector(mesh.positions, mesh, 3 * t + k), 1));
      r.eye_positions.push_back(eye);
      r.eye_normals.push_back(glm::normalize(normal_matrix * corner_vector(mesh.normals, mesh, 3 * t + k)));
      const glm::dvec4 clip = projection * glm::dvec4(eye, 1);
      window[k] = glm::dvec2(viewport.x, viewport.y) +
                  (glm::dvec2(clip) / clip.w + 1.0) / 2.0 * glm::dvec2(viewport.width, viewport.height);
    }
    const auto cross = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
      return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    };
    const double area = cross(window[0], window[1], window[2]);
    if (area <= 0) continue;  // back face (culled by the depth of the front ones anyway) or no area
    const int x0 = std::max(0, int(std::floor(std::min({window[0].x, window[1].x, window[2].x}))));
    const int x1 = std::min(kSize - 1, int(std::ceil(std::max({window[0].x, window[1].x, window[2].x}))));
    const int y0 = std::max(0, int(std::floor(std::min({window[0].y, window[1].y, window[2].y}))));
    const int y1 = std::min(kSize - 1, int(std::ceil(std::max({window[0].y, window[1].y, window[2].y}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 c(x + 0.5, y + 0.5);
        const glm::dvec3 w(cross(window[1], window[2], c) / area, cross(window[2], window[0], c) / area,
                           cross(window[0], window[1], c) / area);
        if (w.x < 0 || w.y < 0 || w.z < 0) continue;
        const double z =
            w.x * r.eye_positions[3 * t].z + w.y * r.eye_positions[3 * t + 1].z + w.z * r.eye_positions[3 * t + 2].z;
        const size_t i = size_t(kSize - 1 - y) * kSize + x;
        if (z <= depth[i]) continue;
        depth[i] = z;
        double edge = INFINITY;
        for (int k = 0; k < 3; ++k) {
          const glm::dvec2 a = window[k], b = window[(k + 1) % 3];
          edge = std::min(edge, std::abs(cross(a, b, c)) / glm::length(b - a));
        }
        r.pixels[i] = {int(t), w, edge};
      }
    }
  }
  return r;
}

glm::dvec3 lit(const cglab::lighting::LightingState& state, const glm::dvec3& position, const glm::dvec3& normal) {
  return glm::dvec3(cglab::lighting::evaluate(state, {position, normal, true})) * 255.0;
}

// What each method's description predicts for a pixel.
using Prediction = std::function<glm::dvec3(const Raster&, const Coverage&)>;

Prediction flat_at(const cglab::lighting::LightingState& state, int provoking_corner) {
  return [=](const Raster& r, const Coverage& c) {
    return lit(state, r.eye_positions[3 * c.triangle + provoking_corner], r.eye_normals[3 * c.triangle]);
  };
}

Prediction gouraud(const cglab::lighting::LightingState& state) {
  return [=](const Raster& r, const Coverage& c) {
    glm::dvec3 colour(0);
    for (int k = 0; k < 3; ++k) {
      colour += c.weights[k] * lit(state, r.eye_positions[3 * c.triangle + k], r.eye_normals[3 * c.triangle + k]);
    }
    return colour;
  };
}

Prediction phong(const cglab::lighting::LightingState& state) {
  return [=](const Raster& r, const Coverage& c) {
    glm::dvec3 position(0), normal(0);
    for (int k = 0; k < 3; ++k) {
      position += c.weights[k] * r.eye_positions[3 * c.triangle + k];
      normal += c.weights[k] * r.eye_normals[3 * c.triangle + k];
    }
    return lit(state, position, glm::normalize(normal));
  };
}

struct Check {
  long pixels = 0;   // compared
  long off = 0;      // more than 2 LSB from the prediction
  double worst = 0;  // LSB
};

// Pixels at least `margin` pixels inside their triangle against the prediction.
Check compare(const cglab::Image& image, const Raster& r, const Prediction& predict, double margin) {
  Check check;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const Coverage& c = r.pixels[size_t(y) * kSize + x];
      if (c.triangle < 0 || c.edge_distance < margin) continue;
      const glm::dvec3 expected = predict(r, c);
      double difference = 0;
      for (int k = 0; k < 3; ++k) difference = std::max(difference, std::abs(image.pixel(x, y)[k] - expected[k]));
      ++check.pixels;
      check.off += difference > 2;
      check.worst = std::max(check.worst, difference);
    }
  }
  return check;
}

struct Rendered {
  cglab::Image image;
  Raster raster;
  cglab::lighting::LightingState state;
};

Rendered render(const std::string& variant, const cglab::Settings& settings = {}) {
  DemoHarness h(std::make_unique<ShadingDemo>(), variant, settings, kSize, kSize);
  Rendered out{h.draw(), {}, shading::lighting_state(h.params(), 0)};
  const ParamValues& p = h.params();
  const cglab::IndexedMesh mesh = cglab::make_surface(p.text("surface"))->tessellate(p.integer("tessellation"));
  const cglab::Mesh arrays =
      p.text("method") == "flat" ? cglab::flat_mesh(mesh) : cglab::smooth_mesh(mesh, p.num("crease"));
  const cglab::Viewport viewport = shading::layout_panels(p, kSize, kSize).front().viewport;
  out.raster = rasterise(arrays, shading::model_matrix(p), shading::projection_matrix(viewport), viewport);
  return out;
}

TEST(Shading, TheReferenceUsesTheMatricesAndLightsGLHolds) {
  for (const char* variant : {"gouraud", "spot_ragged", "torus", "saddle"}) {
    DemoHarness h(std::make_unique<ShadingDemo>(), variant, {{"layout", "single"}, {"light_angle", "30"}}, kSize,
                  kSize);
    double modelview[16], projection[16];
    cglab::lighting::LightingState gl;
    h.draw(2.5, [&] {  // the state draw() set, before the frame runner restores it
      glGetDoublev(GL_MODELVIEW_MATRIX, modelview);
      glGetDoublev(GL_PROJECTION_MATRIX, projection);
      gl = cglab::lighting::read_lighting_state();
    });
    const glm::dmat4 m = shading::model_matrix(h.params()),
                     pr = shading::projection_matrix(shading::layout_panels(h.params(), kSize, kSize).front().viewport);
    for (int i = 0; i < 16; ++i) {
      EXPECT_NEAR(modelview[i], (&m[0][0])[i], 1e-6) << variant;
      EXPECT_NEAR(projection[i], (&pr[0][0])[i], 1e-6) << variant;
    }
    const auto ours = shading::lighting_state(h.params(), 2.5);
    EXPECT_NEAR(glm::length(gl.lights[0].position - ours.lights[0].position), 0, 1e-5) << variant;
    EXPECT_NEAR(
        glm::length(glm::normalize(gl.lights[0].spot_direction) - glm::normalize(ours.lights[0].spot_direction)), 0,
        1e-6)
        << variant;
    EXPECT_EQ(gl.lights[0].spot_cutoff, ours.lights[0].spot_cutoff) << variant;
    EXPECT_EQ(gl.lights[0].spot_exponent, ours.lights[0].spot_exponent) << variant;
    EXPECT_NEAR(glm::length(gl.front.diffuse - ours.front.diffuse), 0, 1e-7) << variant;
    EXPECT_NEAR(glm::length(gl.front.specular - ours.front.specular), 0, 1e-7) << variant;
    EXPECT_NEAR(glm::length(gl.front.ambient - ours.front.ambient), 0, 1e-7) << variant;
    EXPECT_EQ(gl.front.shininess, ours.front.shininess) << variant;
    EXPECT_NEAR(glm::length(gl.model.ambient - ours.model.ambient), 0, 1e-7) << variant;
    for (int i = 1; i < 8; ++i) EXPECT_FALSE(gl.lights[i].enabled);
  }
}

TEST(Shading, FlatFillsEachTriangleWithTheProvokingVertexColour) {
  for (const auto& [provoking, corner] : {std::pair{"last", 2}, {"first", 0}}) {
    const Rendered r = render("provoking_last", {{"overlay", "none"}, {"provoking", provoking}});
    const Check right = compare(r.image, r.raster, flat_at(r.state, corner), 1);
    ASSERT_GT(right.pixels, 5000);
    EXPECT_EQ(right.off, 0) << provoking << ": worst " << right.worst << " LSB";
    // The other vertex of the same triangles: the light is close, so it has another colour.
    const Check wrong = compare(r.image, r.raster, flat_at(r.state, 2 - corner), 1);
    EXPECT_GT(wrong.off, right.pixels / 4) << provoking << ": the check tells the vertices apart";
  }
}

TEST(Shading, FlatTrianglesHaveOneColourEach) {
  const Rendered r = render("flat");
  std::map<int, std::array<std::uint8_t, 3>> colour;
  long pixels = 0, differing = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const Coverage& c = r.raster.pixels[size_t(y) * kSize + x];
      if (c.triangle < 0 || c.edge_distance < 1) continue;
      const std::uint8_t* p = r.image.pixel(x, y);
      const auto [it, first] = colour.try_emplace(c.triangle, std::array<std::uint8_t, 3>{p[0], p[1], p[2]});
      ++pixels;
      differing += !first && it->second != std::array<std::uint8_t, 3>{p[0], p[1], p[2]};
    }
  }
  EXPECT_GT(colour.size(), 80u);
  EXPECT_GT(pixels, 8000);
  EXPECT_EQ(differing, 0);
}

using PredictionOf = Prediction (*)(const cglab::lighting::LightingState&);

// Every pixel of the variant's mesh within 2 LSB of `method`'s prediction, and far more than a few
// off the `other` method's: the check tells the methods apart.
void expect_method(const char* variant, PredictionOf method, PredictionOf other, long min_pixels) {
  const Rendered r = render(variant);
  const Check check = compare(r.image, r.raster, method(r.state), 0.5);
  ASSERT_GT(check.pixels, min_pixels) << variant;
  EXPECT_EQ(check.off, 0) << variant << ": worst " << check.worst << " LSB";
  const Check as_other = compare(r.image, r.raster, other(r.state), 0.5);
  EXPECT_GT(as_other.off, check.pixels / 50) << variant;
}

TEST(Shading, GouraudInterpolatesTheVertexColours) {
  for (const char* variant : {"gouraud", "gouraud_coarse", "torus", "cube_no_crease"}) {
    expect_method(variant, gouraud, phong, 5000);
  }
}

TEST(Shading, PhongLightsEveryPixelWithTheRenormalisedNormal) {
  for (const char* variant : {"phong", "phong_coarse", "saddle"}) expect_method(variant, phong, gouraud, 3000);
}

TEST(Shading, FineMeshesApproachTheExactPicture) {
  for (const char* surface : {"sphere", "torus", "saddle"}) {
    DemoHarness h(std::make_unique<ShadingDemo>(), "phong", {{"surface", surface}, {"tessellation", "256"}}, kSize,
                  kSize);
    h.draw();
    EXPECT_LT(h.metric("rmse_lsb"), 0.6) << surface << ": 8-bit rounding alone is 0.29";
    EXPECT_LT(h.metric("max_error_lsb"), 8) << surface;
    EXPECT_GT(h.metric("inside_pixels"), 5000) << surface;
  }
  // The metrics fall with the tessellation for every method.
  for (const char* method : {"flat", "gouraud", "phong"}) {
    double previous = INFINITY;
    for (const char* tessellation : {"8", "32", "128"}) {
      DemoHarness h(std::make_unique<ShadingDemo>(), "gouraud", {{"method", method}, {"tessellation", tessellation}},
                    kSize, kSize);
      h.draw();
      EXPECT_LT(h.metric("rmse_lsb"), previous) << method << " " << tessellation;
      previous = h.metric("rmse_lsb");
    }
  }
}

TEST(Shading, TheCreaseAngleKeepsTheCubesEdges) {
  DemoHarness sharp(std::make_unique<ShadingDemo>(), "cube_crease", {}, kSize, kSize);
  sharp.draw();
  EXPECT_LT(sharp.metric("rmse_lsb"), 1) << "face normals are the exact normals of a cube";
  DemoHarness dented(std::make_unique<ShadingDemo>(), "cube_no_crease", {}, kSize, kSize);
  dented.draw();
  EXPECT_GT(dented.metric("rmse_lsb"), 10) << "normals averaged over the edges";
}

// The highlight's peak in a panel: its largest red value. The material's red is 0.25, so without
// the white specular term red stays below 0.25 (0.1 + 1) = 70 LSB.
int highlight_peak(const cglab::Image& image, const DemoHarness& h, int panel) {
  const cglab::Viewport v = shading::layout_panels(h.params(), image.width, image.height)[panel].viewport;
  int peak = 0;
  for (int y = image.height - v.y - v.height; y < image.height - v.y; ++y) {
    for (int x = v.x; x < v.x + v.width; ++x) peak = std::max(peak, int(image.pixel(x, y)[0]));
  }
  return peak;
}

TEST(Shading, GouraudMissesAHighlightBetweenVertices) {
  DemoHarness h(std::make_unique<ShadingDemo>(), "highlight_missed", {}, 256, 256);
  const cglab::Image image = h.draw();
  const int gouraud = highlight_peak(image, h, 1), phong = highlight_peak(image, h, 2),
            exact = highlight_peak(image, h, 3);
  EXPECT_GT(phong, gouraud + 60) << "Gouraud " << gouraud << ", Phong " << phong;
  EXPECT_NEAR(phong, exact, 8);
}

TEST(Shading, GouraudsHighlightFlickersAsTheLightMoves) {
  DemoHarness h(std::make_unique<ShadingDemo>(), "flicker_on_vertex", {}, 256, 256);
  int low[2] = {255, 255}, high[2] = {0, 0};
  for (double time = 0; time <= 6; time += 0.5) {  // 45 degrees of orbit: the highlight moves one vertex on
    const cglab::Image image = h.draw(time);
    for (int i = 0; i < 2; ++i) {
      const int peak = highlight_peak(image, h, i + 1);
      low[i] = std::min(low[i], peak);
      high[i] = std::max(high[i], peak);
    }
  }
  EXPECT_GT(high[0] - low[0], 60) << "Gouraud's peak swings";
  EXPECT_LT(high[1] - low[1], 12) << "Phong's stays";
  // The two still frames of the animation (one context at a time: the harness draws in the newest).
  const cglab::Image on_vertex = h.draw(0);
  DemoHarness between(std::make_unique<ShadingDemo>(), "flicker_between", {}, 256, 256);
  const cglab::Image off_vertex = between.draw(0);
  EXPECT_GT(highlight_peak(on_vertex, h, 1), highlight_peak(off_vertex, between, 1) + 60);
  EXPECT_NEAR(highlight_peak(on_vertex, h, 2), highlight_peak(off_vertex, between, 2), 12);
}

// Pixels of a panel more than 40 LSB from the exact panel's pixel at the same place.
long far_from_exact(const cglab::Image& image, const DemoHarness& h, int panel) {
  const auto panels = shading::layout_panels(h.params(), image.width, image.height);
  const cglab::Viewport v = panels[panel].viewport, exact = panels[3].viewport;
  long count = 0;
  for (int row = 0; row < v.height; ++row) {
    for (int column = 0; column < v.width; ++column) {
      const std::uint8_t* a = image.pixel(v.x + column, image.height - 1 - (v.y + row));
      const std::uint8_t* b = image.pixel(exact.x + column, image.height - 1 - (exact.y + row));
      int difference = 0;
      for (int k = 0; k < 3; ++k) difference = std::max(difference, std::abs(a[k] - b[k]));
      count += difference > 40;
    }
  }
  return count;
}

TEST(Shading, GouraudFraysTheSpotlightsEdge) {
  DemoHarness h(std::make_unique<ShadingDemo>(), "spot_ragged", {}, 256, 256);
  const cglab::Image image = h.draw();
  const long gouraud = far_from_exact(image, h, 1), phong = far_from_exact(image, h, 2);
  EXPECT_GT(gouraud, 200) << "the cone's edge follows the mesh";
  EXPECT_GT(gouraud, 5 * phong) << "Phong misses the edge by a pixel at most: " << phong;
}

TEST(Shading, TheSilhouetteIsTheMeshsForEveryMethod) {
  DemoHarness h(std::make_unique<ShadingDemo>(), "silhouette", {{"overlay", "none"}}, 256, 256);
  h.draw();
  const double pixels = h.metric("flat_silhouette_pixels");
  EXPECT_GT(pixels, 300) << "the 8-cell outline against the circle";
  EXPECT_EQ(h.metric("gouraud_silhouette_pixels"), pixels);
  EXPECT_EQ(h.metric("phong_silhouette_pixels"), pixels);
  DemoHarness fine(std::make_unique<ShadingDemo>(), "silhouette", {{"overlay", "none"}, {"tessellation", "64"}}, 256,
                   256);
  fine.draw();
  EXPECT_LT(fine.metric("phong_silhouette_pixels"), pixels / 8) << "a finer mesh, a rounder outline";
}

// A BenchRunner that renders through the harness: the settings of the coarse tessellations for
// real, the rest (up to 261120 triangles) as a blank frame, with a made-up time that falls from
// round to round.
class HarnessBenchRunner final : public cglab::BenchRunner {
 public:
  struct Row {
    std::string knob, value;
    double ms_per_frame;
    cglab::Metrics extra;
  };

  cglab::BenchSample measure(const cglab::Settings& settings, const cglab::FramebufferNeeds*) override {
    std::map<std::string, std::string> s;  // a later setting of a name wins, as in apply()
    for (const auto& [name, value] : settings) s[name] = value;
    const int round = measured_[s.at("method") + "/" + s.at("tessellation")]++;
    const double ms = 10.0 - round;
    if (std::stoi(s.at("tessellation")) > kRendered) {
      return {ms, cglab::Image{kSize, kSize, std::vector<std::uint8_t>(3 * kSize * kSize)}, {}};
    }
    DemoHarness h(std::make_unique<ShadingDemo>(), "flat_fine", settings, kSize,
                  kSize);  // a variant the bench overrides
    return {ms, h.draw(), {}};
  }
  bool backend_offers(const cglab::FramebufferNeeds&) override { return true; }
  void row(const std::string& knob, const std::string& value, const cglab::BenchSample& sample, const cglab::Image&,
           const cglab::Metrics& extra) override {
    rows.push_back({knob, value, sample.ms_per_frame, extra});
  }

  static constexpr int kRendered = 16;
  std::vector<Row> rows;
  std::map<std::string, int> measured_;
};

double column(const cglab::Metrics& extra, const std::string& name) {
  for (const auto& [key, value] : extra) {
    if (key == name) return value;
  }
  throw cglab::RuntimeError("no column " + name);
}

TEST(Shading, TheBenchMeasuresEverySettingInEveryRoundAndReportsTheMetricsOfItsFrame) {
  HarnessBenchRunner runner;
  ShadingDemo().bench(runner);
  const size_t tessellations = std::size(shading::kBenchTessellations);
  ASSERT_EQ(runner.rows.size(), shading::kMethods.size() * tessellations);
  for (const auto& [setting, rounds] : runner.measured_) EXPECT_EQ(rounds, shading::kBenchRounds) << setting;
  for (size_t i = 0; i < runner.rows.size(); ++i) {
    const HarnessBenchRunner::Row& row = runner.rows[i];
    const std::string& method = shading::kMethods[i / tessellations];
    const int tessellation = shading::kBenchTessellations[i % tessellations];
    ASSERT_EQ(row.knob, method) << "rows grouped by method";
    ASSERT_EQ(row.value, std::to_string(tessellation));
    EXPECT_EQ(row.ms_per_frame, 10.0 - (shading::kBenchRounds - 1)) << "the fastest round";
    const double triangles = column(row.extra, "triangles"), vertices = column(row.extra, "vertices");
    if (method == "flat") {
      EXPECT_EQ(vertices, 3 * triangles) << "a face normal per triangle: no vertex is shared";
    } else if (tessellation >= 12) {  // coarser: faces more than the 60-degree crease apart split vertices
      EXPECT_LT(vertices, triangles) << "a closed mesh shares each vertex among about six triangles";
    }
    if (tessellation > HarnessBenchRunner::kRendered) continue;
    // The default scene in one picture: what the single variant of this method shows, measured
    // by the demo's own metrics.
    DemoHarness h(std::make_unique<ShadingDemo>(), method,
                  {{"method", method}, {"tessellation", std::to_string(tessellation)}}, kSize, kSize);
    h.draw();
    for (const auto& [bench_column, metric] : {std::pair{"rmse_lsb", "rmse_lsb"},
                                               {"inside_max_error_lsb", "max_error_lsb"},
                                               {"silhouette_rmse_lsb", "silhouette_rmse_lsb"},
                                               {"silhouette_pixels", "silhouette_pixels"},
                                               {"triangles", "triangles"}}) {
      EXPECT_NEAR(column(row.extra, bench_column), h.metric(metric), 1e-9) << method << " " << tessellation;
    }
  }
  // The sweep's coarse end: Phong's error below Gouraud's below flat's.
  const auto rmse = [&](int method, int step) {
    return column(runner.rows[method * tessellations + step].extra, "rmse_lsb");
  };
  for (size_t step = 2; shading::kBenchTessellations[step] <= HarnessBenchRunner::kRendered; ++step) {
    EXPECT_LT(rmse(2, step), rmse(1, step)) << shading::kBenchTessellations[step];
    EXPECT_LT(rmse(1, step), rmse(0, step)) << shading::kBenchTessellations[step];
  }
}

TEST(Shading, BadValuesAreUsageErrors) {
  EXPECT_THROW(DemoHarness(std::make_unique<ShadingDemo>(), "comparison", {{"tessellation", "200"}}, 64, 64),
               cglab::UsageError);
  EXPECT_THROW(DemoHarness(std::make_unique<ShadingDemo>(), "gouraud",
                           {{"light", "directional"}, {"light_x", "0"}, {"light_y", "0"}, {"light_z", "0"}}, 64, 64),
               cglab::UsageError);
  EXPECT_THROW(DemoHarness(std::make_unique<ShadingDemo>(), "gouraud", {{"tessellation", "2"}}, 64, 64),
               cglab::UsageError);
}

}  // namespace
