#include "app/state_bracket.h"

namespace cglab {

namespace {

struct Target {
  GLenum target, binding;  // e.g. GL_TEXTURE_2D and GL_TEXTURE_BINDING_2D
  bool available;          // in this context's GL version
};

std::vector<Target> texture_targets() {
  return {{GL_TEXTURE_1D, GL_TEXTURE_BINDING_1D, true},
          {GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D, true},
          {GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D, bool(GLAD_GL_VERSION_1_2)},
          {GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BINDING_CUBE_MAP, bool(GLAD_GL_VERSION_1_3)},
          {GL_TEXTURE_1D_ARRAY, GL_TEXTURE_BINDING_1D_ARRAY, bool(GLAD_GL_VERSION_3_0)},
          {GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BINDING_2D_ARRAY, bool(GLAD_GL_VERSION_3_0)}};
}

std::vector<Target> buffer_targets() {
  return {{GL_ARRAY_BUFFER, GL_ARRAY_BUFFER_BINDING, bool(GLAD_GL_VERSION_1_5)},
          {GL_ELEMENT_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER_BINDING, bool(GLAD_GL_VERSION_1_5)},
          {GL_PIXEL_PACK_BUFFER, GL_PIXEL_PACK_BUFFER_BINDING, bool(GLAD_GL_VERSION_2_1)},
          {GL_PIXEL_UNPACK_BUFFER, GL_PIXEL_UNPACK_BUFFER_BINDING, bool(GLAD_GL_VERSION_2_1)}};
}

// Pops the matrix stack of the current matrix mode down to `depth`.
void pop_matrices_to(GLenum depth_query, GLint depth) {
  for (GLint d = gl_integer(depth_query); d > depth; --d) glPopMatrix();
}

}  // namespace

GlStateBracket::GlStateBracket(bool active) : active_(active) {
  if (!active_) return;
  if (GLAD_GL_VERSION_2_0) program_ = gl_integer(GL_CURRENT_PROGRAM);
  if (GLAD_GL_VERSION_3_0) vertex_array_ = gl_integer(GL_VERTEX_ARRAY_BINDING);
  for (const Target& b : buffer_targets()) {
    if (b.available) buffers_.push_back({b.target, b.binding, gl_integer(b.binding)});
  }
  if (GLAD_GL_VERSION_3_0) {
    draw_framebuffer_ = gl_integer(GL_DRAW_FRAMEBUFFER_BINDING);
    read_framebuffer_ = gl_integer(GL_READ_FRAMEBUFFER_BINDING);
    renderbuffer_ = gl_integer(GL_RENDERBUFFER_BINDING);
  }
  active_texture_ = gl_integer(GL_ACTIVE_TEXTURE);
  client_active_texture_ = gl_integer(GL_CLIENT_ACTIVE_TEXTURE);
  const GLint units =
      GLAD_GL_VERSION_2_0 ? gl_integer(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS) : gl_integer(GL_MAX_TEXTURE_UNITS);
  const std::vector<Target> targets = texture_targets();
  unit_textures_.resize(units);
  for (GLint u = 0; u < units; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    for (const Target& t : targets) {
      if (t.available) unit_textures_[u].push_back({t.target, t.binding, gl_integer(t.binding)});
    }
  }
  glActiveTexture(active_texture_);

  attrib_depth_ = gl_integer(GL_ATTRIB_STACK_DEPTH);
  client_attrib_depth_ = gl_integer(GL_CLIENT_ATTRIB_STACK_DEPTH);
  matrix_depths_.push_back(gl_integer(GL_PROJECTION_STACK_DEPTH));  // read in any matrix mode
  matrix_depths_.push_back(gl_integer(GL_MODELVIEW_STACK_DEPTH));
  // The attribute stacks (also the matrix mode and the active texture unit), projection and modelview.
  stacks_.emplace(GL_ALL_ATTRIB_BITS, GL_CLIENT_ALL_ATTRIB_BITS);
  texture_matrix_units_ = gl_integer(GL_MAX_TEXTURE_COORDS);
  glMatrixMode(GL_TEXTURE);
  for (GLint u = 0; u < texture_matrix_units_; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    matrix_depths_.push_back(gl_integer(GL_TEXTURE_STACK_DEPTH));
    glPushMatrix();
  }
  glActiveTexture(active_texture_);
  glMatrixMode(GL_MODELVIEW);
}

GlStateBracket::~GlStateBracket() {
  if (!active_) return;
  // Bindings first: glPopAttrib restores the draw and read buffers into whichever framebuffer is
  // bound, which must be the one they were saved from.
  if (GLAD_GL_VERSION_2_0) glUseProgram(program_);
  if (GLAD_GL_VERSION_3_0) glBindVertexArray(vertex_array_);
  for (const Binding& b : buffers_) {
    if (gl_integer(b.query) != b.name) glBindBuffer(b.target, b.name);
  }
  if (GLAD_GL_VERSION_3_0) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_framebuffer_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read_framebuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer_);
  }
  for (size_t u = 0; u < unit_textures_.size(); ++u) {
    glActiveTexture(GL_TEXTURE0 + GLenum(u));
    for (const Binding& t : unit_textures_[u]) {
      if (gl_integer(t.query) != t.name) glBindTexture(t.target, t.name);
    }
  }
  // What the frame pushed and left: popped down to the bracket's own level, which SavedState pops.
  glMatrixMode(GL_PROJECTION);
  pop_matrices_to(GL_PROJECTION_STACK_DEPTH, matrix_depths_[0] + 1);
  glMatrixMode(GL_MODELVIEW);
  pop_matrices_to(GL_MODELVIEW_STACK_DEPTH, matrix_depths_[1] + 1);
  glMatrixMode(GL_TEXTURE);
  for (GLint u = 0; u < texture_matrix_units_; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    pop_matrices_to(GL_TEXTURE_STACK_DEPTH, matrix_depths_[2 + u]);
  }
  for (GLint d = gl_integer(GL_CLIENT_ATTRIB_STACK_DEPTH); d > client_attrib_depth_ + 1; --d) glPopClientAttrib();
  for (GLint d = gl_integer(GL_ATTRIB_STACK_DEPTH); d > attrib_depth_ + 1; --d) glPopAttrib();
  stacks_.reset();
  glActiveTexture(active_texture_);
  glClientActiveTexture(client_active_texture_);
}

}  // namespace cglab
