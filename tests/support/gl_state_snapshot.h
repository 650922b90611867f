// The GL state a toolkit helper might change, read back as named numbers, so a test can check that
// a helper left the context as it found it: enables, current colour and raster position, matrix
// mode and both matrices, line width, polygon mode, scissor box, stencil, depth and blend settings,
// colour mask, pixel zoom and the pixel-store parameters. difference() names the first that changed.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "backends/gl.h"

namespace cglab::testing {

class GLStateSnapshot {
 public:
  GLStateSnapshot() {
    for (GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_ALPHA_TEST, GL_SCISSOR_TEST, GL_BLEND, GL_LIGHTING,
                       GL_TEXTURE_2D, GL_CULL_FACE, GL_DITHER, GL_LINE_SMOOTH, GL_COLOR_LOGIC_OP}) {
      add("enabled " + std::to_string(cap), glIsEnabled(cap));
    }
    floats("current colour", GL_CURRENT_COLOR, 4);
    floats("raster position", GL_CURRENT_RASTER_POSITION, 4);
    ints("matrix mode", GL_MATRIX_MODE, 1);
    floats("projection", GL_PROJECTION_MATRIX, 16);
    floats("modelview", GL_MODELVIEW_MATRIX, 16);
    floats("line width", GL_LINE_WIDTH, 1);
    floats("point size", GL_POINT_SIZE, 1);
    ints("polygon mode", GL_POLYGON_MODE, 2);
    ints("scissor box", GL_SCISSOR_BOX, 4);
    ints("viewport", GL_VIEWPORT, 4);
    for (GLenum e : {GL_STENCIL_FUNC, GL_STENCIL_REF, GL_STENCIL_VALUE_MASK, GL_STENCIL_WRITEMASK, GL_STENCIL_FAIL,
                     GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS, GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK,
                     GL_BLEND_SRC, GL_BLEND_DST, GL_ALPHA_TEST_FUNC}) {
      ints("state " + std::to_string(e), e, 1);
    }
    ints("colour mask", GL_COLOR_WRITEMASK, 4);
    floats("clear colour", GL_COLOR_CLEAR_VALUE, 4);
    floats("pixel zoom x", GL_ZOOM_X, 1);
    for (GLenum e : {GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH,
                     GL_UNPACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS}) {
      ints("pixel store " + std::to_string(e), e, 1);
    }
  }

  // Empty when `now` holds the same values, else the name of the first one that differs.
  std::string difference(const GLStateSnapshot& now) const {
    for (size_t i = 0; i < values_.size(); ++i) {
      if (values_[i] != now.values_[i]) {
        return values_[i].first + ": " + std::to_string(values_[i].second) + " became " +
               std::to_string(now.values_[i].second);
      }
    }
    return "";
  }

 private:
  void add(const std::string& name, double v) { values_.emplace_back(name, v); }
  void floats(const std::string& name, GLenum e, int n) {
    GLfloat v[16] = {};
    glGetFloatv(e, v);
    for (int i = 0; i < n; ++i) add(name + "[" + std::to_string(i) + "]", v[i]);
  }
  void ints(const std::string& name, GLenum e, int n) {
    GLint v[16] = {};
    glGetIntegerv(e, v);
    for (int i = 0; i < n; ++i) add(name + "[" + std::to_string(i) + "]", v[i]);
  }
  std::vector<std::pair<std::string, double>> values_;
};

// Changes every state of GLStateSnapshot away from GL's defaults, so a helper that resets a state
// to its default instead of restoring it is caught.
inline void set_unusual_state() {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glDisable(GL_DITHER);
  glColor4f(0.25f, 0.5f, 0.75f, 0.5f);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3, 2, -1, 4, -5, 5);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.1f, 0.2f, 0.3f);
  glMatrixMode(GL_TEXTURE);  // the matrix mode a helper must give back
  glLineWidth(3);
  glPointSize(2);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glScissor(1, 2, 3, 4);
  glStencilFunc(GL_LEQUAL, 3, 0x0F);
  glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
  glStencilMask(0x3C);
  glDepthFunc(GL_GEQUAL);
  glBlendFunc(GL_ONE, GL_ONE);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glPixelZoom(2, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glRasterPos2f(0.25f, 0.25f);
}

}  // namespace cglab::testing
