#include "accum/accum_buffer.h"

#include <algorithm>
#include <cmath>

#include "backends/gl.h"
#include "core/errors.h"
#include "toolkit/saved_state.h"
#include "toolkit/shader.h"

namespace cglab::accum {

namespace {

// The context's own entries while a guard or the emulation stands in for them.
PFNGLACCUMPROC g_context_accum = nullptr;
PFNGLCLEARACCUMPROC g_context_clear_accum = nullptr;
PFNGLCLEARPROC g_context_clear = nullptr;
Emulation* g_emulation = nullptr;

// GL has no call that raises an error on purpose; each of these is defined to set exactly that
// error and change nothing else, so glGetError reports it as it would for the real glAccum.
void raise_gl_error(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: glEnable(GL_NONE); break;
    case GL_INVALID_VALUE: glLineWidth(0.0f); break;
    default: glEnd(); break;  // GL_INVALID_OPERATION: glEnd without glBegin
  }
}

bool known_op(GLenum op) { return op == GL_ACCUM || op == GL_LOAD || op == GL_ADD || op == GL_MULT || op == GL_RETURN; }

void GLAD_API_PTR guarded_accum(GLenum op, GLfloat value) {
  if (!std::isfinite(value)) return raise_gl_error(GL_INVALID_VALUE);
  g_context_accum(op, value);
}

void GLAD_API_PTR emulated_accum(GLenum op, GLfloat value);
void GLAD_API_PTR emulated_clear_accum(GLfloat r, GLfloat g, GLfloat b, GLfloat a);
void GLAD_API_PTR emulated_clear(GLbitfield mask);

bool entries_are(PFNGLACCUMPROC accum) { return glad_glAccum == accum; }

// Whether the window's draw buffer stores sRGB-encoded colour. Mesa 22.3's glAccum then decodes
// on GL_ACCUM/GL_LOAD and encodes on GL_RETURN although GL_FRAMEBUFFER_SRGB is off (measured on
// the sRGB-capable GLX visuals of Xvfb: glClearAccum(0.25) returns as 137, not 64).
bool srgb_draw_buffer() {
  GLint buffer = GL_BACK;
  glGetIntegerv(GL_DRAW_BUFFER, &buffer);
  const GLenum attachment = buffer == GL_FRONT ? GL_FRONT_LEFT : buffer == GL_BACK ? GL_BACK_LEFT : GLenum(buffer);
  GLint encoding = GL_LINEAR;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
                                        &encoding);
  return encoding == GL_SRGB;
}

}  // namespace

