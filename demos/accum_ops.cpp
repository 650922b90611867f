// accum_ops — lecture 6.4 "Accumulation Buffer": the table of glAccum(operation, f), one variant
// per operation, with the numbers a student checks against the table:
//
//   GL_ACCUM  C'acc = f·Ccol + Cacc     GL_LOAD  C'acc = f·Ccol     GL_ADD  C'acc = f + Cacc
//   GL_MULT   C'acc = f·Cacc            GL_RETURN  Ccol = f·Cacc (the colour buffer clamps to [0, 1])
//
// Five grey patches Ccol = 0.2 … 1.0 are drawn into the colour buffer (top row). The accumulation
// buffer starts as glClearAccum(clear) or, with preload, as glAccum(GL_LOAD, 1.0) of the patches;
// glAccum(GL_RETURN, 1.0), scissored to the middle row, shows it ("before"). Then the operation
// runs once over the whole window, and a second scissored GL_RETURN shows the result in the bottom
// row (for GL_RETURN itself, the result is the colour buffer: the top row is drawn again over it).
// The accumulation buffer can only be seen through GL_RETURN, which clamps to [0, 1]: a negative
// value shows black, a value above 1 white. Each patch is labelled with the table's value and the
// 8-bit value the picture holds; tests/demos/test_accum_ops.cpp checks the pixels against them.
// passes = n splits the operation into n equal steps (f/n for ACCUM and ADD, the n-th root of f
// for MULT, repeated LOAD and RETURN): the same result in exact arithmetic, and the benchmark's
// knob for the cost of one operation.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "accum/accum_buffer.h"
#include "accum/ops_table.h"
#include "app/demo.h"
#include "core/errors.h"
#include "toolkit/shapes.h"
#include "toolkit/view.h"

