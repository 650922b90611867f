// stencil_ops — lecture 6.3 "Stencil Buffer": every comparison of glStencilFunc(func, ref, mask)
// and every action of glStencilOp(sfail, dpfail, dppass), on an 8-bit stencil buffer whose values
// are made visible.
//
// Pass 1 fills the stencil buffer with start values: one value everywhere (glClearStencil), or
// eight vertical bands start, start+1, ..., start+7 (modulo 256) written by GL_REPLACE passes.
// Pass 2, the lesson, draws overlapping shapes through glStencilFunc, glStencilMask and
// glStencilOp. Each fragment compares (ref & mask) with (stored & mask) and then runs sfail (test
// failed), dpfail (test passed, depth test failed: only with the occluder, a nearer rectangle over
// the lower half) or dppass. The stencil view then draws the stored values with one
// glStencilFunc(GL_EQUAL, v, 0xFF) pass per value (common/stencil_view.h): 0 black, counting up
// in grey steps, 255, 254, ... (below 0, modulo 256) in red steps. The colour view shows which
// fragments of the shapes passed.
#include <cmath>
#include <numbers>
#include <string>

#include "app/demo.h"
#include "toolkit/gl_enums.h"
#include "toolkit/readback.h"
#include "toolkit/shapes.h"
#include "toolkit/stencil_view.h"
#include "toolkit/view.h"

namespace {

constexpr int kBands = 8;

// A colour per shape, so the colour view tells the shapes apart.
void shape_colour(int i) {
  static const float palette[][3] = {{0.95f, 0.55f, 0.10f}, {0.20f, 0.70f, 0.95f}, {0.35f, 0.85f, 0.30f},
                                     {0.90f, 0.30f, 0.60f}, {0.95f, 0.85f, 0.20f}, {0.60f, 0.45f, 0.95f},
                                     {0.30f, 0.85f, 0.80f}, {0.85f, 0.45f, 0.35f}};
  glColor3fv(palette[i % 8]);
}

// `count` discs around the centre: the middle is covered by all of them, the rim by one.
void draw_flower(int count) {
  const float ring = count > 1 ? 0.3f : 0.0f;
  for (int i = 0; i < count; ++i) {
    const double a = std::numbers::pi / 2 + i * 2 * std::numbers::pi / count;
    shape_colour(i);
    cglab::shapes::disc({float(ring * std::cos(a)), float(ring * std::sin(a)), 0}, 0.55f, 64);
  }
}

// `count` nested bars across the whole width: each crosses all bands, the middle one count times.
void draw_bars(int count, float aspect) {
  for (int i = 0; i < count; ++i) {
    const float half_height = 0.7f * float(count - i) / float(count);
    shape_colour(i);
    glRectf(-aspect, -half_height, aspect, half_height);
  }
}

class StencilOps final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "stencil_ops",
        .section = "6.3 Stencil Buffer",
        .summary =
            "every glStencilFunc comparison and glStencilOp action on overlapping shapes, stencil values made visible",
        .variants = variants(),
        .params = {
            ParamSpec::choice("view", "stencil", {{"color", 0}, {"stencil", 1}},
                              "show the colour buffer or the stencil values (one GL_EQUAL pass per value)"),
            ParamSpec::choice("start", "uniform", {{"uniform", 0}, {"bands", 1}},
                              "stencil before the shapes: start_value everywhere, or 8 bands start_value+0..7"),
            ParamSpec::integral("start_value", 0, 0, 255, "first stencil value (glClearStencil, or band 0)"),
            ParamSpec::choice("shape", "flower", {{"flower", 0}, {"bars", 1}},
                              "overlapping discs around the centre, or nested bars across all bands"),
            ParamSpec::integral("shapes", 4, 1, 8, "number of overlapping shapes"),
            ParamSpec::choice("func", "always", cglab::stencil_funcs(), "glStencilFunc comparison"),
            ParamSpec::integral("ref", 0, 0, 255, "glStencilFunc reference value"),
            ParamSpec::integral("value_mask", 255, 0, 255, "glStencilFunc mask: the bits compared"),
            ParamSpec::integral("write_mask", 255, 0, 255, "glStencilMask: the bits glStencilOp may change"),
            ParamSpec::choice("sfail", "keep", cglab::stencil_ops(), "glStencilOp: stencil test failed"),
            ParamSpec::choice("dpfail", "keep", cglab::stencil_ops(), "glStencilOp: stencil passed, depth failed"),
            ParamSpec::choice("dppass", "incr", cglab::stencil_ops(), "glStencilOp: stencil and depth passed"),
            ParamSpec::toggle("occluder", false, "a nearer rectangle over the lower half and GL_DEPTH_TEST (dpfail)"),
            ParamSpec::integral("levels", 4, 1, 128, "stencil view: the count shown as white (or full red below 0)")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    n.stencil_bits = 8;
    n.depth_bits = p.on("occluder") ? 24 : 0;
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const float aspect = float(f.width) / float(f.height);
    const int levels = p.integer("levels");
    cglab::use_aspect_ortho(f.width, f.height);

    // Pass 1: the start values, in the stencil buffer and (same ramp) in the colour buffer.
    glStencilMask(0xFF);
    if (p.text("start") == "uniform") {
      const cglab::stencil::Rgb c = cglab::stencil::ramp_colour(p.integer("start_value"), levels);
      glClearColor(c.r, c.g, c.b, 1);
      glClearStencil(p.integer("start_value"));
      glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    } else {
      draw_bands(p.integer("start_value"), levels, aspect);
    }

    if (p.on("occluder")) {
      // Nearer than the shapes (glOrtho looks down -z), drawn before the stencil test is on, so
      // it leaves the stencil values alone; the shapes' fragments behind it fail the depth test.
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glColor3f(0.15f, 0.20f, 0.45f);
      cglab::shapes::rect(-aspect, -1, aspect, 0, 0.5f);
    }

    // Pass 2: the lesson. Every fragment of every shape meets glStencilFunc, then glStencilOp.
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GLenum(p.choice_value("func")), p.integer("ref"), GLuint(p.integer("value_mask")));
    glStencilMask(GLuint(p.integer("write_mask")));
    glStencilOp(GLenum(p.choice_value("sfail")), GLenum(p.choice_value("dpfail")), GLenum(p.choice_value("dppass")));
    if (p.text("shape") == "flower") {
      draw_flower(p.integer("shapes"));
    } else {
      draw_bars(p.integer("shapes"), aspect);
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glStencilMask(0xFF);  // glClear of the next frame obeys the write mask

    if (p.text("view") == "stencil") cglab::stencil::draw_stencil_values(levels);
  }

