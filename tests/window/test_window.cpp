// The window backend under Xvfb (ctest wraps it in xvfb-run): the window is wider than the frame
// for the panel beside it, yet the frame read back is exactly --size and the same picture as the
// headless render, also at sizes that are neither square nor the goldens'. The whole window, as
// the X server shows it, has the frame at the left and the opaque panel beside it, and its title
// follows the variant.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <thread>

#include "core/image.h"
#include "process.h"

// Last: Xlib's macros (None, Bool, Status) would break the headers above.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

extern char** environ;

namespace cglab {
namespace {

namespace fs = std::filesystem;

const fs::path kScratch = fs::path(CGLAB_SCRATCH_DIR) / "window";
const std::string kDemo = std::string(CGLAB_BIN_DIR) + "/stencil_mask";
constexpr int kPanelWidth = 460;  // README: the window is 460 pixels wider than the frame

ProcessResult run(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kDemo};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv);
}

Image headless(const std::string& variant, const std::string& size) {
  const std::string png = (kScratch / ("headless-" + variant + "-" + size + ".png")).string();
  const ProcessResult h = run({"--headless", "--variant", variant, "--size", size, "--out", png});
  EXPECT_EQ(h.exit_code, 0) << h.err;
  return read_png(png);
}

TEST(Window, FrameIsExactlySizeAndTheHeadlessPicture) {
  fs::create_directories(kScratch);
  for (const std::string size : {"320x200", "200x320"}) {
    const std::string window_png = (kScratch / ("window-" + size + ".png")).string();
    const ProcessResult w = run({"--backend", "window", "--variant", "color_with_stencil", "--size", size, "--frames",
                                 "3", "--out", window_png});
    ASSERT_EQ(w.exit_code, 0) << w.err;
    const Image window = read_png(window_png), reference = headless("color_with_stencil", size);
    EXPECT_EQ(window.width, reference.width) << size;
    EXPECT_EQ(window.height, reference.height) << size;
    ASSERT_EQ(window.rgb.size(), reference.rgb.size());
    EXPECT_LE(image_error(window, reference).max_lsb, 1) << size;  // llvmpipe in both (docs/tolerances.md)
  }
}

