// Saves the GL state a frame may change and restores it at the end of its scope, so that whatever
// a demo's draw() leaves behind cannot reach the next frame (the way Dear ImGui's OpenGL2 backend
// and mesa-demos' showbuffer bracket theirs):
//   - the attribute stacks: glPushAttrib(GL_ALL_ATTRIB_BITS), glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS),
//     and the projection and modelview matrices, through toolkit's SavedState (which also keeps
//     Mesa from losing an unflushed glColor to the pop);
//   - the texture matrix of every texture unit;
//   - what those stacks do not hold: the current program, the vertex array object, the buffer
//     bindings (array, element array, pixel pack/unpack), the draw/read framebuffers and the
//     renderbuffer, the active and client-active texture unit and every unit's texture bindings.
// A push the frame left unpopped is popped too: every stack returns to the depth it had.
#pragma once
#include <optional>
#include <vector>

#include "backends/gl.h"
#include "toolkit/saved_state.h"

namespace cglab {

class GlStateBracket {
 public:
  explicit GlStateBracket(bool active = true);  // inactive: saves and restores nothing
  ~GlStateBracket();
  GlStateBracket(const GlStateBracket&) = delete;
  GlStateBracket& operator=(const GlStateBracket&) = delete;

 private:
  struct Binding {
    GLenum target, query;  // e.g. GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D
    GLint name;
  };

  bool active_;
  GLint attrib_depth_ = 0, client_attrib_depth_ = 0;
  std::vector<GLint> matrix_depths_;  // projection, modelview, then each texture unit's
  GLint texture_matrix_units_ = 0;
  GLint program_ = 0, vertex_array_ = 0;
  std::vector<Binding> buffers_;
  GLint draw_framebuffer_ = 0, read_framebuffer_ = 0, renderbuffer_ = 0;
  GLint active_texture_ = GL_TEXTURE0, client_active_texture_ = GL_TEXTURE0;
  std::vector<std::vector<Binding>> unit_textures_;  // per texture unit
  std::optional<SavedState> stacks_;                 // the attribute stacks, projection and modelview
};

}  // namespace cglab
