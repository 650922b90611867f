// double_buffer — lecture 6 "Buffer-Konzepte", summary "Double/Stereo-Buffer: Verhindern von
// Flackern durch Hintergrund-Buffer, in den gezeichnet wird", and the exercise "Was ist VSYNC?
// Wozu wird es verwendet?".
//
// The display scans its picture out of the front buffer row by row, top to bottom, 60 times a
// second. A moving bar (--time, speed) is drawn as frame N, then 1/60 s later as frame N+1:
//   buffering=single: the program draws straight into the buffer being scanned out. When the scan
//     passes the tear line while frame N+1 is half drawn (cleared, background done, bar not yet),
//     the rows below show the half-drawn frame: the bar flickers.
//   buffering=double, swap_interval=0 (no VSYNC): frame N+1 is drawn into the back buffer and the
//     buffers are swapped at once, in the middle of the scan: above the tear line frame N, below it
//     frame N+1 with the bar moved on. The picture tears.
//   buffering=double, swap_interval=1 (VSYNC): the swap waits for the vertical blank between two
//     scans, so every refresh shows one whole frame.
// show=scanout draws what the display shows during that refresh (red marks at the tear line);
// glScissor keeps each frame to its rows. show=frame draws only the frame as the program draws it:
// in a window, buffering and swap_interval then do the real thing (the window backend draws into
// the front buffer when single-buffered and calls glfwSwapInterval(swap_interval)).
#include <cmath>
#include <cstdint>

#include "app/demo.h"
#include "toolkit/readback.h"

namespace {

constexpr double kRefreshHz = 60;
constexpr double kBarWidth = 0.08;  // of the screen width

// The bar's centre at `time`, as a fraction of the width; it wraps around at the right edge. Where
// speed·time overflows (--time 1e308) the distance travelled is taken within one period 1/speed.
double bar_centre(double time, double speed) {
  const double travelled = std::isfinite(speed * time) ? speed * time : std::fmod(time, 1 / speed) * speed;
  const double x = 0.15 + travelled;
  return x - std::floor(x);
}

enum class Drawn { background_only, all };

// One frame in the unit square: background, ruler, then the bar. `drawn` stops before the bar:
// the state of a frame the display catches half drawn.
void draw_frame(double time, double speed, Drawn drawn) {
  glBegin(GL_QUADS);  // background: a dark gradient
  glColor3f(0.10f, 0.12f, 0.35f);
  glVertex2f(0, 0);
  glVertex2f(1, 0);
  glColor3f(0.30f, 0.10f, 0.40f);
  glVertex2f(1, 1);
  glVertex2f(0, 1);
  glEnd();
  glColor3f(0.55f, 0.55f, 0.6f);  // a ruler along the bottom, to read the bar's position from
  glBegin(GL_LINES);
  for (int i = 1; i < 16; ++i) {
    glVertex2f(i / 16.0f, 0);
    glVertex2f(i / 16.0f, i % 4 == 0 ? 0.08f : 0.04f);
  }
  glEnd();
  if (drawn == Drawn::background_only) return;
  const float x = float(bar_centre(time, speed));
  glColor3f(1.0f, 0.95f, 0.75f);
  glBegin(GL_QUADS);
  for (float copy : {x - 1, x, x + 1}) {  // the copies left and right show a bar that wraps around
    glVertex2f(copy - float(kBarWidth / 2), 0.1f);
    glVertex2f(copy + float(kBarWidth / 2), 0.1f);
    glVertex2f(copy + float(kBarWidth / 2), 1);
    glVertex2f(copy - float(kBarWidth / 2), 1);
  }
  glEnd();
}

// Small red marks at both edges where the scan-out changed frames.
void mark_tear_line(float y) {
  glColor3f(1, 0.15f, 0.1f);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, y - 0.025f);
  glVertex2f(0.04f, y);
  glVertex2f(0, y + 0.025f);
  glVertex2f(1, y - 0.025f);
  glVertex2f(0.96f, y);
  glVertex2f(1, y + 0.025f);
  glEnd();
}

// The bar's centre in pixels on image row `row` (0 = top), or -1 when the row shows no bar.
double bar_centre_on_row(const cglab::Image& image, int row) {
  double sum = 0, count = 0;
  for (int x = 0; x < image.width; ++x) {
    const std::uint8_t* p = image.pixel(x, row);
    if (p[0] > 200 && p[1] > 200 && p[2] > 150) {
      sum += x + 0.5;
      ++count;
    }
  }
  return count ? sum / count : -1;
}

class DoubleBuffer final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "double_buffer",
        .section = "6 Buffer-Konzepte: Double Buffer, VSYNC",
        .summary = "what the display scans out: single buffering flickers, double buffering without VSYNC tears",
        .variants = {{"vsync",
                      "double buffering with VSYNC: the swap waits for the vertical blank, one whole frame",
                      {}},
                     {"no_vsync",
                      "double buffering without VSYNC: the swap comes mid-scan, frame N above the tear line, N+1 below",
                      {{"swap_interval", "0"}}},
                     {"single_buffered",
                      "single buffering: below the tear line the half-drawn frame N+1 (no bar yet)",
                      {{"buffering", "single"}}}},
        .params = {
            ParamSpec::choice("buffering", "double", {{"double", 0}, {"single", 1}},
                              "draw into a back buffer and swap, or straight into the front buffer"),
            ParamSpec::integral("swap_interval", 1, 0, 1, "vertical blanks a swap waits for (0: no VSYNC, 1: VSYNC)"),
            ParamSpec::choice("show", "scanout", {{"scanout", 0}, {"frame", 1}},
                              "what the display shows during the refresh (simulated), or the frame as drawn"),
            ParamSpec::number("tear_line", 0.45, 0, 1, "where the scan was when the frame changed (0: top, 1: bottom)"),
            ParamSpec::number("speed", 3, 0, 30, "bar speed in screen widths per second")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues& p) const override {
    cglab::FramebufferNeeds n;
    n.single_buffered = p.text("buffering") == "single";
    return n;
  }

  int swap_interval(const cglab::ParamValues& p) const override { return p.integer("swap_interval"); }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const double speed = p.num("speed");
    const double frame_n = f.time, frame_n1 = f.time + 1 / kRefreshHz;
    const bool single = p.text("buffering") == "single";
    const bool vsync = !single && p.integer("swap_interval") == 1;
    if (p.text("show") == "frame" || vsync) {
      draw_frame(frame_n, speed, Drawn::all);
      return;
    }
    // The refresh that scanned the rows above the tear line before the frame changed, below after.
    const int tear_y = int(std::lround((1 - p.num("tear_line")) * f.height));  // GL rows count from the bottom
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, tear_y, f.width, f.height - tear_y);
    draw_frame(frame_n, speed, Drawn::all);
    glScissor(0, 0, f.width, tear_y);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_frame(frame_n1, speed, single ? Drawn::background_only : Drawn::all);
    glDisable(GL_SCISSOR_TEST);
    mark_tear_line(float(1 - p.num("tear_line")));
  }

  // The bar as the display shows it near the top and near the bottom, and the buffers really got.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    const cglab::Image frame = cglab::read_frame(f.width, f.height);
    return {{"bar_centre_top_px", bar_centre_on_row(frame, f.height / 10)},
            {"bar_centre_bottom_px", bar_centre_on_row(frame, f.height * 8 / 10)},
            {"double_buffered", f.framebuffer.double_buffered},
            {"swap_interval", swap_interval(f.params)}};
  }
};

}  // namespace

CGLAB_DEMO(DoubleBuffer)
