// The real 8-bit stencil buffer, read back with glReadPixels(GL_STENCIL_INDEX), against the CPU
// model of common/stencil_model.h: every glStencilFunc comparison with every glStencilOp action
// in each of its three cases, the value and write masks, and the edges 0 and 255 where INCR and
// DECR saturate but INCR_WRAP and DECR_WRAP wrap.
//
// The sweep gives each stencil state a band of 256 x 2 pixels whose column x starts with stencil
// value x, and draws one quad over it. The band's lower row has depth 1 and its upper row depth
// 0, so at the quad's depth 0.5 (GL_LESS) the lower row passes the depth test (dppass) and the
// upper row fails it (dpfail); the columns decide the stencil test. One frame holds 48 bands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "reference/stencil_model.h"
#include "support/gl_test_context.h"
#include "toolkit/gl_enums.h"
#include "toolkit/readback.h"

namespace {

namespace st = cglab::stencil;

constexpr int kWidth = 256;          // one column per start value
constexpr int kBands = 48;           // stencil states per frame
constexpr int kHeight = 2 * kBands;  // per band: a depth-passing and a depth-failing row

const GLenum kFuncs[] = {GL_NEVER, GL_LESS, GL_LEQUAL, GL_GREATER, GL_GEQUAL, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS};
const GLenum kOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_INCR_WRAP, GL_DECR, GL_DECR_WRAP, GL_INVERT};

std::string describe(const st::State& s) {
  std::ostringstream out;
  out << "glStencilFunc(" << cglab::gl_name(int(s.func)) << ", " << s.ref << ", 0x" << std::hex << int(s.value_mask)
      << ") glStencilMask(0x" << int(s.write_mask) << std::dec << ") glStencilOp(" << cglab::gl_name(int(s.sfail))
      << ", " << cglab::gl_name(int(s.dpfail)) << ", " << cglab::gl_name(int(s.dppass)) << ")";
  return out.str();
}

class StencilOps : public ::testing::Test {
 protected:
  StencilOps() : ctx_(kWidth, kHeight, cglab::FramebufferNeeds{.depth_bits = 24, .stencil_bits = 8}) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kWidth, 0, kHeight, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // fill_columns draws tightly packed rows
    // Depth 1 in the even rows, 0 in the odd rows.
    glClearDepth(1);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glClearDepth(0);
    for (int row = 1; row < kHeight; row += 2) {
      glScissor(0, row, kWidth, 1);
      glClear(GL_DEPTH_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    glClearDepth(1);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  }

  // Column x holds x in every row (glDrawPixels writes the stencil buffer, no test applies).
  static std::vector<std::uint8_t> fill_columns() {
    std::vector<std::uint8_t> start(size_t(kWidth) * kHeight);
    for (size_t i = 0; i < start.size(); ++i) start[i] = std::uint8_t(i % kWidth);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glStencilMask(0xFF);
    glWindowPos2i(0, 0);
    glDrawPixels(kWidth, kHeight, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, start.data());
    return start;
  }

  static std::vector<std::uint8_t> read_stencil() { return cglab::read_stencil(kWidth, kHeight).values; }

  // One quad over band `band` with `s`, depth-tested at 0.5 against the rows' depths.
  static void draw_band(int band, const st::State& s) {
    glEnable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);  // the rows keep their depths
    glStencilFunc(s.func, s.ref, s.value_mask);
    glStencilMask(s.write_mask);
    glStencilOp(s.sfail, s.dpfail, s.dppass);
    glRecti(0, 2 * band, kWidth, 2 * band + 2);
    glStencilMask(0xFF);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
  }

  // Empty when GL agrees with the model at every pixel of every state, else the first disagreement.
  static std::string sweep(const std::vector<st::State>& states) {
    for (size_t first = 0; first < states.size(); first += kBands) {
      const std::vector<std::uint8_t> start = fill_columns();
      const size_t count = std::min(states.size() - first, size_t(kBands));
      for (size_t b = 0; b < count; ++b) draw_band(int(b), states[first + b]);
      const std::vector<std::uint8_t> got = read_stencil();
      for (size_t b = 0; b < count; ++b) {
        const st::State& s = states[first + b];
        for (int row = 0; row < 2; ++row) {
          for (int x = 0; x < kWidth; ++x) {
            const size_t i = (2 * b + row) * kWidth + x;
            const std::uint8_t expected = st::after_fragment(s, start[i], row == 0);
            if (got[i] != expected) {
              std::ostringstream out;
              out << describe(s) << " on stored " << int(start[i]) << (row == 0 ? ", depth passing" : ", depth failing")
                  << ": GL " << int(got[i]) << ", model " << int(expected);
              return out.str();
            }
          }
        }
      }
    }
    return "";
  }

  // A full-screen quad for the edge tests, which look at every pixel alike.
  static void draw_everywhere() { glRecti(0, 0, kWidth, kHeight); }

  cglab::testing::GLTestContext ctx_;
};

TEST_F(StencilOps, StartColumnsHoldTheirValues) {
  const std::vector<std::uint8_t> start = fill_columns();
  EXPECT_EQ(read_stencil(), start);
}