// The panel's font is no TrueType file, a folder, missing or /dev/zero: one line, exit 1, never
// ImGui's assert or a read that does not end.
TEST(Window, BadFontIsOneLineAndExit1) {
  const std::string advice = " (install fonts-dejavu-core, or set CGLAB_FONT to a TrueType file)\n";
  const auto run = [](const std::string& font) {
    return run_process({kDemo, "--backend", "window", "--frames", "1"}, {"CGLAB_FONT=" + font});
  };
  const ProcessResult no_font = run("/etc/passwd");
  EXPECT_EQ(no_font.exit_code, 1) << no_font.err;
  EXPECT_EQ(no_font.err, "stencil_mask: error: window backend: cannot load the font /etc/passwd" + advice);
  for (const std::string font : {"/", "/nonexistent.ttf", "/dev/zero"}) {
    const ProcessResult r = run(font);
    EXPECT_EQ(r.exit_code, 1) << font << ": " << r.err;
    EXPECT_EQ(r.err.rfind("stencil_mask: error: window backend: cannot read " + font + ": ", 0), 0u) << r.err;
    EXPECT_TRUE(r.err.ends_with(advice)) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// A demo running in its window until closed, and the X server's view of that window.
class LiveWindow {
 public:
  explicit LiveWindow(const std::vector<std::string>& args) {
    display_ = XOpenDisplay(nullptr);
    if (!display_) throw std::runtime_error("no X display (run under xvfb-run)");
    std::vector<std::string> strings = {kDemo, "--backend", "window"};
    strings.insert(strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, kDemo.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
      throw std::runtime_error("cannot start " + kDemo);
    }
  }
  ~LiveWindow() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    XCloseDisplay(display_);
  }

  // The top-level window whose title starts with `prefix`, waiting while the demo starts (a
  // loaded machine takes seconds); its title in `title`. 0 when none appears.
  Window find(const std::string& prefix, std::string& title) {
    for (int attempt = 0; attempt < 1200; ++attempt) {
      Window root_return, parent, *children = nullptr;
      unsigned count = 0;
      XQueryTree(display_, DefaultRootWindow(display_), &root_return, &parent, &children, &count);
      Window found = 0;
      for (unsigned i = 0; i < count && !found; ++i) {
        char* name = nullptr;
        if (XFetchName(display_, children[i], &name) && name) {
          if (std::string(name).rfind(prefix, 0) == 0) {
            found = children[i];
            title = name;
          }
          XFree(name);
        }
      }
      if (children) XFree(children);
      if (found) return found;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return 0;
  }

  // The window's pixels as shown; empty while it is not mapped yet.
  Image grab(Window window) {
    XWindowAttributes a;
    XGetWindowAttributes(display_, window, &a);
    if (a.map_state != IsViewable) return {};
    XImage* x = XGetImage(display_, window, 0, 0, a.width, a.height, AllPlanes, ZPixmap);
    Image image{a.width, a.height, std::vector<std::uint8_t>(std::size_t(a.width) * a.height * 3)};
    for (int y = 0; y < a.height; ++y) {
      for (int x0 = 0; x0 < a.width; ++x0) {
        const unsigned long p = XGetPixel(x, x0, y);
        std::uint8_t* rgb = image.pixel(x0, y);
        rgb[0] = (p >> 16) & 0xff;  // Xvfb's 24-bit TrueColor visual
        rgb[1] = (p >> 8) & 0xff;
        rgb[2] = p & 0xff;
      }
    }
    XDestroyImage(x);
    return image;
  }

  void press(Window window, KeySym key) {
    XKeyEvent e{};
    e.display = display_;
    e.window = window;
    e.root = DefaultRootWindow(display_);
    e.same_screen = True;
    e.keycode = XKeysymToKeycode(display_, key);
    for (int type : {KeyPress, KeyRelease}) {
      e.type = type;
      XSendEvent(display_, window, True, type == KeyPress ? KeyPressMask : KeyReleaseMask,
                 reinterpret_cast<XEvent*>(&e));
    }
    XFlush(display_);
  }

  // Asks the window to close, as a window manager's close button does; the demo's exit code.
  int close(Window window) {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.window = window;
    e.xclient.message_type = XInternAtom(display_, "WM_PROTOCOLS", False);
    e.xclient.format = 32;
    e.xclient.data.l[0] = long(XInternAtom(display_, "WM_DELETE_WINDOW", False));
    XSendEvent(display_, window, False, NoEventMask, &e);
    XFlush(display_);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = 0;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  Display* display_ = nullptr;
  pid_t pid_ = 0;
};

// The part of `image` at x0.. of the given size.
Image crop(const Image& image, int x0, int width) {
  Image part{width, image.height, std::vector<std::uint8_t>(std::size_t(width) * image.height * 3)};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < width; ++x) std::copy_n(image.pixel(x0 + x, y), 3, part.pixel(x, y));
  }
  return part;
}

TEST(Window, PanelBesideTheFrameAndTitleFollowsTheVariant) {
  fs::create_directories(kScratch);
  const Image reference = headless("color_with_stencil", "320x200");
  LiveWindow live({"--variant", "color_with_stencil", "--size", "320x200"});
  std::string title;
  const Window window = live.find("cglab stencil_mask/", title);
  ASSERT_NE(window, 0u) << "no window of stencil_mask appeared";
  EXPECT_EQ(title, "cglab stencil_mask/color_with_stencil");
  // Frames keep coming; wait until the panel is drawn beside a frame.
  Image shown;
  for (int attempt = 0; attempt < 600; ++attempt) {
    shown = live.grab(window);
    if (shown.width == 320 + kPanelWidth && shown.height == 200 &&
        image_error(crop(shown, 0, 320), reference).max_lsb <= 1 && shown.pixel(320 + kPanelWidth / 2, 5)[0] > 0)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  write_png_atomic(shown, (kScratch / "whole-window.png").string());  // to look at
  ASSERT_EQ(shown.width, 320 + kPanelWidth);
  ASSERT_EQ(shown.height, 200);
  EXPECT_LE(image_error(crop(shown, 0, 320), reference).max_lsb, 1) << "the panel covers the frame";
  // Opaque: the column beside the frame is the panel's background with its text on it, none of
  // the demo's black clear shows through.
  std::map<int, int> colours;
  int bright = 0;
  for (int y = 0; y < shown.height; ++y) {
    for (int x = 320; x < shown.width; ++x) {
      const std::uint8_t* p = shown.pixel(x, y);
      ++colours[p[0] << 16 | p[1] << 8 | p[2]];
      bright += p[0] > 128;
    }
  }
  const auto background = std::max_element(colours.begin(), colours.end(),
                                           [](const auto& a, const auto& b) { return a.second < b.second; });
  EXPECT_NE(background->first, 0) << "the panel's most common colour is the demo's black";
  EXPECT_EQ(colours.count(0), 0u) << "black pixels of the demo's clear in the panel column";
  EXPECT_GT(bright, 500) << "no text in the panel";

  live.press(window, XK_n);  // the next variant: the first, after the last
  std::string next;
  for (int attempt = 0; attempt < 600 && next != "cglab stencil_mask/color_without_stencil"; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    live.find("cglab stencil_mask/", next);
  }
  EXPECT_EQ(next, "cglab stencil_mask/color_without_stencil");
  EXPECT_EQ(live.close(window), 0);
}

}  // namespace
}  // namespace cglab