namespace {

using namespace cglab::accum_ops;  // the table's layout, values and labels

class AccumOps final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "accum_ops",
            .section = "6.4 Accumulation Buffer",
            .summary = "the table of glAccum operations on five grey values, with the numbers to check",
            .variants = {{"accum", "GL_ACCUM: C'acc = f·Ccol + Cacc with f = 0.5 on a buffer cleared to 0.25", {}},
                         {"load",
                          "GL_LOAD: C'acc = f·Ccol with f = 0.6; the cleared value 0.25 is overwritten",
                          {{"op", "load"}, {"f", "0.6"}}},
                         {"add",
                          "GL_ADD: C'acc = f + Cacc with f = -0.35 on the loaded patches; -0.15 shows black "
                          "(GL_RETURN clamps to [0, 1])",
                          {{"op", "add"}, {"f", "-0.35"}, {"preload", "on"}}},
                         {"mult",
                          "GL_MULT: C'acc = f·Cacc with f = 0.45 on the loaded patches",
                          {{"op", "mult"}, {"f", "0.45"}, {"preload", "on"}}},
                         {"return",
                          "GL_RETURN: Ccol = f·Cacc with f = 1.3; 1.04 and 1.3 are clamped to 1 (255)",
                          {{"op", "return"}, {"f", "1.3"}, {"preload", "on"}}}},
            .params = {
                ParamSpec::choice(
                    "op", "accum",
                    {{"accum", GL_ACCUM}, {"load", GL_LOAD}, {"add", GL_ADD}, {"mult", GL_MULT}, {"return", GL_RETURN}},
                    "the glAccum operation shown"),
                ParamSpec::number("f", 0.5, -4, 4, "glAccum's value f"),
                ParamSpec::number("clear", 0.25, -2, 2, "glClearAccum value (GL clamps it to [-1, 1])"),
                ParamSpec::toggle("preload", false, "start from glAccum(GL_LOAD, 1.0): Cacc = Ccol"),
                ParamSpec::integral("passes", 1, 0, 1024,
                                    "split the operation into this many equal steps (same result in exact "
                                    "arithmetic; Mesa's buffer truncates each step); 0 leaves it out"),
                ParamSpec::toggle("labels", true, "the numbers and names in the picture (off: the bare buffers)"),
                cglab::accum::path_param()}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    cglab::accum::add_needs(n, p, true);
    return n;
  }

  void validate(const cglab::ParamValues& p) const override {
    if (GLenum(p.choice_value("op")) == GL_MULT && p.integer("passes") > 1 && p.num("f") <= 0) {
      throw cglab::UsageError("op=mult with passes > 1 takes the passes-th root of f, which needs f > 0");
    }
  }

  void draw(const cglab::Frame& frame) override {
    const cglab::ParamValues& p = frame.params;
    accum_.use(frame);
    const Layout l(frame.width, frame.height);
    const GLenum op = GLenum(p.choice_value("op"));
    const int n = p.integer("passes");
    cglab::use_pixel_ortho(frame.width, frame.height);

    draw_patches(l);  // Ccol, in every row: GL_ACCUM and GL_LOAD read the bottom row's
    const float clear = float(p.num("clear"));
    glClearAccum(clear, clear, clear, clear);
    glClear(GL_ACCUM_BUFFER_BIT);
    if (p.on("preload")) glAccum(GL_LOAD, 1.0f);
    if (op != GL_RETURN) show(l, kBeforeRow, 1.0f);

    const float step = step_value(op, float(p.num("f")), n);
    for (int i = 0; i < n; ++i) glAccum(op, step);  // the operation, over the whole window

    if (op == GL_RETURN) {
      draw_patches(l, kColourRow);  // GL_RETURN wrote the whole colour buffer: the top row again
      show(l, kBeforeRow, 1.0f);
    } else {
      show(l, kAfterRow, 1.0f);
    }
    if (p.on("labels")) draw_labels(l, p, op);
  }

  // The 8-bit values of the result row as read back, against the table.
  cglab::Metrics metrics(const cglab::Frame& frame) override {
    const Layout l(frame.width, frame.height);
    const std::vector<double> want = table(frame.params);
    cglab::Metrics m = accum_.metrics();
    double worst = 0;
    for (int i = 0; i < kPatches; ++i) {
      const Box b = l.cell(kAfterRow, i);
      GLubyte rgb[3];
      glReadPixels(b.probe_x(), b.probe_y(), 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
      const double expected = std::clamp(want[i], 0.0, 1.0) * 255;
      m.emplace_back("after_" + std::to_string(i + 1), rgb[0]);
      m.emplace_back("table_" + std::to_string(i + 1), expected);
      worst = std::max(worst, std::fabs(rgb[0] - expected));
    }
    m.emplace_back("max_table_error_lsb", worst);
    m.emplace_back("operations", frame.params.integer("passes"));
    return m;
  }

  // The cost of one operation at the frame size, native against emulated in one run: each
  // variant's operation timed as (t(n steps) - t(no operation))/n, with n = 64 for the operations
  // that build on the buffer (ACCUM, ADD, MULT) and n = 1 for those that overwrite it (LOAD,
  // RETURN: repeated, llvmpipe would draw only the last full-window quad), the median of 7
  // interleaved pairs of frames. The error is that of the n-step result row against the table,
  // labels off (the rest of the picture is the same in both).
  void bench(cglab::BenchRunner& runner) override {
    constexpr int kPairs = 7;
    cglab::FramebufferNeeds native_needs{.accum_bits = 16};
    const bool has_native = runner.backend_offers(native_needs);
    for (const cglab::Variant& v : info().variants) {
      const int steps = v.name == "load" || v.name == "return" ? 1 : 64;
      for (const char* path : {"native", "emulated"}) {
        if (std::string(path) == "native" && !has_native) continue;
        cglab::Settings none = v.preset;
        none.insert(none.end(), {{"op", v.name}, {"labels", "off"}, {"accum", path}, {"passes", "0"}});
        cglab::Settings timed = none;
        timed.back().second = std::to_string(steps);
        std::vector<double> per_op;
        cglab::BenchSample tn;
        for (int i = 0; i < kPairs; ++i) {
          const double t0 = runner.measure(none).ms_per_frame;
          tn = runner.measure(timed);
          per_op.push_back((tn.ms_per_frame - t0) / steps);
        }
        std::nth_element(per_op.begin(), per_op.begin() + kPairs / 2, per_op.end());
        cglab::ParamValues params(info_params_);
        for (const auto& [k, value] : timed) params.set(k, value);
        runner.row("op", v.name, tn, table_picture(tn.image, params),
                   {{"native", std::string(path) == "native" ? 1.0 : 0.0},
                    {"steps", double(steps)},
                    {"ms_per_op", per_op[kPairs / 2]}});
      }
    }
  }

 private:
  // One of `n` equal steps that together make glAccum(op, f).
  static float step_value(GLenum op, float f, int n) {
    switch (op) {
      case GL_ACCUM:
      case GL_ADD: return f / float(n);
      case GL_MULT: return n == 1 ? f : std::pow(f, 1.0f / float(n));
      default: return f;
    }
  }

  // The five patches Ccol in every row's cells, or in `only` that row's.
  static void draw_patches(const Layout& l, int only = -1) {
    for (int row = 0; row < 3; ++row) {
      if (only >= 0 && row != only) continue;
      for (int i = 0; i < kPatches; ++i) {
        const float c = float(kColours[i]);
        glColor3f(c, c, c);
        const Box b = l.cell(row, i);
        cglab::shapes::rect(b.x, b.y, b.x + b.width, b.y + b.height);
      }
    }
  }

  // glAccum(GL_RETURN, f) into the patches of `row` only, by the scissor test.
  static void show(const Layout& l, int row, float f) {
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < kPatches; ++i) {
      const Box b = l.cell(row, i);
      glScissor(b.x, b.y, b.width, b.height);
      glAccum(GL_RETURN, f);
    }
    glDisable(GL_SCISSOR_TEST);
  }

  std::vector<cglab::ParamSpec> info_params_ = info().params;  // for the benchmark's table values
  cglab::accum::AccumBuffer accum_;
};

}  // namespace

CGLAB_DEMO(AccumOps)