// Each op in each of the three places, beside two others, so a wrong case choice shows.
TEST_F(StencilOps, EveryFuncWithEveryOpInEachCase) {
  std::vector<st::State> states;
  for (GLenum func : kFuncs) {
    for (int i = 0; i < 8; ++i) {
      const GLenum op = kOps[i], a = kOps[(i + 3) % 8], b = kOps[(i + 5) % 8];
      const GLenum triples[3][3] = {{op, a, b}, {b, op, a}, {a, b, op}};
      for (const auto& t : triples) {
        for (int ref : {0, 1, 127, 128, 254, 255}) {
          st::State s;
          s.func = func;
          s.ref = ref;
          s.sfail = t[0];
          s.dpfail = t[1];
          s.dppass = t[2];
          states.push_back(s);
        }
      }
    }
  }
  EXPECT_EQ(sweep(states), "");
}

TEST_F(StencilOps, ValueMaskSelectsTheComparedBitsAndWriteMaskTheWrittenOnes) {
  const std::uint8_t masks[][2] = {{0x0F, 0xFF}, {0xF0, 0xFF}, {0x00, 0xFF}, {0xFF, 0x0F},
                                   {0xFF, 0x00}, {0x55, 0xAA}, {0x81, 0x7E}, {0x01, 0xFE}};
  std::vector<st::State> states;
  for (GLenum func : kFuncs) {
    for (int i = 0; i < 8; ++i) {
      for (const auto& m : masks) {
        for (int ref : {3, 0xA5, 0xFF}) {
          st::State s;
          s.func = func;
          s.ref = ref;
          s.value_mask = m[0];
          s.write_mask = m[1];
          s.sfail = kOps[(i + 2) % 8];
          s.dpfail = kOps[(i + 6) % 8];
          s.dppass = kOps[i];
          states.push_back(s);
        }
      }
    }
  }
  EXPECT_EQ(sweep(states), "");
}

// Start values 0, 1, 254, 255 from glClearStencil, then up to three overlapping quads.
TEST_F(StencilOps, IncrAndDecrSaturateWhileTheWrapOpsWrap) {
  for (int start : {0, 1, 254, 255}) {
    for (GLenum op : {GL_INCR, GL_INCR_WRAP, GL_DECR, GL_DECR_WRAP, GL_INVERT}) {
      glStencilMask(0xFF);
      glClearStencil(start);
      glClear(GL_STENCIL_BUFFER_BIT);
      st::State s;
      s.dppass = op;
      std::uint8_t expected = std::uint8_t(start);
      for (int layer = 1; layer <= 3; ++layer) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 0, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, op);
        draw_everywhere();
        glDisable(GL_STENCIL_TEST);
        expected = st::after_fragment(s, expected, true);
        for (std::uint8_t v : read_stencil()) {
          ASSERT_EQ(int(v), int(expected)) << cglab::gl_name(int(op)) << " from " << start << ", layer " << layer;
        }
      }
    }
  }
  // The edges as numbers, so the model itself is pinned down.
  EXPECT_EQ(st::apply_op(GL_INCR, 255, 0), 255);
  EXPECT_EQ(st::apply_op(GL_INCR_WRAP, 255, 0), 0);
  EXPECT_EQ(st::apply_op(GL_DECR, 0, 0), 0);
  EXPECT_EQ(st::apply_op(GL_DECR_WRAP, 0, 0), 255);
  EXPECT_EQ(st::apply_op(GL_INVERT, 254, 0), 1);
}

// The start value written by a GL_REPLACE pass instead of glClearStencil, as stencil_ops does.
TEST_F(StencilOps, ReplacePassSetsTheStartForIncrementsAcrossTheWrap) {
  for (int start : {0, 254, 255}) {
    for (GLenum op : kOps) {
      glStencilMask(0xFF);
      glClearStencil(0);
      glClear(GL_STENCIL_BUFFER_BIT);
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_ALWAYS, start, 0xFF);
      glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
      draw_everywhere();
      glStencilFunc(GL_ALWAYS, 7, 0xFF);  // REPLACE now writes 7
      glStencilOp(GL_KEEP, GL_KEEP, op);
      draw_everywhere();
      draw_everywhere();
      glDisable(GL_STENCIL_TEST);
      st::State s;
      s.ref = 7;
      s.dppass = op;
      const std::uint8_t expected = st::after_fragment(s, st::after_fragment(s, std::uint8_t(start), true), true);
      for (std::uint8_t v : read_stencil()) {
        ASSERT_EQ(int(v), int(expected)) << cglab::gl_name(int(op)) << " twice from " << start;
      }
    }
  }
}

// Depth complexity: GL_INCR under three overlapping rectangles counts the rectangles per pixel.
TEST_F(StencilOps, IncrCountsOverlappingShapes) {
  glStencilMask(0xFF);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  const int spans[3][2] = {{0, 128}, {64, 192}, {96, 256}};
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  for (const auto& span : spans) glRecti(span[0], 0, span[1], kHeight);
  glDisable(GL_STENCIL_TEST);
  const std::vector<std::uint8_t> got = read_stencil();
  for (int x = 0; x < kWidth; ++x) {
    int covering = 0;
    for (const auto& span : spans) covering += (x >= span[0] && x < span[1]) ? 1 : 0;
    ASSERT_EQ(int(got[x]), covering) << "column " << x;
  }
}

}  // namespace
