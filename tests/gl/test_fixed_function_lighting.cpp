// Fixed-function lighting (glLight/glMaterial, Gouraud) against the CPU reference of
// common/lighting_model.h, pixel by pixel: the grid of tests/lighting_scene.h puts one vertex at
// every pixel centre, so each pixel is GL's per-vertex result. Tolerance 2/255 everywhere.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "lighting/gl_state.h"
#include "support/gl_test_context.h"
#include "support/lighting_scene.h"
#include "toolkit/readback.h"

namespace cglab {
namespace {

using lighting::Light;
using lighting::LightingState;
using namespace cglab::testing;

constexpr int kSize = 64;
constexpr int kTolerance = 2;

struct Grid {
  GLTestContext context{kSize, kSize, FramebufferNeeds{}};

  Image render(const LightingState& state, const NormalField& normal, bool back_faces = false,
               const ColourField& colour = nullptr) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    set_grid_projection();
    apply_lighting_state(state);
    glFrontFace(back_faces ? GL_CW : GL_CCW);  // the same triangles, seen as back faces
    draw_pixel_grid(kSize, kSize, normal, colour);
    glFrontFace(GL_CCW);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return read_frame(kSize, kSize);
  }
};

void expect_matches(const Image& frame, const LightingState& state, const NormalField& normal,
                    bool front_facing = true) {
  const GridError e = compare_grid(frame, state, normal, front_facing);
  EXPECT_FALSE(e.any_nan_expected);
  EXPECT_LE(e.max_lsb, kTolerance) << e.describe();
}

TEST(LightingGL, DirectionalLightDiffuseAndSpecular) {
  Grid grid;
  const LightingState s = one_light({1, 1, 2, 0});
  expect_matches(grid.render(s, domed_normal), s, domed_normal);
}

// The comparison is not vacuous: a slightly different exponent or light position fails it.
TEST(LightingGL, ComparisonNoticesSmallChanges) {
  Grid grid;
  const LightingState s = one_light({1, 1, 2, 0});
  const Image frame = grid.render(s, domed_normal);
  LightingState sharper = s;
  sharper.front.shininess = 28;
  EXPECT_GT(compare_grid(frame, sharper, domed_normal).max_lsb, 4);
  LightingState moved = s;
  moved.lights[0].position = {1, 1.1, 2, 0};
  EXPECT_GT(compare_grid(frame, moved, domed_normal).max_lsb, 4);
  LightingState local = s;
  local.model.local_viewer = true;
  EXPECT_GT(compare_grid(frame, local, domed_normal).max_lsb, 4);
}

TEST(LightingGL, PositionalLightWithLocalViewer) {
  Grid grid;
  LightingState s = one_light({0.4, 0.5, -1.2, 1});
  s.model.local_viewer = true;
  expect_matches(grid.render(s, domed_normal), s, domed_normal);
}

TEST(LightingGL, InfiniteViewerUsesZAxisForTheHalfwayVector) {
  Grid grid;
  LightingState s = one_light({0.4, 0.5, -1.2, 1});
  s.front.shininess = 60;
  expect_matches(grid.render(s, domed_normal), s, domed_normal);
}

TEST(LightingGL, ConstantLinearQuadraticAttenuation) {
  Grid grid;
  LightingState s = one_light({-0.3, 0.2, -1.0, 1});
  Light& l = s.lights[0];
  l.diffuse = {2.5, 2.0, 1.5, 1};
  l.ambient = {0.3, 0.3, 0.3, 1};
  l.constant_attenuation = 0.4;
  l.linear_attenuation = 0.6;
  l.quadratic_attenuation = 1.5;
  expect_matches(grid.render(s, domed_normal), s, domed_normal);
}

TEST(LightingGL, SpotlightExponentAndCutoff) {
  Grid grid;
  for (double cutoff : {25.0, 60.0, 90.0, 180.0}) {
    LightingState s = one_light({0.13, -0.07, 0, 1});
    Light& l = s.lights[0];
    l.spot_direction = {0.2, 0.1, -1};
    l.spot_cutoff = cutoff;
    l.spot_exponent = 12;
    SCOPED_TRACE("cutoff " + std::to_string(cutoff));
    expect_matches(grid.render(s, domed_normal), s, domed_normal);
  }
}

TEST(LightingGL, SpotCutoffZeroLightsNothingOffItsAxis) {
  Grid grid;
  LightingState s = one_light({0.013, -0.011, 0, 1});
  s.lights[0].spot_direction = {0, 0, -1};
  s.lights[0].spot_cutoff = 0;
  const Image frame = grid.render(s, domed_normal);
  expect_matches(frame, s, domed_normal);
  LightingState unlit = s;
  unlit.lights[0].enabled = false;
  expect_matches(frame, unlit, domed_normal);
}

TEST(LightingGL, SpotAppliesToDirectionalLights) {
  Grid grid;
  LightingState s = one_light({0, 0, 1, 0});
  s.lights[0].spot_direction = {0, 0.3, -1};
  s.lights[0].spot_cutoff = 30;
  s.lights[0].spot_exponent = 2;
  expect_matches(grid.render(s, domed_normal), s, domed_normal);
}

TEST(LightingGL, EightLightsSum) {
  Grid grid;
  LightingState s;
  s.front.specular = {0.5, 0.5, 0.5, 1};
  s.front.shininess = 16;
  enable_eight_lights(s);
  expect_matches(grid.render(s, domed_normal), s, domed_normal);
}

TEST(LightingGL, EmissionAndSceneAmbientWithoutLights) {
  Grid grid;
  LightingState s;
  s.model.ambient = {0.5, 0.4, 0.3, 1};
  s.front.ambient = {0.6, 0.8, 1.0, 1};
  s.front.emission = {0.1, 0.0, 0.25, 1};
  s.lights[0].enabled = false;
  expect_matches(grid.render(s, domed_normal), s, domed_normal);
}

TEST(LightingGL, TwoSidedLightingUsesBackMaterialAndReversedNormal) {
  Grid grid;
  LightingState s = one_light({-0.5, 0.3, -3.5, 1});  // behind the surface: lights its back
  s.model.two_side = true;
  s.back.diffuse = {0.9, 0.4, 0.1, 1};
  s.back.ambient = {0.1, 0.05, 0.0, 1};
  s.back.specular = {1, 1, 1, 1};
  s.back.shininess = 10;
  s.back.emission = {0.0, 0.05, 0.1, 1};
  const NormalField n = domed_normal;
  expect_matches(grid.render(s, n, true), s, n, false);
}

TEST(LightingGL, OneSidedLightingLightsBackFacesLikeFrontFaces) {
  Grid grid;
  LightingState s = one_light({0.5, 0.3, 1.5, 1});
  s.back.diffuse = {0, 1, 0, 1};  // unused: one-sided lighting takes the front material
  expect_matches(grid.render(s, domed_normal, true), s, domed_normal, false);
}

TEST(LightingGL, ColorMaterialTracksGlColor) {
  Grid grid;
  const LightingState s = one_light({1, 0.5, 2, 0});
  const GridError e =
      color_material_error(s, [&](const ColourField& colour) { return grid.render(s, domed_normal, false, colour); });
  EXPECT_LE(e.max_lsb, kTolerance) << e.describe();
}

TEST(LightingGL, ReadBackStateIsWhatWasSet) {
  Grid grid;
  LightingState s = one_light({0.25, -0.5, 1.5, 1});
  s.lights[3].enabled = true;
  s.lights[3].spot_cutoff = 45;
  s.lights[3].spot_exponent = 3;
  s.model.two_side = true;
  s.back.shininess = 77;
  grid.render(s, domed_normal);
  const LightingState got = lighting::read_lighting_state();
  EXPECT_TRUE(got.lights[0].enabled);
  EXPECT_TRUE(got.lights[3].enabled);
  EXPECT_FALSE(got.lights[1].enabled);
  EXPECT_EQ(got.lights[0].position, s.lights[0].position);
  EXPECT_EQ(got.lights[3].spot_cutoff, 45);
  EXPECT_TRUE(got.model.two_side);
  EXPECT_FLOAT_EQ(float(got.back.shininess), 77);
  EXPECT_FLOAT_EQ(float(got.front.specular.g), 0.8f);
}

// Normals GL gets in other lengths: used as given, GL_NORMALIZE, GL_RESCALE_NORMAL under glScale.
struct ScaledGrid : Grid {
  Image render_scaled(const LightingState& state, const NormalField& object_normal, double scale, GLenum mode) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    set_grid_projection();
    apply_lighting_state(state);
    if (mode != GL_NONE) glEnable(mode);
    // Positions shrunk by 1/scale and scaled back by the modelview: the same pixels, but the
    // normals pass through the inverse transpose and come out 1/scale as long.
    glScaled(scale, scale, scale);
    draw_pixel_grid(kSize, kSize, object_normal, nullptr, scale);
    if (mode != GL_NONE) glDisable(mode);
    return read_frame(kSize, kSize);
  }
};