class Emulation {
 public:
  Emulation(int width, int height) : width_(width), height_(height) {
    if (!GLAD_GL_VERSION_3_0)
      throw RuntimeError("the accumulation emulation needs OpenGL 3.0 (float framebuffer objects)");
    scaled_ = load_program("accum_emulation.vert", "accum_scaled.frag");
    constant_ = load_program("accum_emulation.vert", "accum_constant.frag");
    GLint previous_texture = 0, previous_draw = 0, previous_program = 0, previous_pack = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous_texture);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_draw);
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous_program);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &previous_pack);
    const bool complete =
        make_target(GL_RGBA32F, accum_, accum_texture_) && make_target(GL_RGBA8, colour_, colour_texture_);
    glGenBuffers(1, &copy_buffer_);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, copy_buffer_);
    glBufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(width_) * height_ * 4, nullptr, GL_STREAM_COPY);
    for (GLuint program : {scaled_, constant_}) {
      glUseProgram(program);
      factor_[program == scaled_] = glGetUniformLocation(program, "factor");
    }
    glUseProgram(scaled_);
    glUniform1i(glGetUniformLocation(scaled_, "source"), 0);
    glUniform2f(glGetUniformLocation(scaled_, "texel_size"), 1.0f / float(width_), 1.0f / float(height_));
    glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(previous_pack));
    glUseProgram(GLuint(previous_program));
    glBindTexture(GL_TEXTURE_2D, GLuint(previous_texture));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous_draw));
    if (!complete) {
      release();
      throw RuntimeError("the accumulation emulation's GL_RGBA32F framebuffer object is incomplete in this context");
    }
  }
  ~Emulation() { release(); }

  int width() const { return width_; }
  int height() const { return height_; }

  void clear_value(const GLfloat rgba[4]) {
    for (int i = 0; i < 4; ++i) clear_[i] = std::clamp(rgba[i], -1.0f, 1.0f);
  }

  // glClear(GL_ACCUM_BUFFER_BIT): the clear value into the scissor box; colour masks do not apply.
  void clear() {
    Bracket bracket;
    if (!bracket.on_window()) return;  // a framebuffer object has no accumulation buffer to clear
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, accum_);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(clear_[0], clear_[1], clear_[2], clear_[3]);
    g_context_clear(GL_COLOR_BUFFER_BIT);
  }

  // One operation as one quad over the window (the scissor box clips it):
  //   ACCUM  f·copy, blended (ONE, ONE)       LOAD  f·copy, not blended
  //   ADD    f, blended (ONE, ONE)            MULT  f, blended (ZERO, SRC_COLOR) = f·Cacc
  //   RETURN f·Cacc into the window's draw buffers, not blended
  // where copy is the read buffer, copied through a pixel buffer object into an RGBA8 texture.
  void operate(GLenum op, GLfloat f) {
    if (!known_op(op)) return raise_gl_error(GL_INVALID_ENUM);
    if (!std::isfinite(f)) return raise_gl_error(GL_INVALID_VALUE);
    Bracket bracket;
    if (!bracket.on_window()) return raise_gl_error(GL_INVALID_OPERATION);  // like glAccum with an FBO bound
    glViewport(0, 0, width_, height_);
    const bool scaled = op == GL_ACCUM || op == GL_LOAD || op == GL_RETURN;
    glUseProgram(scaled ? scaled_ : constant_);
    glUniform4f(factor_[scaled], f, f, f, f);
    if (op == GL_ACCUM || op == GL_LOAD) copy_read_buffer();
    if (op == GL_RETURN) {  // into the window's draw buffers, through their colour mask
      glBindTexture(GL_TEXTURE_2D, accum_texture_);
      glRectf(-1, -1, 1, 1);
      return;
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, accum_);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);  // colour masks do not apply to the accumulation buffer
    glBindTexture(GL_TEXTURE_2D, colour_texture_);    // never the texture being drawn into
    if (op != GL_LOAD) {
      glEnable(GL_BLEND);
      glBlendEquation(GL_FUNC_ADD);
      if (op == GL_MULT) {
        glBlendFunc(GL_ZERO, GL_SRC_COLOR);
      } else {
        glBlendFunc(GL_ONE, GL_ONE);
      }
    }
    glRectf(-1, -1, 1, 1);
  }

 private:
  // Saves what an operation changes and restores it at the end: bindings by hand, the rest on the
  // attribute stacks (SavedState, which also keeps a pending glColor from being lost).
  class Bracket {
   public:
    Bracket()
        : saved_(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_VIEWPORT_BIT | GL_POLYGON_BIT, GL_CLIENT_PIXEL_STORE_BIT) {
      glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
      glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
      glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
      glGetIntegerv(GL_ACTIVE_TEXTURE, &active_);
      glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack_);
      glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpack_);
      glActiveTexture(GL_TEXTURE0);
      glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture_);
      // Only the scissor test, the colour mask and dithering act on glAccum; the rest goes off.
      for (GLenum cap : {GL_ALPHA_TEST, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_BLEND, GL_COLOR_LOGIC_OP, GL_CULL_FACE,
                         GL_POLYGON_STIPPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
                         GL_CLIP_DISTANCE0, GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2, GL_CLIP_DISTANCE3, GL_CLIP_DISTANCE4,
                         GL_CLIP_DISTANCE5, GL_FRAMEBUFFER_SRGB}) {
        glDisable(cap);
      }
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_FALSE);
    }
    ~Bracket() {
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_));
      glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_));
      glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(pack_));
      glBindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(unpack_));
      glUseProgram(GLuint(program_));
      glBindTexture(GL_TEXTURE_2D, GLuint(texture_));
      glActiveTexture(GLenum(active_));
    }
    bool on_window() const { return draw_ == 0 && read_ == 0; }

   private:
    SavedState saved_;  // popped after the bindings are back (members go last)
    GLint draw_ = 0, read_ = 0, program_ = 0, active_ = 0, texture_ = 0, pack_ = 0, unpack_ = 0;
  };

  // The read buffer into colour_texture_, through the pixel buffer object: on llvmpipe two
  // memory copies, cheaper than glCopyTexSubImage2D or glBlitFramebuffer (a textured draw each),
  // and on a GPU no wait for the CPU. The pixel store state is the default inside the bracket.
  void copy_read_buffer() {
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, copy_buffer_);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, copy_buffer_);
    glBindTexture(GL_TEXTURE_2D, colour_texture_);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  }

  // A texture of the frame's size as the colour attachment of a new framebuffer object; false
  // when the framebuffer object is incomplete.
  bool make_target(GLenum format, GLuint& framebuffer, GLuint& texture) {
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const GLenum type = format == GL_RGBA32F ? GL_FLOAT : GL_UNSIGNED_BYTE;
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), width_, height_, 0, GL_RGBA, type, nullptr);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    return glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }

  void release() {
    glDeleteFramebuffers(1, &accum_);
    glDeleteFramebuffers(1, &colour_);
    glDeleteTextures(1, &accum_texture_);
    glDeleteTextures(1, &colour_texture_);
    glDeleteBuffers(1, &copy_buffer_);
    glDeleteProgram(scaled_);
    glDeleteProgram(constant_);
    accum_ = colour_ = accum_texture_ = colour_texture_ = copy_buffer_ = scaled_ = constant_ = 0;
  }

  int width_, height_;
  GLuint scaled_ = 0, constant_ = 0;        // factor·texture, factor
  GLint factor_[2] = {-1, -1};              // in constant_, in scaled_
  GLuint accum_ = 0, accum_texture_ = 0;    // the accumulation buffer
  GLuint colour_ = 0, colour_texture_ = 0;  // the copy of the read buffer GL_ACCUM and GL_LOAD read
  GLuint copy_buffer_ = 0;                  // the pixel buffer object the copy goes through
  GLfloat clear_[4] = {0, 0, 0, 0};
};

