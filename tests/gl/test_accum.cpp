// glAccum on real read-backs, on both paths of accum/accum_buffer.h: the context's own 16-bit
// buffer (OSMesa) and the float32 emulation (EGL, and OSMesa with accum=emulated), against the
// CPU models of reference/accum_model.h — the lecture's table exactly, and Mesa's truncating,
// wrapping 16-bit buffer as measured — and against each other. Every row of the window starts as
// a colour ramp (red k, green 255 - k, blue 7k mod 256 in column k), so one frame checks 256
// colour values per channel. The accumulation buffer is read back with GL_RETURN at +1 and at -1,
// which shows its positive and its negative part.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "accum/accum_buffer.h"
#include "core/errors.h"
#include "reference/accum_model.h"
#include "support/gl_test_context.h"
#include "toolkit/readback.h"

namespace cglab::accum {
namespace {

constexpr int kWidth = 256, kHeight = 4;
namespace model = cglab::accum_model;

int ramp(int channel, int k) {
  switch (channel) {
    case 0: return k;
    case 1: return 255 - k;
    default: return (7 * k) % 256;
  }
}

struct PathSetup {
  std::string name;     // for the test name
  std::string backend;  // osmesa, egl
  std::string accum;    // the accum parameter
};

void PrintTo(const PathSetup& s, std::ostream* out) { *out << s.name; }

// One context with the accum parameter set, and AccumBuffer in use.
class Accum : public ::testing::TestWithParam<PathSetup> {
 protected:
  void SetUp() override {
    const PathSetup& s = GetParam();
    const auto built = built_backends();
    if (std::find(built.begin(), built.end(), s.backend) == built.end()) GTEST_SKIP() << s.backend << " not built";
    params_.set("accum", s.accum);
    FramebufferNeeds needs;
    add_needs(needs, params_, true);
    context_ = std::make_unique<testing::GLTestContext>(s.backend, kWidth, kHeight, needs);
    accum_.use(Frame{params_, kWidth, kHeight, 0, context_->framebuffer()});
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  void TearDown() override {
    if (context_) {
      EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    }
  }

  bool native() const { return accum_.path() == Path::native; }

  void draw_ramp() {
    std::vector<std::uint8_t> rgba(size_t(kWidth) * kHeight * 4);
    for (int y = 0; y < kHeight; ++y) {
      for (int k = 0; k < kWidth; ++k) {
        std::uint8_t* p = &rgba[(size_t(y) * kWidth + k) * 4];
        for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(ramp(c, k));
        p[3] = 255;
      }
    }
    glWindowPos2i(0, 0);
    glDrawPixels(kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  }

  // The accumulation buffer of row 0 as (RETURN 1) - (RETURN -1), in 1/255: exact for [-1, 1].
  std::vector<int> read_accum(int channel) {
    glAccum(GL_RETURN, 1.0f);
    const Image positive = read_frame(kWidth, kHeight);
    glAccum(GL_RETURN, -1.0f);
    const Image negative = read_frame(kWidth, kHeight);
    std::vector<int> v(kWidth);
    for (int k = 0; k < kWidth; ++k) {
      v[k] = positive.pixel(k, kHeight - 1)[channel] - negative.pixel(k, kHeight - 1)[channel];
    }
    return v;
  }

  ParamValues params_{specs_};
  static inline const std::vector<ParamSpec> specs_ = {path_param()};
  std::unique_ptr<testing::GLTestContext> context_;
  AccumBuffer accum_;
};

// What the model of this path expects row 0 to read back as after `steps` (clear, then ops on the ramp).
struct Step {
  GLenum op;  // GL_NONE: glClearAccum(f) and glClear(GL_ACCUM_BUFFER_BIT)
  float f;
};

// Mesa's buffer: what its model reads back, exactly. The emulation: the table's exact value in
// 1/255 (a read-back rounds it to the nearest integer; exactly halfway may go either way).
double expected(bool native, int channel, int k, const std::vector<Step>& steps) {
  const double colour = model::colour_of(ramp(channel, k));
  if (native) {
    model::Mesa16 m{.acc = 0, .colour = colour};
    for (const Step& s : steps) s.op == GL_NONE ? m.clear(s.f) : m.apply(s.op, s.f);
    return model::channel_of(m.value()) - model::channel_of(-m.value());
  }
  model::Formula m{.acc = 0, .colour = colour};
  for (const Step& s : steps) s.op == GL_NONE ? m.clear(s.f) : m.apply(s.op, s.f);
  return std::clamp(m.acc, -1.0, 1.0) * 255;
}

// 0 for the native model (exact); half an LSB and float32's rounding for the emulation.
double allowed(bool native) { return native ? 0 : 0.5 + 1e-3; }

void run(const std::vector<Step>& steps) {
  for (const Step& s : steps) {
    if (s.op == GL_NONE) {
      glClearAccum(s.f, s.f, s.f, s.f);
      glClear(GL_ACCUM_BUFFER_BIT);
    } else {
      glAccum(s.op, s.f);
    }
  }
}

std::string describe(const std::vector<Step>& steps) {
  std::string d;
  for (const Step& s : steps) {
    const char* name = s.op == GL_NONE    ? "clear"
                       : s.op == GL_ACCUM ? "ACCUM"
                       : s.op == GL_LOAD  ? "LOAD"
                       : s.op == GL_ADD   ? "ADD"
                       : s.op == GL_MULT  ? "MULT"
                                          : "RETURN";
    d += std::string(d.empty() ? "" : ", ") + name + " " + std::to_string(s.f);
  }
  return d;
}

// The lecture's table, each operation on every colour value, with f inside, above and below [0, 1]
// and results that stay within [-1, 1]: the read-back equals the path's model to the last bit.
TEST_P(Accum, EveryOperationEqualsTheTable) {
  const std::vector<std::vector<Step>> cases = {
      {{GL_NONE, 0.0f}, {GL_ACCUM, 0.5f}},
      {{GL_NONE, 0.2f}, {GL_ACCUM, 0.5f}},
      {{GL_NONE, -0.6f}, {GL_ACCUM, 1.0f}},
      {{GL_NONE, 0.5f}, {GL_ACCUM, -0.25f}},
      {{GL_NONE, 0.3f}, {GL_LOAD, 0.75f}},
      {{GL_NONE, 0.0f}, {GL_LOAD, -1.0f}},
      {{GL_NONE, 0.0f}, {GL_LOAD, 0.9f}, {GL_ADD, 0.1f}},
      {{GL_NONE, 0.0f}, {GL_LOAD, 0.5f}, {GL_ADD, -0.7f}},
      {{GL_NONE, 0.0f}, {GL_LOAD, 0.8f}, {GL_MULT, 0.5f}},
      {{GL_NONE, 0.0f}, {GL_LOAD, 0.4f}, {GL_MULT, 2.0f}},
      {{GL_NONE, 0.0f}, {GL_LOAD, 0.6f}, {GL_MULT, -1.5f}},
      {{GL_NONE, -0.25f}, {GL_ADD, 0.5f}, {GL_ACCUM, 0.25f}, {GL_MULT, 0.8f}},
  };
  for (const auto& steps : cases) {
    draw_ramp();
    run(steps);
    for (int c = 0; c < 3; ++c) {
      const std::vector<int> got = read_accum(c);
      draw_ramp();  // read_accum's RETURN overwrote the colour buffer
      for (int k = 0; k < kWidth; ++k) {
        ASSERT_NEAR(got[k], expected(native(), c, k, steps), allowed(native()))
            << describe(steps) << ", channel " << c << ", colour " << ramp(c, k);
      }
    }
  }
}

// RETURN writes f·Cacc clamped to [0, 1] into the colour buffer.
TEST_P(Accum, ReturnScalesAndClamps) {
  for (const float f : {0.5f, 1.0f, 1.5f, 4.0f, -1.0f}) {
    draw_ramp();
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_RETURN, f);
    const Image image = read_frame(kWidth, kHeight);
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kWidth; ++k) {
        model::Mesa16 m{.acc = 0, .colour = model::colour_of(ramp(c, k))};
        m.apply(GL_LOAD, 1.0f);
        m.apply(GL_RETURN, f);
        const double want = native() ? model::channel_of(m.colour) : std::clamp(f * ramp(c, k) / 255.0, 0.0, 1.0) * 255;
        ASSERT_NEAR(image.pixel(k, 0)[c], want, allowed(native())) << "f " << f << ", colour " << ramp(c, k);
      }
    }
  }
}

// glClearAccum clamps its values to [-1, 1] (the GL specification), on both paths.
TEST_P(Accum, ClearValuesAreClampedToPlusMinusOne) {
  for (const float c : {2.0f, -3.0f, 0.5f}) {
    run({{GL_NONE, c}});
    const std::vector<int> got = read_accum(0);
    for (int k = 0; k < kWidth; ++k) ASSERT_NEAR(got[k], 255 * std::clamp(c, -1.0f, 1.0f), 1) << "clear " << c;
  }
}

// n passes of glAccum(GL_ACCUM, 1/n) average n equal images. The emulation returns every colour
// exactly for n up to 1024; Mesa's buffer truncates each term to 1/32767 and comes out low by up
// to n/32767 (255·1024/32767 = 8 LSB at 1024 passes), as its model predicts.
TEST_P(Accum, OneToTenTwentyFourPassesOfOneOverN) {
  int worst = 0;
  for (const int n : {1, 2, 3, 4, 8, 15, 16, 24, 64, 66, 100, 256, 512, 1024}) {
    draw_ramp();
    run({{GL_NONE, 0.0f}});
    for (int i = 0; i < n; ++i) glAccum(GL_ACCUM, 1.0f / float(n));
    glAccum(GL_RETURN, 1.0f);
    const Image image = read_frame(kWidth, kHeight);
    int worst_here = 0;
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kWidth; ++k) {
        const int colour = ramp(c, k), got = image.pixel(k, 0)[c];
        worst_here = std::max(worst_here, std::abs(got - colour));
        if (native()) {
          model::Mesa16 m{.acc = 0, .colour = model::colour_of(colour)};
          for (int i = 0; i < n; ++i) m.apply(GL_ACCUM, 1.0f / float(n));
          m.apply(GL_RETURN, 1.0f);
          ASSERT_EQ(got, model::channel_of(m.colour)) << n << " passes, colour " << colour;
          ASSERT_LE(got, colour) << "truncation only ever loses";
        } else {
          ASSERT_EQ(got, colour) << n << " passes";
        }
      }
    }
    RecordProperty("worst_lsb_at_" + std::to_string(n) + "_passes", worst_here);
    worst = std::max(worst, worst_here);
  }
  RecordProperty("worst_lsb_at_up_to_1024_passes", worst);
  if (native()) {
    EXPECT_EQ(worst, 8) << "Mesa 22.3: 1024 truncated terms lose up to 8 LSB";
  }
}

