// intensity — lecture 7.1 "Achromatisches Licht": intensity from 0.0 (black) to 1.0 (white) in
// `levels` steps, equally spaced (linear) against a constant ratio (logarithmic, "dem Auge
// angepasst"): I_j = I_0·r^j with r = (1/I_0)^(1/(levels-1)), I_0 the darkest level shown.
//
// encoding=luminance treats the intensity as light: the sRGB curve turns it into the framebuffer
// value a monitor shows at that luminance; encoding=framebuffer writes it as it is (the monitor's
// own curve then applies on top). The metrics read the bands back, undo the encoding and report the
// measured step and ratio, and the steps in CIE lightness L* (a perceptual scale): the linear
// steps crowd the change into the dark end, the logarithmic ones spread it more evenly.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/demo.h"
#include "color/color_models.h"
#include "color/intensity.h"
#include "toolkit/readback.h"
#include "toolkit/text.h"
#include "toolkit/view.h"

namespace {

namespace color = cglab::color;
namespace intensity = cglab::intensity;

struct Row {
  int y0, y1;  // window pixel rows, y up
};

// Two rows of bands, each under its title; the linear one on top.
struct Layout {
  int text_px, band_left, band_right;
  Row linear, logarithmic;
};

Layout layout_of(int width, int height) {
  const int t = std::clamp(height / 22, 10, 28);
  const int title = 2 * t, values = 2 * t;  // a title above and the values below each row
  const int row = (height - 2 * (title + values)) / 2;
  const Row top{height - title - row, height - title};
  const Row bottom{top.y0 - values - title - row, top.y0 - values - title};
  return {t, t / 2, width - t / 2, top, bottom};
}

// The band of level j of `count` across [left, right): whole pixels, every band at least one wide.
std::pair<int, int> band_span(const Layout& l, int j, int count) {
  const int width = l.band_right - l.band_left;
  return {l.band_left + j * width / count, l.band_left + (j + 1) * width / count};
}

intensity::Encoding encoding_of(const cglab::ParamValues& p) {
  return p.text("encoding") == "luminance" ? intensity::Encoding::luminance : intensity::Encoding::framebuffer;
}

std::vector<double> levels_of(const cglab::ParamValues& p, bool logarithmic) {
  return logarithmic ? intensity::logarithmic_levels(p.integer("levels"), p.num("i0"))
                     : intensity::linear_levels(p.integer("levels"));
}

double log_ratio(const cglab::ParamValues& p) { return std::pow(1 / p.num("i0"), 1.0 / (p.integer("levels") - 1)); }

// The intensity a framebuffer byte stands for, the encoding undone.
double intensity_of_byte(int byte, intensity::Encoding e) {
  return e == intensity::Encoding::luminance ? color::srgb_to_linear(byte / 255.0) : byte / 255.0;
}

// CIE lightness L* of what an sRGB monitor shows for a framebuffer byte.
double shown_lightness(int byte) { return color::rgb_to_lab(color::from_bytes({byte, byte, byte})).l; }

class Intensity final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {.name = "intensity",
            .section = "7.1 Achromatisches Licht",
            .summary = "achromatic intensity 0 (black) .. 1 (white): linear steps against logarithmic steps",
            .variants = {{"linear_and_logarithmic",
                          "8 linear steps (top) against 8 logarithmic steps from I0 = 0.02 (bottom), as light "
                          "(sRGB-encoded)",
                          {}},
                         {"many_levels", "32 steps each", {{"levels", "32"}}},
                         {"few_levels", "4 steps each", {{"levels", "4"}}},
                         {"framebuffer_values",
                          "the intensities written to the framebuffer unchanged: the monitor's curve darkens both rows",
                          {{"encoding", "framebuffer"}}}},
            .params = {ParamSpec::integral("levels", 8, 2, 64, "number of intensity levels per row"),
                       ParamSpec::number("i0", 0.02, 0.001, 0.5, "darkest logarithmic level I0"),
                       ParamSpec::choice("encoding", "luminance", {{"luminance", 0}, {"framebuffer", 1}},
                                         "intensity as light (sRGB-encoded) or as the framebuffer value"),
                       ParamSpec::toggle("labels", true, "titles and the value of each band")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override { return {}; }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const Layout l = layout_of(f.width, f.height);
    const intensity::Encoding e = encoding_of(p);
    glClearColor(0.25f, 0.25f, 0.35f, 1);  // neither black nor grey: the bands' ends stand out
    glClear(GL_COLOR_BUFFER_BIT);
    cglab::use_pixel_ortho(f.width, f.height);
    for (bool logarithmic : {false, true}) {
      const std::vector<double> levels = levels_of(p, logarithmic);
      const Row row = logarithmic ? l.logarithmic : l.linear;
      for (size_t j = 0; j < levels.size(); ++j) {
        const GLubyte v = GLubyte(color::to_byte(intensity::framebuffer_value(levels[j], e)));
        const auto [x0, x1] = band_span(l, int(j), int(levels.size()));
        glColor3ub(v, v, v);
        glRecti(x0, row.y0, x1, row.y1);
      }
      if (p.on("labels")) label_row(p, l, logarithmic, levels);
    }
  }

  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const Layout l = layout_of(f.width, f.height);
    const intensity::Encoding e = encoding_of(p);
    const cglab::Image image = cglab::read_frame(f.width, f.height);
    cglab::Metrics m = {{"levels", p.integer("levels")}, {"log_ratio", log_ratio(p)}};
    for (bool logarithmic : {false, true}) {
      const std::vector<double> levels = levels_of(p, logarithmic);
      const Row row = logarithmic ? l.logarithmic : l.linear;
      double max_error = 0;
      std::vector<double> measured;  // the intensity of each band as read back
      std::vector<double> shown;     // the L* a monitor shows for it
      for (size_t j = 0; j < levels.size(); ++j) {
        const auto [x0, x1] = band_span(l, int(j), int(levels.size()));
        const int x = (x0 + x1) / 2, y = (row.y0 + row.y1) / 2;
        if (x < 0 || x >= f.width || y < 0 || y >= f.height) continue;  // a frame too small for the rows
        const int byte = image.pixel(x, f.height - 1 - y)[0];
        max_error =
            std::max(max_error, std::abs(byte - color::to_byte(intensity::framebuffer_value(levels[j], e))) * 1.0);
        measured.push_back(intensity_of_byte(byte, e));
        shown.push_back(shown_lightness(byte));
      }
      const std::string name = logarithmic ? "logarithmic" : "linear";
      double step_min = 1e9, step_max = 0, ratio_min = 1e9, ratio_max = 0, lstar_min = 1e9, lstar_max = 0;
      for (size_t j = 1; j < measured.size(); ++j) {
        step_min = std::min(step_min, measured[j] - measured[j - 1]);
        step_max = std::max(step_max, measured[j] - measured[j - 1]);
        if (measured[j - 1] > 0) {
          ratio_min = std::min(ratio_min, measured[j] / measured[j - 1]);
          ratio_max = std::max(ratio_max, measured[j] / measured[j - 1]);
        }
        const double dl = shown[j] - shown[j - 1];
        lstar_min = std::min(lstar_min, dl);
        lstar_max = std::max(lstar_max, dl);
      }
      m.emplace_back(name + "_band_max_error_lsb", max_error);
      m.emplace_back(name + "_step_min", step_min);
      m.emplace_back(name + "_step_max", step_max);
      if (ratio_max > 0) {
        m.emplace_back(name + "_ratio_min", ratio_min);
        m.emplace_back(name + "_ratio_max", ratio_max);
      }
      m.emplace_back(name + "_lightness_step_min", lstar_min);
      m.emplace_back(name + "_lightness_step_max", lstar_max);
    }
    return m;
  }