namespace {

void GLAD_API_PTR emulated_accum(GLenum op, GLfloat value) { g_emulation->operate(op, value); }

void GLAD_API_PTR emulated_clear_accum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  const GLfloat rgba[4] = {r, g, b, a};
  g_emulation->clear_value(rgba);
}

void GLAD_API_PTR emulated_clear(GLbitfield mask) {
  if (mask & GL_ACCUM_BUFFER_BIT) g_emulation->clear();
  mask &= ~GLbitfield(GL_ACCUM_BUFFER_BIT);
  if (mask != 0) g_context_clear(mask);
}

}  // namespace

const char* path_name(Path path) {
  switch (path) {
    case Path::native: return "native";
    case Path::emulated: return "emulated";
    default: return "none";
  }
}

ParamSpec path_param() {
  return ParamSpec::choice(
      "accum", "auto", {{"auto", 0}, {"native", 1}, {"emulated", 2}},
      "glAccum: auto = the context's accumulation buffer where it has one (OSMesa, a GLX visual), "
      "else the float32 emulation (EGL); native = insist on the context's; emulated = always emulate");
}

void add_needs(FramebufferNeeds& needs, const ParamValues& params, bool accumulates) {
  if (!accumulates) return;
  const std::string& mode = params.text("accum");
  if (mode == "native") needs.accum_bits = std::max(needs.accum_bits, 16);
  if (mode == "auto") needs.accum_if_offered = true;
}

AccumBuffer::AccumBuffer() = default;

AccumBuffer::~AccumBuffer() { release(); }

void AccumBuffer::release() {
  // Give glad its entries back unless a later glad load already did.
  if (path_ == Path::native && entries_are(guarded_accum)) glad_glAccum = g_context_accum;
  if (path_ == Path::emulated && entries_are(emulated_accum)) {
    glad_glAccum = g_context_accum;
    glad_glClearAccum = g_context_clear_accum;
    glad_glClear = g_context_clear;
  }
  if (g_emulation == emulation_.get()) g_emulation = nullptr;
  emulation_.reset();
  path_ = Path::none;
  bits_ = 0;
}

void AccumBuffer::use(const Frame& frame) {
  const std::string& mode = frame.params.text("accum");
  context_bits_ = frame.framebuffer.accum_bits;
  if (mode == "native" && context_bits_ == 0) {
    throw RuntimeError(
        "accum=native: this context has no accumulation buffer (EGL never has one); use accum=auto or accum=emulated, "
        "or --backend osmesa or window");
  }
  if (context_bits_ > 0 && path_ == Path::none) srgb_ = srgb_draw_buffer();
  if (mode == "native" && srgb_) {
    throw RuntimeError(
        "accum=native: this context's colour buffer is sRGB-encoded and Mesa's glAccum converts it to linear and "
        "back; use accum=auto or accum=emulated");
  }
  const Path wanted = mode == "emulated" || context_bits_ == 0 || srgb_ ? Path::emulated : Path::native;
  const bool installed = entries_are(wanted == Path::native ? guarded_accum : emulated_accum);
  const bool same_size = !emulation_ || (emulation_->width() == frame.width && emulation_->height() == frame.height);
  if (wanted == path_ && installed && same_size) return;
  release();
  if (!entries_are(guarded_accum) && !entries_are(emulated_accum)) {
    g_context_accum = glad_glAccum;
    g_context_clear_accum = glad_glClearAccum;
    g_context_clear = glad_glClear;
  }
  if (wanted == Path::native) {
    glad_glAccum = guarded_accum;
    bits_ = context_bits_;
  } else {
    emulation_ = std::make_unique<Emulation>(frame.width, frame.height);
    g_emulation = emulation_.get();
    glad_glAccum = emulated_accum;
    glad_glClearAccum = emulated_clear_accum;
    glad_glClear = emulated_clear;
    bits_ = 32;
  }
  path_ = wanted;
}

Metrics AccumBuffer::metrics() const {
  return {{"accum_native", path_ == Path::native ? 1.0 : 0.0},
          {"accum_bits", double(bits_)},
          {"accum_context_bits", double(context_bits_)},
          {"accum_context_srgb", srgb_ ? 1.0 : 0.0}};
}

}  // namespace cglab::accum
