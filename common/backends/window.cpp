// Window backend: a GLFW window with the framebuffer the scene needs, a Dear ImGui panel (OpenGL2
// backend) to change the variant and parameters live, and keys. Built as lib/libcglab_window.so.
// The window is wider than the frame: the frame is exactly the requested size at the bottom left
// (where the demo's viewport, read-back and glWindowPos put it), the opaque panel beside it shows
// the variant's text, the parameters and the demo's --json metrics, live, in DejaVu Sans (Greek
// letters and maths symbols) at a size a projector shows. The title names the current variant.
//   Esc quit · Right / N next variant · Left / P previous variant · H hide the panel
//   S save a screenshot · Space pause the animation
#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>
#include <stb_truetype.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "backends/backend.h"
#include "core/errors.h"
#include "core/font.h"
#include "core/param_limits.h"

namespace cglab {

namespace {

std::string last_glfw_error;

void remember_glfw_error(int, const char* description) { last_glfw_error = description; }

struct Keys {
  int variant_step = 0;
  bool screenshot = false;
  bool toggle_panel = false;
  bool toggle_pause = false;
};

void on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
  auto* keys = static_cast<Keys*>(glfwGetWindowUserPointer(window));
  switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    case GLFW_KEY_N:
    case GLFW_KEY_RIGHT: keys->variant_step = 1; break;
    case GLFW_KEY_P:
    case GLFW_KEY_LEFT: keys->variant_step = -1; break;
    case GLFW_KEY_S: keys->screenshot = true; break;
    case GLFW_KEY_H: keys->toggle_panel = true; break;
    case GLFW_KEY_SPACE: keys->toggle_pause = true; break;
    default: break;
  }
}

// A variant whose buffers this window lacks is refused; the message shows in the panel.
void select_variant(WindowSession& session, int index, std::string& rejected) {
  try {
    session.select_variant(index);
    rejected.clear();
  } catch (const UsageError& e) {
    rejected = e.what();
  }
}

constexpr float kFontPixels = 20;  // readable from the back of a lecture hall
constexpr int kPanelWidth = 460;

// What the panel shows besides the widgets.
struct PanelState {
  std::string rejected;  // the last edit the demo refused, or the limit an edit stopped at
  std::vector<std::pair<std::string, double>> metrics;
  std::string metrics_error;
  std::string shown;         // the variant and parameters the metrics were measured for
  double measured_at = -1;   // glfwGetTime() when they were
  double measure_after = 0;  // not before then (their cost)
};

// A change goes through ParamValues::set (range-checked) and the demo's validate(); a slider that
// runs into a limit stops there (core/param_limits.h), the message says which.
template <typename Value>
void apply(WindowSession& session, const ParamSpec& spec, const Value& value, std::string& rejected) {
  rejected = set_towards(session.params(), spec.name, value, [&] { session.params_changed(); });
}

