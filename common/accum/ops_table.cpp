#include "accum/ops_table.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "reference/accum_model.h"
#include "toolkit/text.h"

namespace cglab::accum_ops {

namespace {

using accum_model::Formula;

// `s` with "_word" drawn as a subscript (the lecture's C_acc, C'_acc, C_col).
void draw_formula(const std::string& s, int x, int y, int pixels, float grey = 1) {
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
    text::draw(piece, pen, sub ? y - pixels / 4 : y, {.pixels = size, .r = grey, .g = grey, .b = grey});
    pen += text::width(piece, size);
    i = end;
  }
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

void draw_value(const Box& b, double value, bool show_channel) {
  const int font = std::max(8, std::min(b.height / 4, b.width * 5 / 16));
  const double shown = std::clamp(value, 0.0, 1.0);
  const float ink = shown > 0.55 ? 0.0f : 1.0f;
  const int cx = b.x + b.width / 2;
  const int y = b.y + b.height / 2 + (show_channel ? font / 4 : -font / 3);
  text::draw(fixed(value), cx, y, {.pixels = font, .r = ink, .g = ink, .b = ink, .align = text::Align::centre});
  if (show_channel) {
    text::draw(std::to_string(accum_model::channel_of(value)) + "/255", cx, y - font - font / 8,
               {.pixels = std::max(7, font * 3 / 5), .r = ink, .g = ink, .b = ink, .align = text::Align::centre});
  }
}

}  // namespace

Layout::Layout(int width, int height)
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

std::vector<double> table(const ParamValues& p) {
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

Image table_picture(const Image& image, const ParamValues& p) {
  Image reference = image;
  const Layout l(image.width, image.height);
  const std::vector<double> want = table(p);
  for (int i = 0; i < kPatches; ++i) {
    const Box b = l.cell(kAfterRow, i);
    const auto v = std::uint8_t(accum_model::channel_of(want[i]));
    for (int y = b.y; y < b.y + b.height; ++y) {
      for (int x = b.x; x < b.x + b.width; ++x) {
        std::uint8_t* px = &reference.rgb[(size_t(image.height - 1 - y) * image.width + x) * 3];
        px[0] = px[1] = px[2] = v;
      }
    }
  }
  return reference;
}

void draw_labels(const Layout& l, const ParamValues& p, GLenum op) {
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
  std::string setup = p.on("preload") ? "glAccum(GL_LOAD, 1.0)"
                                      : "glClearAccum(" + fixed(p.num("clear")) + ", …); glClear(GL_ACCUM_BUFFER_BIT)";
  if (!p.on("preload") && clear != p.num("clear")) setup += "  (clamped to " + fixed(clear) + ")";
  const text::Style grey{.pixels = f * 4 / 5, .r = 0.7f, .g = 0.7f, .b = 0.7f};
  text::draw("before: " + setup, l.margin, l.margin + f + f / 4, grey);
  text::draw("shown with glAccum(GL_RETURN, 1.0), scissored to each patch", l.margin, l.margin, grey);
}

}  // namespace cglab::accum_ops
