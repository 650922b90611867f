// The per-pixel Phong-shading program (shaders/phong.*) against the CPU reference, pixel by pixel,
// reading the same glLight/glMaterial state as fixed-function GL: on the pixel-centre grid of
// tests/lighting_scene.h (every pixel sees exactly one vertex's position and normal) and on a
// finely tessellated sphere away from its silhouette. The program renders into a float colour
// buffer, so a NaN in its output would show. And a broken shader is a one-line runtime error.
#include <gtest/gtest.h>
#include <limits.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "core/errors.h"
#include "geometry/mesh.h"
#include "lighting/gl_state.h"
#include "lighting/phong_shader.h"
#include "support/gl_test_context.h"
#include "support/lighting_scene.h"
#include "toolkit/readback.h"
#include "toolkit/shader.h"

namespace cglab {
namespace {

using lighting::Light;
using lighting::LightingState;
using lighting::SpecularTerm;
using namespace cglab::testing;

constexpr int kSize = 64;

constexpr int kTolerance = 2;

FramebufferNeeds with_glsl() {
  FramebufferNeeds needs;
  needs.glsl = true;
  needs.depth_bits = 24;
  return needs;
}

// A float RGBA colour buffer: the shader's output before any 8-bit conversion.
class FloatTarget {
 public:
  FloatTarget(int width, int height) : width_(width), height_(height) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  }
  ~FloatTarget() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
  }
  // The frame as 8-bit RGB (rows top first); counts the NaN and infinite channels it met.
  Image read(int& non_finite) const {
    std::vector<GLfloat> rgba(size_t(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
    Image image;
    image.width = width_;
    image.height = height_;
    image.rgb.resize(size_t(width_) * height_ * 3);
    non_finite = 0;
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const GLfloat* p = &rgba[(size_t(height_ - 1 - y) * width_ + x) * 4];
        for (int c = 0; c < 3; ++c) {
          if (!std::isfinite(p[c])) ++non_finite;
          image.pixel(x, y)[c] = std::uint8_t(std::lround(std::clamp(p[c], 0.0f, 1.0f) * 255));
        }
      }
    }
    return image;
  }

 private:
  int width_, height_;
  GLuint texture_ = 0, framebuffer_ = 0;
};

struct ShadedGrid {
  GLTestContext context{kSize, kSize, with_glsl()};
  PhongShader shader;
  FloatTarget target{kSize, kSize};

  // The scene on the pixel grid through the shader; `scale` scales the whole scene (huge/tiny).
  Image render(const LightingState& state, const NormalField& normal, bool back_faces = false,
               const ColourField& colour = nullptr, double scale = 1) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-scale, scale, -scale, scale, 0.5 * scale, 10 * scale);
    apply_lighting_state(state);
    glScaled(scale, scale, scale);
    shader.use(state.specular_term);
    glFrontFace(back_faces ? GL_CW : GL_CCW);
    draw_pixel_grid(kSize, kSize, normal, colour);
    glFrontFace(GL_CCW);
    glUseProgram(0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    int non_finite = 0;
    Image frame = target.read(non_finite);
    EXPECT_EQ(non_finite, 0) << "NaN or infinity in the shader's output";
    return frame;
  }
};

// The reference sees the scene at scale 1: lighting directions do not change with the scale.
LightingState scaled_lights(LightingState s, double scale) {
  for (Light& l : s.lights) {
    if (l.position.w != 0) l.position = glm::dvec4(glm::dvec3(l.position) * scale / l.position.w, 1);
  }
  return s;
}

void expect_matches(const Image& frame, const LightingState& state, const NormalField& normal,
                    bool front_facing = true) {
  const GridError e = compare_grid(frame, state, normal, front_facing);
  EXPECT_LE(e.max_lsb, kTolerance) << e.describe();
}

class PhongShaderBothTerms : public ::testing::TestWithParam<SpecularTerm> {};

