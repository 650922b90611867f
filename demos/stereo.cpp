// stereo — lecture 6 "Buffer-Konzepte", summary "Double/Stereo-Buffer: ... Stereo-Darstellung":
// one picture per eye. Each eye sits eye_separation/2 left or right of the centre and looks
// through its own asymmetric (off-axis) frustum whose window on the convergence plane is the same
// for both eyes. A point at eye distance z then appears shifted between the two pictures by the
// parallax   p = e·(1 - c/z)   (in scene units on the convergence plane, e = eye separation,
// c = convergence): 0 on the convergence plane, negative (crossed) in front of it, positive behind.
//
// Where the context has a stereo buffer (quad-buffered: GL_BACK_LEFT and GL_BACK_RIGHT; the
// window asks for one and falls back to mono), view=anaglyph draws each eye into its own back
// buffer and the display shows each eye its own. Otherwise it draws a red/cyan anaglyph into the one
// colour buffer: glColorMask lets the left eye write only red and the right eye only green and
// blue, and the depth buffer is cleared between the eyes. left_eye, right_eye and side_by_side
// (left eye on the left) show the two pictures for checking.
//
// The scene: three cards at eye distances 3.5, 6 and 12, sized to look alike, over a floor grid.
#include <cmath>
#include <numbers>

#include "app/demo.h"
#include "toolkit/readback.h"

namespace {

constexpr double kFovY = 40 * std::numbers::pi / 180;
constexpr double kNear = 0.5, kFar = 60;
constexpr double kCardDistance[3] = {3.5, 6, 12};
constexpr double kCardScreenX[3] = {-0.6, 0, 0.6};  // card centres in normalised device x
constexpr double kCardScreenY = 0.25;
constexpr double kCardHalfSize = 0.18;  // in normalised device y

double tan_half_fov() { return std::tan(kFovY / 2); }

// Scene x of card i's centre: on the centre line of sight through kCardScreenX at its distance.
double card_x(int i, double aspect) { return kCardScreenX[i] * kCardDistance[i] * tan_half_fov() * aspect; }

// A 4x4 checker facing the eye: every column has two light squares, so its centroid is its centre.
void draw_card(int i, double aspect) {
  const double z = kCardDistance[i], half = kCardHalfSize * z * tan_half_fov();
  const double x0 = card_x(i, aspect) - half, y0 = kCardScreenY * z * tan_half_fov() - half, step = half / 2;
  glBegin(GL_QUADS);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      const float grey = (row + col) % 2 == 0 ? 0.9f : 0.3f;
      glColor3f(grey, grey, grey);
      glVertex3d(x0 + col * step, y0 + row * step, -z);
      glVertex3d(x0 + (col + 1) * step, y0 + row * step, -z);
      glVertex3d(x0 + (col + 1) * step, y0 + (row + 1) * step, -z);
      glVertex3d(x0 + col * step, y0 + (row + 1) * step, -z);
    }
  }
  glEnd();
}

void draw_floor() {
  glColor3f(0.45f, 0.45f, 0.45f);
  glBegin(GL_LINES);
  for (int x = -12; x <= 12; ++x) {
    glVertex3d(x, -1.2, -1.5);
    glVertex3d(x, -1.2, -40);
  }
  for (double z = 1.5; z <= 40; z *= 1.25) {
    glVertex3d(-12, -1.2, -z);
    glVertex3d(12, -1.2, -z);
  }
  glEnd();
}

// One eye at eye_x: an off-axis frustum whose window on the convergence plane is the centre's.
void draw_eye(double eye_x, double convergence, double aspect) {
  const double top = kNear * tan_half_fov(), right = top * aspect;
  const double shift = eye_x * kNear / convergence;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-right - shift, right - shift, -top, top, kNear, kFar);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(-eye_x, 0, 0);
  glEnable(GL_DEPTH_TEST);
  draw_floor();
  for (int i = 0; i < 3; ++i) draw_card(i, aspect);
  glDisable(GL_DEPTH_TEST);
}

// The off-axis projection's parallax e·(1 - c/z), in pixels of a picture `width` wide.
double predicted_parallax_px(double z, double separation, double convergence, int width, int height) {
  const double window_width = 2 * convergence * tan_half_fov() * width / height;
  return separation * (1 - convergence / z) / window_width * width;
}

