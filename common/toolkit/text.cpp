#include "toolkit/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "backends/gl.h"
#include "core/errors.h"
#include "core/font.h"
#include "toolkit/saved_state.h"

namespace cglab::text {

namespace {

struct Glyph {
  int left = 0, top = 0;  // bitmap origin relative to the pen on the baseline (top: upwards)
  int width = 0, rows = 0;
  int advance = 0;                     // pixels
  std::vector<std::uint8_t> coverage;  // rows top first, width per row
};

// FreeType's library and DejaVu Sans, once per process, with the glyphs rendered so far.
class Font {
 public:
  Font() {
    path_ = font_path();
    file_ = read_font_file("text");
    if (FT_Init_FreeType(&library_) != 0) throw RuntimeError("text: FreeType could not start");
    if (FT_New_Memory_Face(library_, reinterpret_cast<const FT_Byte*>(file_.data()), FT_Long(file_.size()), 0,
                           &face_) != 0) {
      FT_Done_FreeType(library_);
      throw font_error("text");
    }
  }
  ~Font() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }

  const Glyph& glyph(char32_t code, int pixels) {
    auto [it, added] = glyphs_.try_emplace({code, pixels});
    if (!added) return it->second;
    size(pixels);
    if (FT_Load_Char(face_, code, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) {
      throw RuntimeError("text: the font " + path_ + " cannot render U+" + std::to_string(unsigned(code)));
    }
    const FT_GlyphSlot slot = face_->glyph;
    Glyph& g = it->second;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = int(slot->bitmap.width);
    g.rows = int(slot->bitmap.rows);
    g.advance = int(slot->advance.x >> 6);
    g.coverage.resize(size_t(g.width) * g.rows);
    for (int row = 0; row < g.rows; ++row) {
      std::copy_n(slot->bitmap.buffer + row * slot->bitmap.pitch, g.width, &g.coverage[size_t(row) * g.width]);
    }
    return g;
  }

  int ascent(int pixels) {
    size(pixels);
    return int(face_->size->metrics.ascender >> 6);
  }
  int descent(int pixels) {
    size(pixels);
    return int(-(face_->size->metrics.descender >> 6));
  }

 private:
  void size(int pixels) {
    if (pixels == pixels_) return;
    if (pixels < 1 || FT_Set_Pixel_Sizes(face_, 0, FT_UInt(pixels)) != 0) {
      throw RuntimeError("text: no size " + std::to_string(pixels) + " px in " + path_);
    }
    pixels_ = pixels;
  }

  std::string path_;
  std::string file_;  // the font's bytes: FreeType reads the face from them as long as it lives
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  int pixels_ = 0;
  std::map<std::pair<char32_t, int>, Glyph> glyphs_;
};

Font& font() {
  static Font f;
  return f;
}

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  for (size_t i = 0; i < s.size();) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned lead = byte(i);
    const int extra = lead < 0x80 ? 0 : (lead >> 5) == 0x6 ? 1 : (lead >> 4) == 0xE ? 2 : (lead >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + size_t(extra) >= s.size()) throw RuntimeError("text: not UTF-8: " + std::string(s));
    char32_t code = extra == 0 ? lead : lead & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) throw RuntimeError("text: not UTF-8: " + std::string(s));
      code = (code << 6) | (byte(i + k) & 0x3F);
    }
    out.push_back(code);
    i += size_t(extra) + 1;
  }
  return out;
}

}  // namespace

int width(std::string_view utf8, int pixels) {
  int w = 0;
  for (char32_t c : decode_utf8(utf8)) w += font().glyph(c, pixels).advance;
  return w;
}

int ascent(int pixels) { return font().ascent(pixels); }
int descent(int pixels) { return font().descent(pixels); }

void draw(std::string_view utf8, int x, int y, const Style& style) {
  const std::u32string codes = decode_utf8(utf8);
  const int pad = style.box_alpha > 0 ? std::max(2, style.pixels / 6) : 0;
  const int up = ascent(style.pixels), down = descent(style.pixels);
  const int text_width = width(utf8, style.pixels);
  const int w = text_width + 2 * pad, h = up + down + 2 * pad;
  if (w <= 0 || h <= 0) return;
  // One RGBA image of the whole line, bottom row first as glDrawPixels reads it: the box, and the
  // glyph coverage composited over it, not premultiplied (blended with SRC_ALPHA, 1 - SRC_ALPHA).
  std::vector<float> alpha(size_t(w) * h, style.box_alpha);
  std::vector<float> text_share(size_t(w) * h, 0);  // how much of the colour is the text's
  int pen = pad;
  for (char32_t c : codes) {
    const Glyph& g = font().glyph(c, style.pixels);
    for (int row = 0; row < g.rows; ++row) {
      const int py = pad + down + g.top - 1 - row;  // image row counted from the bottom
      for (int col = 0; col < g.width; ++col) {
        const int px = pen + g.left + col;
        if (px < 0 || px >= w || py < 0 || py >= h) continue;
        const float cov = g.coverage[size_t(row) * g.width + col] / 255.0f;
        const size_t k = size_t(py) * w + px;
        const float a = cov + (1 - cov) * alpha[k];
        text_share[k] = a > 0 ? (cov + (1 - cov) * alpha[k] * text_share[k]) / a : 0;
        alpha[k] = a;
      }
    }
    pen += g.advance;
  }
  std::vector<std::uint8_t> rgba(size_t(w) * h * 4);
  const auto mix = [](float text, float box, float share) {
    return std::uint8_t(std::lround(255 * (share * text + (1 - share) * box)));
  };
  for (size_t k = 0; k < alpha.size(); ++k) {
    rgba[4 * k + 0] = mix(style.r, style.box_r, text_share[k]);
    rgba[4 * k + 1] = mix(style.g, style.box_g, text_share[k]);
    rgba[4 * k + 2] = mix(style.b, style.box_b, text_share[k]);
    rgba[4 * k + 3] = std::uint8_t(std::lround(255 * alpha[k]));
  }
  const int left = style.align == Align::left ? x : style.align == Align::centre ? x - text_width / 2 : x - text_width;

  GLint program = 0;
  if (GLAD_GL_VERSION_2_0) glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  const SavedState saved(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT | GL_CURRENT_BIT,
                         GL_CLIENT_PIXEL_STORE_BIT);
  if (program) glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glPixelZoom(1, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glWindowPos2i(left - pad, y - down - pad);
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  if (program) glUseProgram(GLuint(program));
}

}  // namespace cglab::text
