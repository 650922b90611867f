// toolkit/saved_state.h: what a SavedState scope changes comes back at its end (attribute groups,
// client pixel store, both matrices, the matrix mode), also when scopes nest inside a caller's own
// glPushAttrib — the case where Mesa 22.3 loses an unflushed glColor without the flush.
#include <gtest/gtest.h>

#include "support/gl_state_snapshot.h"
#include "support/gl_test_context.h"
#include "toolkit/saved_state.h"

namespace cglab {
namespace {

float current_red() {
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_COLOR, c);
  return c[0];
}

TEST(SavedState, RestoresWhatTheScopeChanged) {
  const testing::GLTestContext context(8, 8, FramebufferNeeds{});
  testing::set_unusual_state();
  const testing::GLStateSnapshot before;
  {
    const SavedState saved(GL_ALL_ATTRIB_BITS, GL_CLIENT_ALL_ATTRIB_BITS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    glLineWidth(1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  }
  EXPECT_EQ(before.difference(testing::GLStateSnapshot()), "");
}

TEST(SavedState, ANestedScopeKeepsTheCallersColourRestorable) {
  const testing::GLTestContext context(8, 8, FramebufferNeeds{});
  glColor3f(0.25f, 0, 0);
  glPushAttrib(GL_CURRENT_BIT);  // the caller's bracket, e.g. the frame runner's around draw()
  glColor3f(0.5f, 0, 0);         // the demo's colour, not yet flushed to GL's state
  {
    const SavedState saved(GL_LINE_BIT);  // a helper that does not touch the colour
  }
  EXPECT_EQ(current_red(), 0.5f);
  glPopAttrib();
  EXPECT_EQ(current_red(), 0.25f) << "the caller's glPopAttrib restores the colour";
}

}  // namespace
}  // namespace cglab
