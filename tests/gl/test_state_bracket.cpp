// app/state_bracket.h on a real context: whatever a frame changes inside the bracket, and whatever
// it pushes without popping, is as it was after the bracket's scope.
#include <gtest/gtest.h>

#include <array>

#include "app/state_bracket.h"
#include "support/gl_test_context.h"

namespace cglab {
namespace {

std::array<GLfloat, 16> matrix(GLenum name) {
  std::array<GLfloat, 16> m{};
  glGetFloatv(name, m.data());
  return m;
}

// The state the test changes, as read back.
struct Snapshot {
  GLboolean depth_test, blend, stencil_test, lighting, texture_2d_on_unit_2;
  GLint stencil_func, blend_src, program, array_buffer, draw_framebuffer, read_framebuffer, renderbuffer;
  GLint active_texture, client_active_texture, texture_on_unit_3, texture_2d_on_unit_0, pack_alignment;
  GLint matrix_mode, attrib_depth, client_attrib_depth, projection_depth, modelview_depth;
  GLboolean color_mask[4];
  GLfloat clear_color[4];
  std::array<GLfloat, 16> projection, modelview, texture_unit_1;
  GLint viewport[4];

  static Snapshot take() {
    Snapshot s{};
    s.depth_test = glIsEnabled(GL_DEPTH_TEST);
    s.blend = glIsEnabled(GL_BLEND);
    s.stencil_test = glIsEnabled(GL_STENCIL_TEST);
    s.lighting = glIsEnabled(GL_LIGHTING);
    s.stencil_func = gl_integer(GL_STENCIL_FUNC);
    s.blend_src = gl_integer(GL_BLEND_SRC_RGB);
    s.program = gl_integer(GL_CURRENT_PROGRAM);
    s.array_buffer = gl_integer(GL_ARRAY_BUFFER_BINDING);
    s.draw_framebuffer = gl_integer(GL_DRAW_FRAMEBUFFER_BINDING);
    s.read_framebuffer = gl_integer(GL_READ_FRAMEBUFFER_BINDING);
    s.renderbuffer = gl_integer(GL_RENDERBUFFER_BINDING);
    s.active_texture = gl_integer(GL_ACTIVE_TEXTURE);
    s.client_active_texture = gl_integer(GL_CLIENT_ACTIVE_TEXTURE);
    s.pack_alignment = gl_integer(GL_PACK_ALIGNMENT);
    s.matrix_mode = gl_integer(GL_MATRIX_MODE);
    s.attrib_depth = gl_integer(GL_ATTRIB_STACK_DEPTH);
    s.client_attrib_depth = gl_integer(GL_CLIENT_ATTRIB_STACK_DEPTH);
    s.projection_depth = gl_integer(GL_PROJECTION_STACK_DEPTH);
    s.modelview_depth = gl_integer(GL_MODELVIEW_STACK_DEPTH);
    glGetBooleanv(GL_COLOR_WRITEMASK, s.color_mask);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, s.clear_color);
    glGetIntegerv(GL_VIEWPORT, s.viewport);
    s.projection = matrix(GL_PROJECTION_MATRIX);
    s.modelview = matrix(GL_MODELVIEW_MATRIX);
    const GLint active = s.active_texture;
    glActiveTexture(GL_TEXTURE0);
    s.texture_2d_on_unit_0 = gl_integer(GL_TEXTURE_BINDING_2D);
    glActiveTexture(GL_TEXTURE1);
    s.texture_unit_1 = matrix(GL_TEXTURE_MATRIX);
    glActiveTexture(GL_TEXTURE2);
    s.texture_2d_on_unit_2 = glIsEnabled(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE3);
    s.texture_on_unit_3 = gl_integer(GL_TEXTURE_BINDING_2D);
    glActiveTexture(active);
    return s;
  }
};

void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.depth_test, b.depth_test);
  EXPECT_EQ(a.blend, b.blend);
  EXPECT_EQ(a.stencil_test, b.stencil_test);
  EXPECT_EQ(a.lighting, b.lighting);
  EXPECT_EQ(a.texture_2d_on_unit_2, b.texture_2d_on_unit_2);
  EXPECT_EQ(a.stencil_func, b.stencil_func);
  EXPECT_EQ(a.blend_src, b.blend_src);
  EXPECT_EQ(a.program, b.program);
  EXPECT_EQ(a.array_buffer, b.array_buffer);
  EXPECT_EQ(a.draw_framebuffer, b.draw_framebuffer);
  EXPECT_EQ(a.read_framebuffer, b.read_framebuffer);
  EXPECT_EQ(a.renderbuffer, b.renderbuffer);
  EXPECT_EQ(a.active_texture, b.active_texture);
  EXPECT_EQ(a.client_active_texture, b.client_active_texture);
  EXPECT_EQ(a.texture_on_unit_3, b.texture_on_unit_3);
  EXPECT_EQ(a.texture_2d_on_unit_0, b.texture_2d_on_unit_0);
  EXPECT_EQ(a.pack_alignment, b.pack_alignment);
  EXPECT_EQ(a.matrix_mode, b.matrix_mode);
  EXPECT_EQ(a.attrib_depth, b.attrib_depth);
  EXPECT_EQ(a.client_attrib_depth, b.client_attrib_depth);
  EXPECT_EQ(a.projection_depth, b.projection_depth);
  EXPECT_EQ(a.modelview_depth, b.modelview_depth);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.color_mask[i], b.color_mask[i]);
    EXPECT_EQ(a.clear_color[i], b.clear_color[i]);
    EXPECT_EQ(a.viewport[i], b.viewport[i]);
  }
  EXPECT_EQ(a.projection, b.projection);
  EXPECT_EQ(a.modelview, b.modelview);
  EXPECT_EQ(a.texture_unit_1, b.texture_unit_1);
}