TEST(LightingGL, NonUnitNormalsAsGivenNormalizedAndRescaled) {
  ScaledGrid grid;
  LightingState s = one_light({0.5, 1, 2, 0});
  s.front.shininess = 8;
  // A normal of length 1.6 is used as is: brighter diffuse light, a sharper highlight.
  const NormalField long_normal = [](const glm::dvec2& p) { return 1.6 * domed_normal(p); };
  expect_matches(grid.render_scaled(s, long_normal, 1, GL_NONE), s, long_normal);
  expect_matches(grid.render_scaled(s, long_normal, 1, GL_NORMALIZE), s, domed_normal);
  // glScale(2) halves unit normals; GL_RESCALE_NORMAL restores them, GL_NORMALIZE too.
  const glm::dmat4 scale2 = glm::scale(glm::dmat4(1), glm::dvec3(2));
  const auto transformed = [&](lighting::NormalMode mode) -> NormalField {
    return [&scale2, mode](const glm::dvec2& p) { return lighting::eye_normal(scale2, domed_normal(p), mode); };
  };
  EXPECT_NEAR(glm::length(transformed(lighting::NormalMode::as_given)({0.3, 0.2})), 0.5, 1e-12);
  EXPECT_NEAR(glm::length(transformed(lighting::NormalMode::rescale)({0.3, 0.2})), 1, 1e-12);
  expect_matches(grid.render_scaled(s, domed_normal, 2, GL_NONE), s, transformed(lighting::NormalMode::as_given));
  expect_matches(grid.render_scaled(s, domed_normal, 2, GL_RESCALE_NORMAL), s,
                 transformed(lighting::NormalMode::rescale));
  expect_matches(grid.render_scaled(s, domed_normal, 2, GL_NORMALIZE), s, transformed(lighting::NormalMode::normalize));
}

TEST(LightingGL, ZeroNormalWithoutNormalizeGivesAmbientAndEmissionOnly) {
  Grid grid;
  LightingState s = one_light({0.5, 1, 2, 0});
  s.lights[0].ambient = {0.2, 0.1, 0.0, 1};
  s.front.emission = {0.05, 0.1, 0.15, 1};
  const NormalField zero = [](const glm::dvec2&) { return glm::dvec3(0); };
  const Image frame = grid.render(s, zero);
  expect_matches(frame, s, zero);
  const glm::dvec4 expected = s.front.emission + s.front.ambient * (s.model.ambient + s.lights[0].ambient);
  EXPECT_EQ(frame.pixel(10, 10)[0], std::lround(expected.r * 255));
}

TEST(LightingGL, ShininessZeroAndMaximum) {
  Grid grid;
  for (double shininess : {0.0, 1.0, 128.0}) {
    LightingState s = one_light({0.3, 0.4, 1, 0});
    s.front.shininess = shininess;
    SCOPED_TRACE("shininess " + std::to_string(shininess));
    expect_matches(grid.render(s, domed_normal), s, domed_normal);
  }
}

}  // namespace
}  // namespace cglab