// The key numbers right under the variant's text, in view without scrolling: at most a third of
// the panel, with its own scroll bar where a demo has more (shading's grid).
void draw_metrics(const PanelState& state, int height) {
  if (state.metrics.empty() && state.metrics_error.empty()) return;
  ImGui::Separator();
  ImGui::TextDisabled("measured (--json metrics)");
  const float lines = float(state.metrics.size() + (state.metrics_error.empty() ? 0 : 1));
  const float needed = lines * ImGui::GetTextLineHeightWithSpacing();  // a child without border has no padding
  ImGui::BeginChild("metrics", ImVec2(0, std::min(needed, height / 3.0f)));
  for (const auto& [name, value] : state.metrics) ImGui::Text("%s = %.6g", name.c_str(), value);
  if (!state.metrics_error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", state.metrics_error.c_str());
  ImGui::EndChild();
}

// Beside the frame: variant, its text, what the last edit ran into, the metrics, one widget per
// parameter, the keys.
void draw_panel(WindowSession& session, PanelState& state, int frame_width, int height) {
  ImGui::SetNextWindowPos(ImVec2(float(frame_width), 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), float(height)), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("cglab", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  const auto& variants = session.variants();
  const int current = session.variant();
  ImGui::PushItemWidth(kPanelWidth * 0.55f);
  if (ImGui::BeginCombo("variant", variants[current].name.c_str())) {
    for (int i = 0; i < static_cast<int>(variants.size()); ++i) {
      if (ImGui::Selectable(variants[i].name.c_str(), i == current)) select_variant(session, i, state.rejected);
    }
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", variants[session.variant()].meaning.c_str());
  if (!state.rejected.empty()) {  // in view, above the widgets, which may scroll
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.45f, 1));
    ImGui::TextWrapped("%s", state.rejected.c_str());
    ImGui::PopStyleColor();
  }
  draw_metrics(state, height);
  ImGui::Separator();
  ParamValues& params = session.params();
  for (const ParamSpec& spec : params.specs()) {
    if (spec.is_choice) {
      const int index = params.choice_index(spec.name);
      if (ImGui::BeginCombo(spec.name.c_str(), spec.choices[index].name.c_str())) {
        for (const Choice& c : spec.choices) {
          if (ImGui::Selectable(c.name.c_str(), c.name == params.text(spec.name)))
            apply(session, spec, c.name, state.rejected);
        }
        ImGui::EndCombo();
      }
    } else if (spec.integer) {
      int v = params.integer(spec.name);
      if (ImGui::SliderInt(spec.name.c_str(), &v, int(spec.min), int(spec.max)))
        apply(session, spec, double(v), state.rejected);
    } else {
      // Ranges over many decades (near, far, distance) get a logarithmic scale.
      const ImGuiSliderFlags scale = spec.min >= 0 && spec.max >= 1000 ? ImGuiSliderFlags_Logarithmic : 0;
      float v = float(params.num(spec.name));
      if (ImGui::SliderFloat(spec.name.c_str(), &v, float(spec.min), float(spec.max), "%.4g", scale))
        apply(session, spec, double(v), state.rejected);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.meaning.c_str());
  }
  ImGui::PopItemWidth();
  ImGui::Separator();
  ImGui::TextDisabled("Esc quit  N/P variant  H panel\nS screenshot  Space pause");
  ImGui::End();
}

// The panel's column (right of the frame) in a neutral grey: the demo's clear covered it too.
void clear_panel_column(int frame_width, int width, int height) {
  glPushAttrib(GL_SCISSOR_BIT | GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(frame_width, 0, width - frame_width, height);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.12f, 0.12f, 0.12f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPopAttrib();
}

class GlfwBackend final : public WindowBackend {
 public:
  explicit GlfwBackend(const ContextRequest& request) {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
      throw RuntimeError("window backend: no display (DISPLAY is not set); run under xvfb-run or use --headless");
    }
    glfwSetErrorCallback(remember_glfw_error);
    if (!glfwInit()) throw RuntimeError("window backend: cannot open the display: " + last_glfw_error);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_RED_BITS, 8);
    glfwWindowHint(GLFW_GREEN_BITS, 8);
    glfwWindowHint(GLFW_BLUE_BITS, 8);
    glfwWindowHint(GLFW_ALPHA_BITS, 8);
    glfwWindowHint(GLFW_DEPTH_BITS, request.needs.depth_bits);
    glfwWindowHint(GLFW_STENCIL_BITS, request.needs.stencil_bits);
    // A soft constraint for GLX: the closest visual may lack it, which load_gl then reports.
    const int accum_bits =
        request.needs.accum_if_offered ? std::max(request.needs.accum_bits, 16) : request.needs.accum_bits;
    glfwWindowHint(GLFW_ACCUM_RED_BITS, accum_bits);
    glfwWindowHint(GLFW_ACCUM_GREEN_BITS, accum_bits);
    glfwWindowHint(GLFW_ACCUM_BLUE_BITS, accum_bits);
    glfwWindowHint(GLFW_ACCUM_ALPHA_BITS, accum_bits);
    glfwWindowHint(GLFW_SAMPLES, request.needs.samples);
    glfwWindowHint(GLFW_DOUBLEBUFFER, request.needs.single_buffered ? GLFW_FALSE : GLFW_TRUE);
    glfwWindowHint(GLFW_STEREO, request.needs.stereo_if_offered ? GLFW_TRUE : GLFW_FALSE);
    frame_width_ = request.width;
    height_ = request.height;
    width_ = request.width + kPanelWidth;
    // The title is "cglab DEMO/VARIANT" (run_demo's ContextRequest); the variant part follows the panel.
    title_prefix_ = request.title.substr(0, request.title.rfind('/') + 1);
    window_ = glfwCreateWindow(width_, height_, request.title.c_str(), nullptr, nullptr);
    if (!window_ && request.needs.stereo_if_offered) {  // no quad-buffered visual: a mono window
      glfwWindowHint(GLFW_STEREO, GLFW_FALSE);
      window_ = glfwCreateWindow(width_, height_, request.title.c_str(), nullptr, nullptr);
    }
    if (!window_) {
      glfwTerminate();
      throw RuntimeError("window backend: cannot create the window: " + last_glfw_error);
    }
    single_buffered_ = request.needs.single_buffered;
    glfwMakeContextCurrent(window_);
    glfwSetWindowUserPointer(window_, &keys_);
    glfwSetKeyCallback(window_, on_key);  // before ImGui, which chains to it
  }

  ~GlfwBackend() override {
    if (imgui_ready_) {
      ImGui_ImplOpenGL2_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
    glfwTerminate();
    glfwSetErrorCallback(nullptr);
  }

  ProcLoader proc_loader() const override { return glfwGetProcAddress; }

  void run(WindowSession& session, int frames, double time) override {
    if (!imgui_ready_) {  // once per window: a batch runs one window for many renders
      IMGUI_CHECKVERSION();
      ImGui::CreateContext();
      ImGui::GetIO().IniFilename = nullptr;  // leave no imgui.ini behind
      ImGui_ImplGlfw_InitForOpenGL(window_, true);
      ImGui_ImplOpenGL2_Init();
      imgui_ready_ = true;
      load_font();  // the font texture is built at the first panel frame
    }
    bool panel = frames == 0;  // a counted run is a capture: the frame stays as the golden shows it
    bool paused = false;
    int swap_interval = -1;  // not set yet
    PanelState state;
    double clock = glfwGetTime();
    for (int frame = 0; frames == 0 || frame < frames; ++frame) {
      glfwPollEvents();
      const bool closing = glfwWindowShouldClose(window_);
      if (keys_.variant_step != 0) {
        const int n = static_cast<int>(session.variants().size());
        select_variant(session, (session.variant() + keys_.variant_step + n) % n, state.rejected);
      }
      if (keys_.toggle_panel) panel = !panel;
      if (keys_.toggle_pause) paused = !paused;
      const double now = glfwGetTime();
      if (frames == 0 && !paused) time += now - clock;
      clock = now;
      if (session.swap_interval() != swap_interval) {
        swap_interval = session.swap_interval();
        glfwSwapInterval(swap_interval);
      }
      session.draw(time);
      if (closing || frame + 1 == frames) session.capture();
      if (keys_.screenshot) {
        try {
          session.screenshot();
        } catch (const RuntimeError& e) {  // e.g. a folder without write permission: the demo goes on
          state.rejected = e.what();
        }
      }
      keys_ = Keys{};
      if (closing) break;
      const std::string title = title_prefix_ + session.variants()[session.variant()].name;
      if (title != title_) glfwSetWindowTitle(window_, (title_ = title).c_str());
      if (panel) refresh_metrics(session, state, paused);
      clear_panel_column(frame_width_, width_, height_);
      if (panel) {
        ImGui_ImplOpenGL2_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        draw_panel(session, state, frame_width_, height_);
        ImGui::Render();
        ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
        session.check_gl("after the window's panel");
      }
      if (single_buffered_) {
        glFlush();  // a single-buffered window shows what is drawn as it is drawn
      } else {
        glfwSwapBuffers(window_);
      }
    }
  }

 private:
  GLFWwindow* window_ = nullptr;
  bool single_buffered_ = false;
  Keys keys_;
  bool imgui_ready_ = false;
  int frame_width_ = 0, width_ = 0, height_ = 0;  // the frame is frame_width_ x height_ at the left
  std::string title_prefix_, title_;

  // The metrics of the frame on screen, read before the panel is drawn: again when the variant or
  // a parameter changed, and twice a second while it animates; but never more than a tenth of the
  // time, as some metrics compare the frame with an exact CPU render (shading, ssaa).
  static void refresh_metrics(WindowSession& session, PanelState& state, bool paused) {
    std::string shown = std::to_string(session.variant());
    for (const auto& [name, value] : session.params().all()) shown += " " + name + "=" + value;
    const double now = glfwGetTime();
    const bool stale = shown != state.shown || (!paused && now - state.measured_at > 0.5);
    if (!stale || now < state.measure_after) return;
    try {
      state.metrics = session.metrics();
      state.metrics_error.clear();
    } catch (const std::exception& e) {
      state.metrics.clear();
      state.metrics_error = e.what();
    }
    const double done = glfwGetTime();
    state.shown = shown;
    state.measured_at = done;
    state.measure_after = done + 9 * (done - now);
  }

  // DejaVu Sans with Latin-1, spacing modifiers (ˢ), Greek, phonetic extensions (ᵀ), punctuation,
  // super- and subscripts, arrows and maths symbols: every character the variant texts use.
  // Checked with stb_truetype first (Debian's libstb, which ImGui builds its atlas with): ImGui
  // asserts on a file that is no font.
  void load_font() {
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x02B0, 0x02FF, 0x0370, 0x03FF, 0x1D00,
                                     0x1DBF, 0x2000, 0x209F, 0x2190, 0x22FF, 0};
    font_data_ = read_font_file("window backend");
    const auto* data = reinterpret_cast<const unsigned char*>(font_data_.data());
    stbtt_fontinfo info;
    const int offset = font_data_.size() < 12 ? -1 : stbtt_GetFontOffsetForIndex(data, 0);
    if (offset < 0 || !stbtt_InitFont(&info, data, offset)) throw font_error("window backend");
    ImFontConfig config;
    config.FontDataOwnedByAtlas = false;  // font_data_ keeps it
    ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
    if (!atlas.AddFontFromMemoryTTF(font_data_.data(), int(font_data_.size()), kFontPixels, &config, ranges) ||
        !atlas.Build()) {
      throw font_error("window backend");
    }
    ImGui::GetStyle().ScaleAllSizes(kFontPixels / 13);  // ImGui's paddings are made for its 13-pixel font
  }
  std::string font_data_;  // the TrueType file, for ImGui's atlas
};

}  // namespace

}  // namespace cglab

extern "C" cglab::WindowBackend* cglab_create_window_backend(const cglab::ContextRequest* request) {
  return new cglab::GlfwBackend(*request);
}
