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
#include <cstdio>
#include <string>
#include <vector>

#include "accum/accum_buffer.h"
#include "app/demo.h"
#include "core/errors.h"
#include "reference/accum_model.h"
#include "toolkit/shapes.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

using cglab::accum_model::Formula;
namespace text = cglab::text;

constexpr int kPatches = 5;
constexpr double kColours[kPatches] = {0.2, 0.4, 0.6, 0.8, 1.0};  // k/255 for k = 51, 102, 153, 204, 255
enum Row { kColourRow = 0, kBeforeRow = 1, kAfterRow = 2 };

struct Box {
  int x, y, width, height;  // window pixels, y up
  // A pixel of the patch that no label covers (labels sit in the middle).
  int probe_x() const { return x + width / 8; }
  int probe_y() const { return y + height / 10; }
};

// Where everything goes in a width × height frame: a title band, three rows of five patches with
// their labels on the left, the GL calls at the bottom.
struct Layout {
  Layout(int width, int height)
      : width(width), height(height), font(std::max(9, height / 34)), margin(std::max(4, width / 64)) {
    label_width = width / 4;
    const int top = height - margin - 3 * (font + font / 2);
    const int bottom = margin + 2 * (font + font / 2);
    row_height = std::max(2, (top - bottom) / 3);  // a frame too small for the labels still gets patches
    rows_bottom = bottom;
    const int gap = std::max(2, width / 80);
    patch_width = std::max(1, (width - margin - label_width - (kPatches - 1) * gap) / kPatches);
    patch_step = patch_width + gap;
    patch_height = std::max(1, row_height - gap);
  }
  // Patch `col` of `row`, rows counted from the top.
  Box cell(int row, int col) const {
    return {label_width + col * patch_step, rows_bottom + (2 - row) * row_height, patch_width, patch_height};
  }
  int width, height, font, margin;
  int label_width, row_height, rows_bottom, patch_width, patch_step, patch_height;
};

// `s` with "_word" drawn as a subscript (the lecture's C_acc, C'_acc, C_col); returns the width.
int draw_formula(const std::string& s, int x, int y, int pixels, float grey = 1, bool measure_only = false) {
  const int small = std::max(7, pixels * 7 / 10);
  int pen = x;
  size_t i = 0;
  while (i < s.size()) {
    const bool sub = s[i] == '_';
    if (sub) ++i;
    size_t end = i;
    if (sub) {
      while (end < s.size() && std::isalpha(static_cast<unsigned char>(s[end]))) ++end;
    } else {
      end = s.find('_', i);
      if (end == std::string::npos) end = s.size();
    }
    const std::string piece = s.substr(i, end - i);
    const int size = sub ? small : pixels;
    if (!measure_only)
      text::draw(piece, pen, sub ? y - pixels / 4 : y, {.pixels = size, .r = grey, .g = grey, .b = grey});
    pen += text::width(piece, size);
    i = end;
  }
  return pen - x;
}

std::string fixed(double v, int decimals = 2) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string s = buffer;
  if (s == "-0.00") s = "0.00";
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);  // a real minus sign
  return s;
}

const char* op_name(GLenum op) {
  switch (op) {
    case GL_ACCUM: return "GL_ACCUM";
    case GL_LOAD: return "GL_LOAD";
    case GL_ADD: return "GL_ADD";
    case GL_MULT: return "GL_MULT";
    default: return "GL_RETURN";
  }
}