 private:
  void label_row(const cglab::ParamValues& p, const Layout& l, bool logarithmic, const std::vector<double>& levels) {
    const int t = l.text_px;
    const Row row = logarithmic ? l.logarithmic : l.linear;
    const int count = int(levels.size());
    const std::string title = logarithmic
                                  ? "logarithmic: I_j = I₀·r^j, I₀ = " + color::format_decimal(p.num("i0"), 3) +
                                        ", r = " + color::format_decimal(log_ratio(p), 3)
                                  : "linear: I_j = j/(n − 1), step " + color::format_decimal(1.0 / (count - 1), 3);
    cglab::text::draw(title, l.band_left, row.y1 + t / 2, {.pixels = t});
    // Each band's intensity where it fits, else every k-th.
    const int widest = cglab::text::width("0.000", t) + t / 2;
    const int band = (l.band_right - l.band_left) / count;
    const int every = std::max(1, (widest + band - 1) / std::max(1, band));
    for (int j = 0; j < count; j += every) {
      const auto [x0, x1] = band_span(l, j, count);
      const std::string value = color::format_decimal(levels[j], 3);
      const int half = cglab::text::width(value, t) / 2, centre = (x0 + x1) / 2;
      if (centre - half < 0 || centre + half > l.band_right + t / 2) continue;  // would stick out of the frame
      cglab::text::draw(value, centre, row.y0 - t - t / 4, {.pixels = t, .align = cglab::text::Align::centre});
    }
  }
};

}  // namespace

CGLAB_DEMO(Intensity)