TEST_P(PhongShaderBothTerms, LightTypesMatchTheReference) {
  ShadedGrid grid;
  std::vector<LightingState> cases;
  cases.push_back(one_light({1, 1, 2, 0}, GetParam()));
  LightingState local = one_light({0.4, 0.5, -1.2, 1}, GetParam());
  local.model.local_viewer = true;
  cases.push_back(local);
  LightingState attenuated = one_light({-0.3, 0.2, -1.0, 1}, GetParam());
  attenuated.lights[0].diffuse = {2.5, 2.0, 1.5, 1};
  attenuated.lights[0].constant_attenuation = 0.4;
  attenuated.lights[0].linear_attenuation = 0.6;
  attenuated.lights[0].quadratic_attenuation = 1.5;
  cases.push_back(attenuated);
  LightingState spot = one_light({0.13, -0.07, 0, 1}, GetParam());
  spot.lights[0].spot_direction = {0.2, 0.1, -1};
  spot.lights[0].spot_cutoff = 25;
  spot.lights[0].spot_exponent = 12;
  cases.push_back(spot);
  LightingState eight = one_light({0, 0, 1, 0}, GetParam());
  enable_eight_lights(eight);
  cases.push_back(eight);
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    expect_matches(grid.render(cases[i], domed_normal), cases[i], domed_normal);
  }
}

TEST_P(PhongShaderBothTerms, TwoSidedAndOneSidedBackFaces) {
  ShadedGrid grid;
  LightingState s = one_light({-0.5, 0.3, -3.5, 1}, GetParam());
  s.model.two_side = true;
  s.back.diffuse = {0.9, 0.4, 0.1, 1};
  s.back.specular = {1, 1, 1, 1};
  s.back.shininess = 10;
  s.back.emission = {0.0, 0.05, 0.1, 1};
  expect_matches(grid.render(s, domed_normal, true), s, domed_normal, false);
  s.model.two_side = false;
  s.lights[0].position = {0.5, 0.3, 1.5, 1};
  expect_matches(grid.render(s, domed_normal, true), s, domed_normal, false);
}

TEST_P(PhongShaderBothTerms, ColorMaterialTracksGlColor) {
  ShadedGrid grid;
  const LightingState s = one_light({1, 0.5, 2, 0}, GetParam());
  const GridError e =
      color_material_error(s, [&](const ColourField& colour) { return grid.render(s, domed_normal, false, colour); });
  EXPECT_LE(e.max_lsb, kTolerance) << e.describe();
}

// The degenerate cases of lighting_model.h: the shader agrees with the reference and gives no NaN.
TEST_P(PhongShaderBothTerms, DegenerateInput) {
  ShadedGrid grid;
  for (double shininess : {0.0, 128.0}) {
    for (double cutoff : {0.0, 90.0, 180.0}) {
      LightingState s = one_light({0.013, -0.011, -1, 1}, GetParam());
      s.front.shininess = shininess;
      s.lights[0].spot_direction = {0.1, 0, -1};
      s.lights[0].spot_cutoff = cutoff;
      s.lights[0].spot_exponent = shininess;
      SCOPED_TRACE("shininess " + std::to_string(shininess) + " cutoff " + std::to_string(cutoff));
      expect_matches(grid.render(s, domed_normal), s, domed_normal);
    }
  }
  const NormalField zero = [](const glm::dvec2&) { return glm::dvec3(0); };
  LightingState lit = one_light({0.5, 1, 2, 0}, GetParam());
  lit.lights[0].ambient = {0.2, 0.1, 0.0, 1};
  expect_matches(grid.render(lit, zero), lit, zero);
  // Non-unit normals: the shader always normalizes (interpolated normals are shorter than 1).
  const NormalField long_normal = [](const glm::dvec2& p) { return 3.0 * domed_normal(p); };
  expect_matches(grid.render(lit, long_normal), lit, domed_normal);
  // A light exactly on the surface, at a pixel centre: with kc = 1, and with kc = 0 (denominator 0).
  const glm::dvec2 c = pixel_centre(20, 40, kSize, kSize);
  LightingState on = one_light({c.x, c.y, kGridZ, 1}, GetParam());
  on.lights[0].ambient = {0.3, 0.2, 0.1, 1};
  const NormalField tilted = [](const glm::dvec2& p) { return glm::normalize(glm::dvec3(-0.7 * p, 1)); };
  expect_matches(grid.render(on, tilted), on, tilted);
  on.lights[0].constant_attenuation = 0;
  on.lights[0].linear_attenuation = 1;
  expect_matches(grid.render(on, tilted), on, tilted);
}

// Fixed-function GL loses these (|VP|^2 overflows or underflows float: Mesa renders them unlit);
// the shader normalizes by the largest component first and shows the scene as at scale 1.
TEST_P(PhongShaderBothTerms, HugeAndTinyScenes) {
  ShadedGrid grid;
  LightingState s = one_light({0.3, 0.2, -1, 1}, GetParam());
  s.model.local_viewer = true;
  for (double scale : {1e25, 1e-25}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    const Image frame = grid.render(scaled_lights(s, scale), domed_normal, false, nullptr, scale);
    expect_matches(frame, s, domed_normal);
  }
}