  // Pixel counts per stencil value present, read back from the real stencil buffer.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    std::vector<double> count(256, 0);
    for (std::uint8_t s : cglab::read_stencil(f.width, f.height).values) count[s] += 1;
    cglab::Metrics m;
    int distinct = 0;
    for (int v = 0; v < 256; ++v) {
      if (count[v] == 0) continue;
      ++distinct;
      m.emplace_back("pixels_with_stencil_" + std::to_string(v), count[v]);
    }
    m.emplace_back("distinct_stencil_values", distinct);
    return m;
  }

 private:
  // Eight vertical bands, band i holding (start + i) modulo 256, each by one GL_REPLACE pass.
  static void draw_bands(int start, int levels, float aspect) {
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    const float width = 2 * aspect / kBands;
    for (int i = 0; i < kBands; ++i) {
      const int value = (start + i) % 256;
      glStencilFunc(GL_ALWAYS, value, 0xFF);
      const cglab::stencil::Rgb c = cglab::stencil::ramp_colour(value, levels);
      glColor3f(c.r, c.g, c.b);
      glRectf(-aspect + i * width, -1, -aspect + (i + 1) * width, 1);
    }
    glDisable(GL_STENCIL_TEST);
  }

  // The lecture's pictures: depth complexity, each comparison, each action, the three cases of
  // glStencilOp and the two masks.
  static std::vector<cglab::Variant> variants() {
    std::vector<cglab::Variant> v;
    v.push_back({"depth_complexity",
                 "GL_INCR on every fragment counts how many of 4 discs cover a pixel: 0 black .. 4 white",
                 {}});
    // Comparisons: a bar with ref 3 over bands 0..7, drawn (colour view) where the test passes.
    const cglab::Settings bands_bar = {{"view", "color"}, {"start", "bands"}, {"shape", "bars"}, {"shapes", "1"},
                                       {"ref", "3"},      {"dppass", "keep"}, {"levels", "7"}};
    const struct {
      const char* func;
      const char* meaning;
    } funcs[] = {{"never", "GL_NEVER: no band lets the bar through"},
                 {"less", "GL_LESS: 3 < stored, the bar shows in bands 4..7"},
                 {"lequal", "GL_LEQUAL: 3 <= stored, bands 3..7"},
                 {"greater", "GL_GREATER: 3 > stored, bands 0..2"},
                 {"gequal", "GL_GEQUAL: 3 >= stored, bands 0..3"},
                 {"equal", "GL_EQUAL: 3 == stored, band 3 only"},
                 {"notequal", "GL_NOTEQUAL: 3 != stored, every band but 3"},
                 {"always", "GL_ALWAYS: every band"}};
    for (const auto& fn : funcs) {
      cglab::Settings s = bands_bar;
      s.emplace_back("func", fn.func);
      v.push_back({std::string("func_") + fn.func, fn.meaning, s});
    }
    // Actions: two nested bars (the middle one twice) over bands 252..255, 0..3 around the wrap.
    const cglab::Settings wrap_bars = {{"start", "bands"}, {"start_value", "252"}, {"shape", "bars"},
                                       {"shapes", "2"},    {"ref", "5"},           {"levels", "6"}};
    const struct {
      const char* op;
      const char* meaning;
    } ops[] = {{"keep", "GL_KEEP: the bands stay 252..255, 0..3 (red -4..-1, black, grey 1..3)"},
               {"zero", "GL_ZERO: 0 (black) inside the bars"},
               {"replace", "GL_REPLACE: ref 5 inside the bars"},
               {"incr", "GL_INCR: +1, +2 in the middle, stopping at 255"},
               {"incr_wrap", "GL_INCR_WRAP: +1, +2 in the middle, 255 wraps to 0"},
               {"decr", "GL_DECR: -1, -2 in the middle, stopping at 0"},
               {"decr_wrap", "GL_DECR_WRAP: -1, -2 in the middle, 0 wraps to 255"},
               {"invert", "GL_INVERT: 255 - v, inverted back in the middle"}};
    for (const auto& op : ops) {
      cglab::Settings s = wrap_bars;
      s.emplace_back("dppass", op.op);
      v.push_back({std::string("op_") + op.op, op.meaning, s});
    }
    v.push_back({"three_cases",
                 "glStencilOp(ZERO, INVERT, REPLACE) with GREATER, ref 4 and the occluder: bands 4..7 fail "
                 "(sfail: 0), below the occluder dpfail inverts (red), above dppass writes 4",
                 {{"start", "bands"},
                  {"shape", "bars"},
                  {"shapes", "1"},
                  {"func", "greater"},
                  {"ref", "4"},
                  {"sfail", "zero"},
                  {"dpfail", "invert"},
                  {"dppass", "replace"},
                  {"occluder", "on"},
                  {"levels", "7"}}});
    v.push_back({"value_mask",
                 "GL_EQUAL, ref 1, mask 1 compares bit 0 only: the bar shows in the odd bands",
                 {{"view", "color"},
                  {"start", "bands"},
                  {"shape", "bars"},
                  {"shapes", "1"},
                  {"func", "equal"},
                  {"ref", "1"},
                  {"value_mask", "1"},
                  {"dppass", "keep"},
                  {"levels", "7"}}});
    v.push_back({"write_mask",
                 "GL_REPLACE with ref 0 under glStencilMask(0xFE) clears bits 1..7 only: the bar holds 0,1,0,1,...",
                 {{"start", "bands"},
                  {"shape", "bars"},
                  {"shapes", "1"},
                  {"dppass", "replace"},
                  {"write_mask", "254"},
                  {"levels", "7"}}});
    return v;
  }
};

}  // namespace

CGLAB_DEMO(StencilOps)