GLuint trivial_program() {
  const char* source = "void main() { gl_FragColor = vec4(1.0); }";
  const GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  const GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  glDeleteShader(shader);
  return program;
}

// What a careless draw() does: changes state of every kind and leaves it so.
void change_everything(GLuint program, GLuint buffer, GLuint framebuffer, GLuint renderbuffer, GLuint texture) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 1, 1);
  glEnable(GL_LIGHTING);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glViewport(1, 2, 3, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-2, 2, -2, 2, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glRotatef(30, 0, 0, 1);
  glPushMatrix();  // never popped
  glTranslatef(1, 0, 0);
  glActiveTexture(GL_TEXTURE1);
  glMatrixMode(GL_TEXTURE);
  glScalef(2, 2, 2);
  glActiveTexture(GL_TEXTURE2);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, texture);
  glClientActiveTexture(GL_TEXTURE2);
  glUseProgram(program);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  glPushAttrib(GL_ENABLE_BIT);  // never popped
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glDisable(GL_DEPTH_TEST);
}

TEST(StateBracket, RestoresWhatTheFrameChangedAndPushed) {
  testing::GLTestContext context(32, 32, FramebufferNeeds{.depth_bits = 24, .stencil_bits = 8, .glsl = true});
  const GLuint program = trivial_program();
  GLuint buffer = 0, framebuffer = 0, renderbuffer = 0, texture = 0;
  glGenBuffers(1, &buffer);
  glGenFramebuffers(1, &framebuffer);
  glGenRenderbuffers(1, &renderbuffer);
  glGenTextures(1, &texture);
  // A state to come back to that is not all defaults.
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.5f, 0, 0);
  glMatrixMode(GL_PROJECTION);  // the bracket must come back to this mode, not to GL_MODELVIEW
  glActiveTexture(GL_TEXTURE1);
  const Snapshot before = Snapshot::take();
  {
    const GlStateBracket bracket;
    change_everything(program, buffer, framebuffer, renderbuffer, texture);
    const Snapshot inside = Snapshot::take();
    EXPECT_NE(inside.blend, before.blend);  // the frame did change it
    EXPECT_NE(inside.program, before.program);
    EXPECT_NE(inside.draw_framebuffer, before.draw_framebuffer);
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  expect_same(Snapshot::take(), before);
}

TEST(StateBracket, AnInactiveBracketRestoresNothing) {
  testing::GLTestContext context(8, 8, FramebufferNeeds{});
  {
    const GlStateBracket bracket(false);
    glEnable(GL_BLEND);
  }
  EXPECT_TRUE(glIsEnabled(GL_BLEND));
}

}  // namespace
}  // namespace cglab