// The centroid (x in pixels) of the pixels of `image` whose `channel` is lit, over the rows and
// columns card i can cover.
double channel_centroid(const cglab::Image& image, int i, int channel) {
  const double centre_x = (kCardScreenX[i] + 1) / 2 * image.width, half_x = 0.3 / 2 * image.width;
  const int y0 = int((kCardScreenY - kCardHalfSize + 1) / 2 * image.height) - 2;  // GL rows, y up
  const int y1 = int((kCardScreenY + kCardHalfSize + 1) / 2 * image.height) + 2;
  double sum = 0, count = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = int(centre_x - half_x); x < int(centre_x + half_x); ++x) {
      if (image.pixel(x, image.height - 1 - y)[channel] > 128) {
        sum += x + 0.5;
        ++count;
      }
    }
  }
  return sum / count;
}

// Card i's parallax as the anaglyph shows it: the centroid of its cyan (right-eye) picture minus
// that of its red (left-eye) picture.
double measured_parallax_px(const cglab::Image& image, int i) {
  return channel_centroid(image, i, 1) - channel_centroid(image, i, 0);
}

class Stereo final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    using cglab::ParamSpec;
    return {
        .name = "stereo",
        .section = "6 Buffer-Konzepte: Stereo-Buffer",
        .summary = "one picture per eye: quad-buffered stereo where offered, else a red/cyan anaglyph with glColorMask",
        .variants =
            {{"anaglyph",
              "red/cyan anaglyph: left eye in red, right eye in green+blue; the middle card on the convergence plane",
              {}},
             {"left_eye", "the left eye's picture", {{"view", "left_eye"}}},
             {"right_eye", "the right eye's picture", {{"view", "right_eye"}}},
             {"side_by_side", "left eye on the left, right eye on the right", {{"view", "side_by_side"}}}},
        .params = {ParamSpec::number("eye_separation", 0.3, 0, 2, "distance between the eyes (scene units)"),
                   ParamSpec::number("convergence", 6, 1, 50, "eye distance of the plane with zero parallax"),
                   ParamSpec::choice(
                       "view", "anaglyph", {{"anaglyph", 0}, {"left_eye", 1}, {"right_eye", 2}, {"side_by_side", 3}},
                       "anaglyph (or quad-buffered stereo where the context has it), one eye, or both side by side")}};
  }

  cglab::FramebufferNeeds needs(const cglab::ParamValues&) const override {
    cglab::FramebufferNeeds n;
    n.depth_bits = 24;
    n.stereo_if_offered = true;
    return n;
  }

  void draw(const cglab::Frame& f) override {
    const cglab::ParamValues& p = f.params;
    const double left = -p.num("eye_separation") / 2, right = p.num("eye_separation") / 2;
    const double convergence = p.num("convergence"), aspect = double(f.width) / f.height;
    const std::string& view = p.text("view");
    if (view == "left_eye" || view == "right_eye") {
      draw_eye(view == "left_eye" ? left : right, convergence, aspect);
    } else if (view == "side_by_side") {  // each eye at half size, so the pictures keep their aspect
      glViewport(0, f.height / 4, f.width / 2, f.height / 2);
      draw_eye(left, convergence, aspect);
      glViewport(f.width / 2, f.height / 4, f.width / 2, f.height / 2);
      draw_eye(right, convergence, aspect);
      glViewport(0, 0, f.width, f.height);
    } else if (f.framebuffer.stereo) {
      // Quad-buffered stereo: each eye into its own back buffer.
      glDrawBuffer(GL_BACK_LEFT);
      draw_eye(left, convergence, aspect);
      glDrawBuffer(GL_BACK_RIGHT);
      glClear(GL_DEPTH_BUFFER_BIT);
      draw_eye(right, convergence, aspect);
      glDrawBuffer(GL_BACK);
    } else {
      // Anaglyph: the left eye writes only red, the right eye only green and blue (cyan).
      glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
      draw_eye(left, convergence, aspect);
      glClear(GL_DEPTH_BUFFER_BIT);  // else the left eye's cards would hide the right eye's
      glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
      draw_eye(right, convergence, aspect);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
  }

  // Whether the context is quad-buffered; for the anaglyph the parallax of each card, measured
  // and as e·(1 - c/z) predicts it.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    cglab::Metrics m{{"stereo_buffers", f.framebuffer.stereo}};
    if (f.params.text("view") != "anaglyph" || f.framebuffer.stereo) return m;
    const char* names[3] = {"near_card", "middle_card", "far_card"};
    const cglab::Image image = cglab::read_frame(f.width, f.height);
    for (int i = 0; i < 3; ++i) {
      m.emplace_back(std::string(names[i]) + "_parallax_px", measured_parallax_px(image, i));
      m.emplace_back(std::string(names[i]) + "_predicted_px",
                     predicted_parallax_px(kCardDistance[i], f.params.num("eye_separation"),
                                           f.params.num("convergence"), f.width, f.height));
    }
    return m;
  }
};

}  // namespace

CGLAB_DEMO(Stereo)
