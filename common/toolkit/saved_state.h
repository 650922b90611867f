// A scope that leaves the GL state as it found it, the way mesa-demos' showbuffer and Dear ImGui's
// OpenGL2 backend do: glPushAttrib of the named groups (always with GL_TRANSFORM_BIT, so the matrix
// mode comes back too), glPushClientAttrib of the named client groups, and both matrix stacks. The
// destructor pops all of it in reverse. Toolkit helpers that change state for a drawing of their own
// (the stencil view, plots, drawing pixels back) open one; a demo's draw() does not need to.
//
// Before each push and each pop it flushes the current vertex attributes (a GL_CURRENT_COLOR query
// does): measured on Mesa 22.3, a glColor/glNormal not yet flushed when a nested push/pop pair runs
// is lost to the enclosing glPopAttrib(GL_CURRENT_BIT), so the colour of a demo would leak past
// the frame runner's bracket around draw().
#pragma once
#include "backends/gl.h"

namespace cglab {

class SavedState {
 public:
  explicit SavedState(GLbitfield attrib_bits, GLbitfield client_attrib_bits = 0) : client_(client_attrib_bits != 0) {
    flush_current();
    glPushAttrib(attrib_bits | GL_TRANSFORM_BIT);
    if (client_) glPushClientAttrib(client_attrib_bits);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
  }
  ~SavedState() {
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    if (client_) glPopClientAttrib();
    flush_current();
    glPopAttrib();
  }
  SavedState(const SavedState&) = delete;
  SavedState& operator=(const SavedState&) = delete;

 private:
  static void flush_current() {
    GLfloat colour[4];
    glGetFloatv(GL_CURRENT_COLOR, colour);
  }
  bool client_;
};

}  // namespace cglab
