// Window backend: a GLFW window with the framebuffer the scene needs, a Dear ImGui panel (OpenGL2
// backend) to change the variant and parameters live, and keys. Built as lib/libcglab_window.so.
//   Esc quit · Right / N next variant · Left / P previous variant · H hide the panel
//   S save a screenshot · Space pause the animation
#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "backends/backend.h"
#include "core/errors.h"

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

// One widget per parameter. A change goes through ParamValues::set (range-checked) and the demo's
// validate(); a combination the demo rejects is undone and its message shown.
void draw_panel(WindowSession& session, std::string& rejected) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::Begin("cglab", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  const auto& variants = session.variants();
  const int current = session.variant();
  if (ImGui::BeginCombo("variant", variants[current].name.c_str())) {
    for (int i = 0; i < static_cast<int>(variants.size()); ++i) {
      if (ImGui::Selectable(variants[i].name.c_str(), i == current)) select_variant(session, i, rejected);
    }
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", variants[session.variant()].meaning.c_str());
  ParamValues& params = session.params();
  auto apply = [&](const std::string& name, const std::string& text) {
    const std::string before = params.text(name);
    try {
      params.set(name, text);
      session.params_changed();
      rejected.clear();
    } catch (const UsageError& e) {
      params.set(name, before);
      rejected = e.what();
    }
  };
  for (const ParamSpec& spec : params.specs()) {
    if (spec.is_choice) {
      const int index = params.choice_index(spec.name);
      if (ImGui::BeginCombo(spec.name.c_str(), spec.choices[index].name.c_str())) {
        for (const Choice& c : spec.choices) {
          if (ImGui::Selectable(c.name.c_str(), c.name == params.text(spec.name))) apply(spec.name, c.name);
        }
        ImGui::EndCombo();
      }
    } else if (spec.integer) {
      int v = params.integer(spec.name);
      if (ImGui::SliderInt(spec.name.c_str(), &v, int(spec.min), int(spec.max))) apply(spec.name, std::to_string(v));
    } else {
      float v = float(params.num(spec.name));
      if (ImGui::SliderFloat(spec.name.c_str(), &v, float(spec.min), float(spec.max))) {
        apply(spec.name, std::to_string(v));
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.meaning.c_str());
  }
  if (!rejected.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", rejected.c_str());
  ImGui::TextDisabled("Esc quit  N/P variant  H panel  S screenshot  Space pause");
  ImGui::End();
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
    window_ = glfwCreateWindow(request.width, request.height, request.title.c_str(), nullptr, nullptr);
    if (!window_ && request.needs.stereo_if_offered) {  // no quad-buffered visual: a mono window
      glfwWindowHint(GLFW_STEREO, GLFW_FALSE);
      window_ = glfwCreateWindow(request.width, request.height, request.title.c_str(), nullptr, nullptr);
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
    }
    bool panel = frames == 0;  // a counted run is a capture: the frame stays as the golden shows it
    bool paused = false;
    int swap_interval = -1;  // not set yet
    double clock = glfwGetTime();
    for (int frame = 0; frames == 0 || frame < frames; ++frame) {
      glfwPollEvents();
      const bool closing = glfwWindowShouldClose(window_);
      if (keys_.variant_step != 0) {
        const int n = static_cast<int>(session.variants().size());
        select_variant(session, (session.variant() + keys_.variant_step + n) % n, rejected_);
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
          rejected_ = e.what();
        }
      }
      keys_ = Keys{};
      if (closing) break;
      if (panel) {
        ImGui_ImplOpenGL2_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        draw_panel(session, rejected_);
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
  std::string rejected_;  // the last panel edit the demo refused
  bool imgui_ready_ = false;
};

}  // namespace

}  // namespace cglab

extern "C" cglab::WindowBackend* cglab_create_window_backend(const cglab::ContextRequest* request) {
  return new cglab::GlfwBackend(*request);
}