// Past +1 and below -1 GL leaves the buffer undefined. Mesa's 16-bit buffer wraps around (0.8 + 0.8
// reads back as 1.6 - 2 = -0.4); the emulation keeps 1.6.
TEST_P(Accum, PastPlusOneMesaWrapsAndTheEmulationKeepsTheSum) {
  glClearColor(0.8f, 0.8f, 0.8f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_ACCUM, 1.0f);
  glAccum(GL_RETURN, -1.0f);
  const int negative = read_frame(kWidth, kHeight).pixel(0, 0)[0];
  glAccum(GL_RETURN, 0.5f);
  const int half = read_frame(kWidth, kHeight).pixel(0, 0)[0];
  if (native()) {
    EXPECT_EQ(negative, 102) << "1.6 wrapped to -0.4";
    EXPECT_EQ(half, 0);
  } else {
    EXPECT_EQ(negative, 0);
    EXPECT_EQ(half, 204) << "0.5 · 1.6 = 0.8";
  }
}

// Every operation, the clear included, stays inside the scissor box.
TEST_P(Accum, TheScissorBoxLimitsEveryOperation) {
  glClearColor(0.4f, 0.4f, 0.4f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(64, 0, 64, kHeight);
  glClearAccum(0.2f, 0.2f, 0.2f, 0.2f);
  glClear(GL_ACCUM_BUFFER_BIT);  // 0.2 in columns 64..127
  glScissor(96, 0, 64, kHeight);
  glAccum(GL_ADD, 0.5f);  // +0.5 in columns 96..159
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 144, kHeight);
  glAccum(GL_RETURN, 1.0f);  // columns 144.. stay black
  glDisable(GL_SCISSOR_TEST);
  const Image image = read_frame(kWidth, kHeight);
  for (int x = 0; x < kWidth; ++x) {
    const double acc = x < 64 ? 0.4 : x < 96 ? 0.2 : x < 128 ? 0.7 : x < 160 ? 0.4 + 0.5 : 0.4;
    const int want = x < 144 ? model::channel_of(acc) : 0;
    ASSERT_NEAR(image.pixel(x, 0)[0], want, 1) << "column " << x;
  }
}

