// accum_aa — lecture 6.4 "Accumulation Buffer", the example "Szenen-Anti-Aliasing per
// Accumulation Buffer": reduce the staircase effect by a higher sampling rate. The slide's steps:
//
//   1. glClearAccum(...); glClear(GL_ACCUM_BUFFER_BIT)   reset the accumulation buffer
//   2. n images, each with the camera moved by a fraction of a pixel (the Red Book's jitter
//      tables, accum/jitter.h), each added with glAccum(GL_ACCUM, 1.0/n)
//   3. glAccum(GL_RETURN, 1.0)                           copy the sum into the colour buffer
//
// The slide speaks of 2^n images; any table size works (2, 3, 4, 8, 15, 24, 66, or a square k·k
// as a regular grid). The camera moves as in the Red Book's accpersp.c (accum/jitter_view.h): the
// frustum shifts so that the whole picture moves by (dx, dy) pixels. The clear value is 0: every
// image brings its own background. One pass is the picture without anti-aliasing and asks for no
// accumulation buffer. The inset magnifies a corner of the card six times (glCopyPixels with
// glPixelZoom), where the staircase of one image turns into steps of coverage.
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "accum/jitter.h"
#include "accum/jitter_view.h"
#include "accum/scene_kit.h"
#include "app/demo.h"
#include "toolkit/shapes.h"
#include "toolkit/view.h"

namespace {

constexpr double kFovY = 40, kNear = 1, kFar = 60;
constexpr double kCardZ = -7, kCardX = -1.25, kCardY = 0.45, kCardHalf = 0.6, kCardTilt = 25;  // degrees
constexpr int kReferencePasses = 1024;                                                         // a 32 x 32 grid
constexpr int kZoom = 6;
constexpr double kPoleWidth = 0.012;

// The unjittered camera: looking slightly down at the floor.
void use_camera(int width, int height, const cglab::accum::Jitter& jitter) {
  cglab::accum::jittered_perspective(kFovY, kNear, kFar, width, height, jitter);
  glRotated(6, 1, 0, 0);
}

// Window coordinates (pixels, y up) of a scene point seen by the unjittered camera.
glm::dvec2 window_of(const glm::dvec3& point, int width, int height) {
  use_camera(width, height, {});
  glm::dmat4 projection, modelview;
  glGetDoublev(GL_PROJECTION_MATRIX, &projection[0][0]);
  glGetDoublev(GL_MODELVIEW_MATRIX, &modelview[0][0]);
  const glm::dvec4 clip = projection * modelview * glm::dvec4(point, 1);
  return {(clip.x / clip.w + 1) / 2 * width, (clip.y / clip.w + 1) / 2 * height};
}

// The card's corners in the scene, counter-clockwise from the lower left before the tilt.
std::vector<glm::dvec3> card_corners() {
  std::vector<glm::dvec3> corners;
  const double a = kCardTilt * std::numbers::pi / 180;
  for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double x = u * kCardHalf, y = v * kCardHalf;
    corners.push_back({kCardX + x * std::cos(a) - y * std::sin(a), kCardY + x * std::sin(a) + y * std::cos(a), kCardZ});
  }
  return corners;
}

// The inset: the source square around the card's left corner, and where it is shown (top right).
struct Inset {
  int source_x, source_y, size;  // window pixels of the magnified square
  int x, y;                      // its bottom-left corner on screen
};
Inset inset_for(int width, int height) {
  const int size = std::max(4, width / 16);
  const glm::dvec2 corner = window_of(card_corners()[0], width, height);
  return {int(corner.x) - size / 2, int(corner.y) - size / 2, size, width - size * kZoom - width / 40,
          height - size * kZoom - height / 40};
}

// The scene: a checkerboard floor, a tilted card, a star and thin poles, unlit. The checkerboard
// ends at 20 units, where its tiles are still two pixels deep at 256x256; beyond, the ground is
// plain (finer tiles would alias at any pass count, and no reference could converge).
void draw_scene() {
  cglab::accum::draw_checker_floor(-1.5, -14, 14, 2, 20);
  glBegin(GL_QUADS);
  glColor3f(0.3f, 0.3f, 0.28f);
  glVertex3d(-40, -1.5, -20);
  glVertex3d(-40, -1.5, -kFar);
  glVertex3d(40, -1.5, -kFar);
  glVertex3d(40, -1.5, -20);
  glEnd();
  glPushMatrix();
  glTranslated(kCardX, kCardY, kCardZ);
  glRotated(kCardTilt, 0, 0, 1);
  glColor3f(1.0f, 0.55f, 0.1f);
  cglab::shapes::rect(-kCardHalf, -kCardHalf, kCardHalf, kCardHalf);
  glPopMatrix();
  glPushMatrix();
  glTranslated(0.2, -0.55, -6.5);
  glColor3f(0.45f, 0.75f, 1.0f);
  cglab::shapes::star(0.4f);
  glPopMatrix();
  // Thin poles, leaning: quads 0.012 wide, about 1.4 pixels near and half a pixel far at 256x256,
  // so that one image breaks them up into dashes. Polygons, not GL_LINES: which pixels a line
  // covers may differ by one between implementations, a polygon's only where an edge meets a pixel
  // centre.
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  for (int i = 0; i < 6; ++i) {
    const glm::dvec3 foot(0.5 + 0.3 * i, -1.5, -3 - 1.2 * i), top = foot + glm::dvec3(0.3, 1.6, 0);
    const glm::dvec3 across = kPoleWidth / 2 * glm::normalize(glm::dvec3(top.y - foot.y, foot.x - top.x, 0));
    for (const glm::dvec3& corner : {foot - across, foot + across, top + across, top - across}) {
      glVertex3d(corner.x, corner.y, corner.z);
    }
  }
  glEnd();
}