const char* op_formula(GLenum op) {
  switch (op) {
    case GL_ACCUM: return "C'_acc = f \u00b7 C_col + C_acc";
    case GL_LOAD: return "C'_acc = f \u00b7 C_col";
    case GL_ADD: return "C'_acc = f + C_acc";
    case GL_MULT: return "C'_acc = f \u00b7 C_acc";
    default: return "C_col = f \u00b7 C_acc   (clamped to [0, 1])";
  }
}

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
        runner.row("op", v.name + "_" + path, tn, table_picture(tn.image, params),
                   {{"native", std::string(path) == "native" ? 1.0 : 0.0},
                    {"steps", double(steps)},
                    {"ms_per_op", per_op[kPairs / 2]}});
      }
    }
  }

 private:
  // The table's value for each patch after the whole operation (for GL_RETURN before the colour
  // buffer clamps it).
  static std::vector<double> table(const cglab::ParamValues& p) {
    const GLenum op = GLenum(p.choice_value("op"));
    std::vector<double> out;
    for (double c : kColours) {
      Formula m{.acc = 0, .colour = c};
      m.clear(p.num("clear"));
      if (p.on("preload")) m.apply(GL_LOAD, 1.0);
      m.apply(op, p.num("f"));
      out.push_back(op == GL_RETURN ? p.num("f") * m.acc : m.acc);
    }
    return out;
  }

  // `image` with the result row's patches at the table's values: the reference of the benchmark.
  static cglab::Image table_picture(const cglab::Image& image, const cglab::ParamValues& p) {
    cglab::Image reference = image;
    const Layout l(image.width, image.height);
    const std::vector<double> want = table(p);
    for (int i = 0; i < kPatches; ++i) {
      const Box b = l.cell(kAfterRow, i);
      const auto v = std::uint8_t(cglab::accum_model::channel_of(want[i]));
      for (int y = b.y; y < b.y + b.height; ++y) {
        for (int x = b.x; x < b.x + b.width; ++x) {
          std::uint8_t* px = &reference.rgb[(size_t(image.height - 1 - y) * image.width + x) * 3];
          px[0] = px[1] = px[2] = v;
        }
      }
    }
    return reference;
  }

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

  static void draw_value(const Box& b, double value, bool show_channel) {
    const int font = std::max(8, std::min(b.height / 4, b.width * 5 / 16));
    const double shown = std::clamp(value, 0.0, 1.0);
    const float ink = shown > 0.55 ? 0.0f : 1.0f;
    const int cx = b.x + b.width / 2;
    const int y = b.y + b.height / 2 + (show_channel ? font / 4 : -font / 3);
    text::draw(fixed(value), cx, y, {.pixels = font, .r = ink, .g = ink, .b = ink, .align = text::Align::centre});
    if (show_channel) {
      text::draw(std::to_string(cglab::accum_model::channel_of(value)) + "/255", cx, y - font - font / 8,
                 {.pixels = std::max(7, font * 3 / 5), .r = ink, .g = ink, .b = ink, .align = text::Align::centre});
    }
  }

  void draw_labels(const Layout& l, const cglab::ParamValues& p, GLenum op) const {
    const int f = l.font;
    const double value = p.num("f");
    const int n = p.integer("passes");
    int y = l.height - l.margin - f;
    const std::string call = std::string("glAccum(") + op_name(op) + ", " + fixed(value) + ")" +
                             (n > 1 ? "  as " + std::to_string(n) + " steps" : "");
    text::draw(call, l.margin, y, {.pixels = f + f / 4});
    y -= f + f / 2;
    draw_formula(op_formula(op), l.margin, y, f, 0.85f);

    const char* row_names[3] = {"C_col", "C_acc", op == GL_RETURN ? "C_col" : "C'_acc"};
    const char* row_notes[3] = {"colour buffer", "accumulation", op == GL_RETURN ? "after RETURN" : "after"};
    const std::vector<double> want = table(p);
    for (int row = 0; row < 3; ++row) {
      const Box first = l.cell(row, 0);
      const int mid = first.y + first.height / 2;
      draw_formula(row_names[row], l.margin, mid + f / 4, f + f / 4);
      text::draw(row_notes[row], l.margin, mid - f, {.pixels = f * 4 / 5, .r = 0.7f, .g = 0.7f, .b = 0.7f});
      for (int i = 0; i < kPatches; ++i) {
        Formula before{.acc = 0, .colour = kColours[i]};
        before.clear(p.num("clear"));
        if (p.on("preload")) before.apply(GL_LOAD, 1.0);
        const double v = row == kColourRow ? kColours[i] : row == kBeforeRow ? before.acc : want[i];
        draw_value(l.cell(row, i), v, row != kColourRow);
      }
    }
    // The GL calls of the frame, in order.
    const double clear = std::clamp(p.num("clear"), -1.0, 1.0);
    std::string setup = p.on("preload")
                            ? "glAccum(GL_LOAD, 1.0)"
                            : "glClearAccum(" + fixed(p.num("clear")) + ", …); glClear(GL_ACCUM_BUFFER_BIT)";
    if (!p.on("preload") && clear != p.num("clear")) setup += "  (clamped to " + fixed(clear) + ")";
    const text::Style grey{.pixels = f * 4 / 5, .r = 0.7f, .g = 0.7f, .b = 0.7f};
    text::draw("before: " + setup, l.margin, l.margin + f + f / 4, grey);
    text::draw("shown with glAccum(GL_RETURN, 1.0), scissored to each patch", l.margin, l.margin, grey);
  }

  std::vector<cglab::ParamSpec> info_params_ = info().params;  // for the benchmark's table values
  cglab::accum::AccumBuffer accum_;
};

}  // namespace

CGLAB_DEMO(AccumOps)