INSTANTIATE_TEST_SUITE_P(Terms, PhongShaderBothTerms, ::testing::Values(SpecularTerm::blinn, SpecularTerm::phong),
                         [](const ::testing::TestParamInfo<SpecularTerm>& info) {
                           return info.param == SpecularTerm::blinn ? "blinn" : "phong";
                         });

// The two terms really differ, and the shader's Blinn term is fixed-function GL's.
TEST(PhongShader, PhongAndBlinnTermsDiffer) {
  ShadedGrid grid;
  const LightingState blinn = one_light({1, 1, 2, 0}, SpecularTerm::blinn);
  LightingState phong = blinn;
  phong.specular_term = SpecularTerm::phong;
  EXPECT_GT(compare_grid(grid.render(phong, domed_normal), blinn, domed_normal).max_lsb, 20);
}

// A sphere of 128 x 64 quads under the orthographic view, drawn as a demo draws it: per-pixel
// lighting matches the exact sphere's reference away from the silhouette.
TEST(PhongShader, TessellatedSphereMatchesTheReferenceAwayFromTheSilhouette) {
  GLTestContext context(128, 128, with_glsl());
  PhongShader shader;
  LightingState s = one_light({-0.5, 0.8, 1.0, 1}, SpecularTerm::phong);
  s.model.local_viewer = true;
  s.front.shininess = 40;
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  set_grid_projection();
  apply_lighting_state(s);
  const glm::dvec3 centre(0.05, -0.03, -3);
  glTranslated(centre.x, centre.y, centre.z);
  glScaled(0.8, 0.8, 0.8);
  shader.use(s.specular_term);
  draw_mesh(sphere_mesh(128, 64));
  glUseProgram(0);
  SphereProbe probe{centre, 0.8, lighting::read_lighting_state()};
  probe.state.specular_term = SpecularTerm::phong;
  const ReferenceError e = sphere_reference_error(read_frame(128, 128), kGridView, {probe}, 0.9);
  EXPECT_GT(e.pixels, 6000);  // the disc of radius 0.72: about 6650 pixels
  EXPECT_LE(e.max_lsb, kTolerance);
}

// A shader folder with a broken fragment shader.
class BrokenShaders : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/cglab-broken-shaders-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    std::ifstream vertex(std::string(CGLAB_SOURCE_DIR) + "/shaders/phong.vert");
    std::ofstream(dir_ + "/phong.vert") << vertex.rdbuf();
  }
  void TearDown() override {
    std::remove((dir_ + "/phong.vert").c_str());
    std::remove((dir_ + "/phong.frag").c_str());
    rmdir(dir_.c_str());
    unsetenv("CGLAB_SHADER_DIR");
  }
  void write_fragment(const std::string& text) { std::ofstream(dir_ + "/phong.frag") << text; }
  std::string dir_;
};

TEST_F(BrokenShaders, CompileErrorThrowsWithTheLogsFirstLine) {
  write_fragment("#version 120\nvoid main() { gl_FragColor = vec4(undeclared_name); }\n");
  setenv("CGLAB_SHADER_DIR", dir_.c_str(), 1);
  GLTestContext context(8, 8, with_glsl());
  try {
    PhongShader shader;
    FAIL() << "a broken shader loaded";
  } catch (const RuntimeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(dir_ + "/phong.frag does not compile: "), std::string::npos) << what;
    EXPECT_NE(what.find("undeclared_name"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST_F(BrokenShaders, LinkErrorThrowsWithTheLogsFirstLine) {
  // Compiles alone, but reads a varying the vertex shader does not write.
  write_fragment("#version 120\nvarying vec3 never_written;\nvoid main() { gl_FragColor = vec4(never_written, 1); }\n");
  setenv("CGLAB_SHADER_DIR", dir_.c_str(), 1);
  GLTestContext context(8, 8, with_glsl());
  EXPECT_THROW(
      {
        try {
          PhongShader shader;
        } catch (const RuntimeError& e) {
          EXPECT_NE(std::string(e.what()).find("do not link: "), std::string::npos) << e.what();
          EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
          throw;
        }
      },
      RuntimeError);
}

TEST(ShaderDir, DefaultIsTheSourceTreesShadersFolder) {
  unsetenv("CGLAB_SHADER_DIR");
  EXPECT_EQ(shader_dir(), std::string(CGLAB_SOURCE_DIR) + "/shaders");
}

}  // namespace
}  // namespace cglab