class AccumAA final : public cglab::accum::AccumScene {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "accum_aa",
            .section = "6.4 Accumulation Buffer: Szenen-Anti-Aliasing",
            .summary = "n images with the camera moved by sub-pixel offsets, averaged with glAccum(GL_ACCUM, 1/n)",
            .variants = {{"ohne_anti_aliasing",
                          "\"Ohne Anti-Aliasing\": one image, every edge a staircase",
                          {{"passes", "1"}}},
                         {"anti_aliasing_mittels_accumulation_buffer",
                          "\"Anti-Aliasing mittels Accumulation Buffer\": 8 = 2^3 images (the Red Book's j8), "
                          "glAccum(GL_ACCUM, 1/8) each, then glAccum(GL_RETURN, 1)",
                          {}},
                         {"passes_2", "2 images (j2): one intermediate grey level per edge", {{"passes", "2"}}},
                         {"passes_4", "4 images (j4)", {{"passes", "4"}}},
                         {"passes_16", "16 = 2^4 images on a 4x4 grid", {{"passes", "16"}}},
                         {"passes_66", "66 images (j66, the Red Book's largest table)", {{"passes", "66"}}}},
            .params = {ParamSpec::integral("passes", 8, 1, 1024,
                                           "images accumulated: 1, 2, 3, 4, 8, 15, 24, 66 (Red Book tables) or a "
                                           "square k*k (grid)"),
                       ParamSpec::number("jitter", 1, 0, 4, "scale of the sub-pixel offsets (1: the tables' pixel)"),
                       ParamSpec::toggle("labels", true,
                                         "the caption and the inset that magnifies the card's corner 6x (glCopyPixels, "
                                         "glPixelZoom); off: the bare picture"),
                       cglab::accum::path_param()}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n{.depth_bits = 24};
    cglab::accum::add_needs(n, p, p.integer("passes") > 1);
    return n;
  }

  void validate(const cglab::ParamValues& p) const override { cglab::accum::check_jitter_offsets(p.integer("passes")); }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const int n = p.integer("passes");
    const double spread = p.num("jitter");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.08f, 0.10f, 0.18f, 1);  // the sky
    if (n == 1) {
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      draw_view(f, {});
    } else {
      accum_.use(f);
      glClearAccum(0, 0, 0, 0);  // 1. reset
      glClear(GL_ACCUM_BUFFER_BIT);
      for (const cglab::accum::JitterPoint& j : cglab::accum::jitter_offsets(n)) {  // 2. n moved images
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw_view(f, {.pixel_dx = spread * j.x, .pixel_dy = spread * j.y});
        glAccum(GL_ACCUM, 1.0f / float(n));
      }
      glAccum(GL_RETURN, 1.0f);  // 3. the sum into the colour buffer
    }
    glDisable(GL_DEPTH_TEST);
    passes_rendered_ = n;
    if (p.on("labels")) {
      draw_inset(f);
      draw_caption(f, n);
    }
  }

  // Error against 1024 passes (a 32x32 grid, emulated: exact sums) as a function of the pass count,
  // for the Red Book's tables and for grids, on each path; labels off, so the error is the scene's.
  void bench(cglab::BenchRunner& runner) override {
    cglab::accum::bench_passes(runner, {.depth_bits = 24, .accum_bits = 16},
                               {.reference_passes = kReferencePasses, .settings = {{"labels", "off"}}});
  }

 private:
  static void draw_view(const cglab::Frame& f, const cglab::accum::Jitter& jitter) {
    use_camera(f.width, f.height, jitter);
    draw_scene();
  }

  static void draw_inset(const cglab::Frame& f) {
    const Inset in = inset_for(f.width, f.height);
    glWindowPos2i(in.x, in.y);
    glPixelZoom(kZoom, kZoom);
    glCopyPixels(in.source_x, in.source_y, in.size, in.size, GL_COLOR);
    glPixelZoom(1, 1);
    cglab::use_pixel_ortho(f.width, f.height);
    glColor3f(1, 1, 0.3f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    cglab::shapes::rect(in.source_x - 0.5, in.source_y - 0.5, in.source_x + in.size + 0.5, in.source_y + in.size + 0.5);
    cglab::shapes::rect(in.x - 0.5, in.y - 0.5, in.x + in.size * kZoom + 0.5, in.y + in.size * kZoom + 0.5);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  static void draw_caption(const cglab::Frame& f, int n) {
    if (n == 1) return cglab::accum::draw_caption(f, "Ohne Anti-Aliasing (1 Bild)", "one image, no glAccum");
    cglab::accum::draw_caption(
        f, "Anti-Aliasing mittels Accumulation Buffer: " + std::to_string(n) + " Bilder",
        "glAccum(GL_ACCUM, 1/" + std::to_string(n) + ") per image, then glAccum(GL_RETURN, 1.0)");
  }
};

}  // namespace

CGLAB_DEMO(AccumAA)