// The colour mask acts on GL_RETURN only; the accumulation buffer itself has no mask.
TEST_P(Accum, TheColourMaskActsOnReturnOnly) {
  glClearColor(0.6f, 0.6f, 0.6f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glAccum(GL_LOAD, 1.0f);  // masked colour writes do not stop the load
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.0f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const Image image = read_frame(kWidth, kHeight);
  const std::uint8_t* p = image.pixel(10, 0);
  EXPECT_EQ(p[0], 153);
  EXPECT_EQ(p[1], 26) << "green was masked";
  EXPECT_EQ(p[2], 153);
}

// GL_RETURN is not a fragment of the scene: blending, the depth, stencil and alpha tests do not act on it.
TEST_P(Accum, ReturnIgnoresBlendingAndTheFragmentTests) {
  glClearColor(0.6f, 0.6f, 0.6f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ZERO, GL_ONE);  // as a fragment it would leave the colour buffer alone
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_NEVER, 0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_NEVER);
  glAccum(GL_RETURN, 1.0f);
  glDisable(GL_BLEND);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(read_frame(kWidth, kHeight).pixel(0, 0)[0], 153);
}

// A NaN or infinite f is GL_INVALID_VALUE on both paths (GL leaves it undefined; Mesa would store
// 0 or nothing) and leaves the buffer as it was; an unknown operation is GL_INVALID_ENUM.
TEST_P(Accum, NonFiniteValuesAndUnknownOperationsAreGLErrors) {
  glClearColor(0.4f, 0.4f, 0.4f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (const GLenum op : {GL_ACCUM, GL_LOAD, GL_ADD, GL_MULT, GL_RETURN}) {
    for (const float f : {nan, inf, -inf}) {
      glAccum(op, f);
      EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)) << "op " << op << ", f " << f;
    }
  }
  glAccum(GL_ACCUM_BUFFER_BIT, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(read_accum(0)[0], 102) << "the buffer still holds 0.4";
}

// The accumulation buffer belongs to the window: with a framebuffer object bound glAccum is
// GL_INVALID_OPERATION and leaves it alone; glClear of its bit clears nothing.
TEST_P(Accum, WithAFramebufferObjectBoundItIsInvalidOperation) {
  glClearColor(0.4f, 0.4f, 0.4f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  GLuint texture = 0, framebuffer = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kWidth, kHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glAccum(GL_ADD, 0.5f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glClearAccum(0, 0, 0, 0);
  glClear(GL_ACCUM_BUFFER_BIT);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);
  EXPECT_EQ(read_accum(0)[0], 102) << "the buffer still holds 0.4";
}

// glClear with the accumulation bit and others clears them all; the emulation passes the others on.
TEST_P(Accum, ClearWithOtherBitsClearsThemToo) {
  glClearColor(0.4f, 0.4f, 0.4f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  glClearAccum(0.8f, 0.8f, 0.8f, 0.8f);
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
  EXPECT_EQ(read_frame(kWidth, kHeight).pixel(0, 0)[0], 51);
  EXPECT_EQ(read_accum(0)[0], 204);
}

// The emulation leaves the GL state as it found it.
TEST_P(Accum, OperationsLeaveTheGLStateAsTheyFoundIt) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glViewport(3, 1, 17, 2);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glActiveTexture(GL_TEXTURE1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
  auto snapshot = [] {
    std::vector<GLint> s(24);
    glGetIntegerv(GL_VIEWPORT, &s[0]);
    glGetIntegerv(GL_BLEND_SRC_RGB, &s[4]);
    glGetIntegerv(GL_BLEND_DST_RGB, &s[5]);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s[6]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s[7]);
    glGetIntegerv(GL_CURRENT_PROGRAM, &s[8]);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s[9]);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &s[10]);
    s[11] = glIsEnabled(GL_DEPTH_TEST);
    s[12] = glIsEnabled(GL_BLEND);
    s[13] = glIsEnabled(GL_SCISSOR_TEST);
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    for (int i = 0; i < 4; ++i) s[14 + i] = mask[i];
    GLfloat clear[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    s[18] = GLint(std::lround(clear[0] * 1000)) * 1000 + GLint(std::lround(clear[3] * 1000));
    glGetIntegerv(GL_CLAMP_FRAGMENT_COLOR, &s[19]);
    glGetIntegerv(GL_PACK_ALIGNMENT, &s[20]);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &s[21]);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &s[22]);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &s[23]);
    return s;
  };
  const std::vector<GLint> before = snapshot();
  for (const GLenum op : {GL_ACCUM, GL_LOAD, GL_ADD, GL_MULT, GL_RETURN}) {
    glAccum(op, 0.5f);
    EXPECT_EQ(snapshot(), before) << "after op " << op;
  }
  glClear(GL_ACCUM_BUFFER_BIT);
  EXPECT_EQ(snapshot(), before) << "after the clear";
  glActiveTexture(GL_TEXTURE0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

INSTANTIATE_TEST_SUITE_P(Paths, Accum,
                         ::testing::Values(PathSetup{"native_osmesa", "osmesa", "native"},
                                           PathSetup{"emulated_osmesa", "osmesa", "emulated"},
                                           PathSetup{"emulated_egl", "egl", "emulated"},
                                           PathSetup{"auto_egl", "egl", "auto"}),
                         [](const ::testing::TestParamInfo<PathSetup>& info) { return info.param.name; });

// One context on `backend` with accum=`mode`, AccumBuffer in use, for the tests that compare paths.
struct PathContext {
  PathContext(const std::string& backend, const std::string& mode) {
    params.set("accum", mode);
    FramebufferNeeds needs;
    add_needs(needs, params, true);
    context = std::make_unique<testing::GLTestContext>(backend, kWidth, kHeight, needs);
    accum.use(Frame{params, kWidth, kHeight, 0, context->framebuffer()});
  }
  static inline const std::vector<ParamSpec> specs = {path_param()};
  ParamValues params{specs};
  std::unique_ptr<testing::GLTestContext> context;  // destroyed after accum: its objects go first
  AccumBuffer accum;
};

bool built(const std::string& backend) {
  const auto b = built_backends();
  return std::find(b.begin(), b.end(), backend) != b.end();
}

// The frame after `steps` on the ramp, read back as RETURN 1 and RETURN -1 of every channel.
std::vector<int> run_on(const std::string& backend, const std::string& mode, const std::vector<Step>& steps) {
  PathContext p(backend, mode);
  std::vector<int> out;
  for (const float sign : {1.0f, -1.0f}) {
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<std::uint8_t> rgba(size_t(kWidth) * kHeight * 4, 255);
    for (int y = 0; y < kHeight; ++y) {
      for (int k = 0; k < kWidth; ++k) {
        for (int c = 0; c < 3; ++c) rgba[(size_t(y) * kWidth + k) * 4 + c] = std::uint8_t(ramp(c, k));
      }
    }
    glWindowPos2i(0, 0);
    glDrawPixels(kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    run(steps);
    glAccum(GL_RETURN, sign);
    const Image image = read_frame(kWidth, kHeight);
    out.insert(out.end(), image.rgb.begin(), image.rgb.begin() + kWidth * 3);
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  return out;
}

// Native (OSMesa) and emulated (EGL) side by side on the same values, results inside [-1, 1]:
// they agree within Mesa's precision (1 LSB of the 8-bit read-back) for sequences of every
// operation and for up to 66 passes (the largest Red Book table). The largest difference is
// recorded as a test property (docs/accumulation.md).
TEST(AccumPaths, NativeAndEmulatedAgreeWithinOneLsbInsidePlusMinusOne) {
  if (!built("osmesa") || !built("egl")) GTEST_SKIP() << "needs osmesa and egl";
  std::vector<std::vector<Step>> cases = {
      {{GL_NONE, 0.2f}, {GL_ACCUM, 0.5f}, {GL_MULT, 0.9f}, {GL_ADD, -0.1f}},
      {{GL_NONE, -0.5f}, {GL_ACCUM, 0.75f}, {GL_ACCUM, 0.6f}},
      {{GL_NONE, 0.0f}, {GL_LOAD, 0.3f}, {GL_MULT, 3.0f}, {GL_ADD, 0.05f}},
  };
  for (const int n : {2, 8, 24, 66}) {
    std::vector<Step> passes = {{GL_NONE, 0.0f}};
    for (int i = 0; i < n; ++i) passes.push_back({GL_ACCUM, 1.0f / float(n)});
    cases.push_back(passes);
  }
  int worst = 0;
  for (const auto& steps : cases) {
    const std::vector<int> native = run_on("osmesa", "native", steps);
    const std::vector<int> emulated = run_on("egl", "emulated", steps);
    ASSERT_EQ(native.size(), emulated.size());
    for (size_t i = 0; i < native.size(); ++i) {
      worst = std::max(worst, std::abs(native[i] - emulated[i]));
      ASSERT_LE(std::abs(native[i] - emulated[i]), 1) << describe(steps) << ", value " << i;
    }
  }
  RecordProperty("largest_native_emulated_difference_lsb", worst);
}

// accum=auto takes the context's buffer where there is one (OSMesa) and emulates where not (EGL).
TEST(AccumPaths, AutoIsNativeOnOSMesaAndEmulatedOnEGL) {
  if (built("osmesa")) {
    PathContext p("osmesa", "auto");
    EXPECT_EQ(p.accum.path(), Path::native);
    EXPECT_EQ(p.accum.bits(), 16);
  }
  if (built("egl")) {
    PathContext p("egl", "auto");
    EXPECT_EQ(p.accum.path(), Path::emulated);
    EXPECT_EQ(p.accum.bits(), 32);
  }
}

// accum=native where the context has no accumulation buffer is a runtime error, never a silent emulation.
TEST(AccumPaths, NativeWithoutAnAccumulationBufferIsARuntimeError) {
  if (!built("egl")) GTEST_SKIP() << "needs egl";
  static const std::vector<ParamSpec> specs = {path_param()};
  ParamValues params(specs);
  params.set("accum", "native");
  FramebufferNeeds needs;
  add_needs(needs, params, true);
  EXPECT_EQ(needs.accum_bits, 16);
  EXPECT_THROW(testing::GLTestContext("egl", kWidth, kHeight, needs), RuntimeError) << "EGL refuses the config";
  testing::GLTestContext context("egl", kWidth, kHeight, FramebufferNeeds{});
  AccumBuffer accum;
  EXPECT_THROW(accum.use(Frame{params, kWidth, kHeight, 0, context.framebuffer()}), RuntimeError);
}

// One pass asks for no buffer; auto asks for one where offered, emulated for none.
TEST(AccumPaths, NeedsFollowThePathAndThePassCount) {
  static const std::vector<ParamSpec> specs = {path_param()};
  ParamValues params(specs);
  for (const std::string mode : {"auto", "native", "emulated"}) {
    params.set("accum", mode);
    FramebufferNeeds one_pass;
    add_needs(one_pass, params, false);
    EXPECT_EQ(one_pass, FramebufferNeeds{}) << mode;
    FramebufferNeeds many;
    add_needs(many, params, true);
    EXPECT_EQ(many.accum_if_offered, mode == "auto") << mode;
    EXPECT_EQ(many.accum_bits, mode == "native" ? 16 : 0) << mode;
  }
}

// Once the AccumBuffer goes, glad's entries are the context's own again.
TEST(AccumPaths, TheDestructorGivesGladItsEntriesBack) {
  if (!built("egl")) GTEST_SKIP() << "needs egl";
  testing::GLTestContext context("egl", kWidth, kHeight, FramebufferNeeds{});
  const PFNGLACCUMPROC accum = glad_glAccum;
  const PFNGLCLEARPROC clear = glad_glClear;
  const PFNGLCLEARACCUMPROC clear_accum = glad_glClearAccum;
  {
    static const std::vector<ParamSpec> specs = {path_param()};
    ParamValues params(specs);
    AccumBuffer buffer;
    buffer.use(Frame{params, kWidth, kHeight, 0, context.framebuffer()});
    EXPECT_NE(glad_glAccum, accum);
    EXPECT_NE(glad_glClear, clear);
  }
  EXPECT_EQ(glad_glAccum, accum);
  EXPECT_EQ(glad_glClear, clear);
  EXPECT_EQ(glad_glClearAccum, clear_accum);
  glAccum(GL_LOAD, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)) << "EGL's own glAccum: no accumulation buffer";
}

}  // namespace
}  // namespace cglab::accum
