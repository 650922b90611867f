// shading — lecture 7.4 "Schattierung": flat, Gouraud and Phong shading of the same polygon mesh
// under the same light and material, against the exact surface lit per pixel.
//  - flat:    glShadeModel(GL_FLAT); every triangle carries its face normal (the slide's cross
//             product); GL lights its vertices and fills the triangle with the colour of one of them,
//             the provoking vertex (glProvokingVertex: the last by default, or the first).
//  - gouraud: glShadeModel(GL_SMOOTH); vertex normals averaged over the adjacent faces within the
//             crease angle (Grenzwinkel); GL lights the vertices and interpolates their colours.
//  - phong:   the GLSL shader of shaders/ (lighting/phong_shader.h) on the same vertex normals: GL
//             interpolates the normal, the shader renormalises it and lights every pixel.
// The exact reference (geometry/exact_render.h) is the analytic surface lit per pixel with the same
// equation; layouts put the methods side by side (with the exact picture), methods against
// tessellations (the book's comparison figure), or the slide's comparison table; view=error shows the
// per-pixel difference from the exact picture as a heat map. The light can orbit the object
// (light_speed, degrees per second of --time): Gouraud's highlight flickers as it passes vertices.
#include <memory>
#include <vector>

#include "app/demo.h"
#include "core/errors.h"
#include "lighting/phong_shader.h"
#include "lighting/shading_scene.h"
#include "lighting/shading_views.h"
#include "toolkit/readback.h"

namespace {

using cglab::ParamValues;
namespace shading = cglab::shading;

// A point light close in front of a coarse sphere: the three vertices of a triangle are lit
// differently, so the provoking vertex shows.
const cglab::Settings kProvoking{{"method", "flat"},  {"tessellation", "8"}, {"overlay", "provoking"},
                                 {"light_x", "-0.3"}, {"light_y", "0.4"},    {"light_z", "1.6"}};

// The light orbiting at the height of the sphere's equator, whose 16 vertices lie 22.5 degrees
// apart: the highlight moves about half as fast as the light, from a vertex (t = 0) to between two
// (t = 3 s) and on towards the next.
const cglab::Settings kFlicker{{"layout", "methods"}, {"tessellation", "16"}, {"shininess", "90"},
                               {"rot_x", "-20"},      {"light_x", "0"},       {"light_y", "0"},
                               {"light_z", "2.4"},    {"light_speed", "7.5"}};

cglab::Settings with(cglab::Settings settings, const cglab::Settings& more) {
  settings.insert(settings.end(), more.begin(), more.end());
  return settings;
}

class Shading final : public cglab::Demo {
 public:
  cglab::DemoInfo info() const override {
    return {.name = "shading",
            .section = "7.4 Schattierung",
            .summary = "flat, Gouraud and Phong shading of one mesh against the exact surface lit per pixel",
            .variants = variants(),
            .params = shading::scene_params()};
  }

  cglab::FramebufferNeeds needs(const ParamValues&) const override {
    // A depth buffer for the mesh, GLSL for the Phong shader: every layout may show it, and a
    // window keeps its context when the method changes.
    return {.depth_bits = 24, .glsl = true};
  }

  void validate(const ParamValues& p) const override {
    if (p.text("layout") == "grid" && (p.integer("tessellation") << 2) > 512) {
      throw cglab::UsageError("layout=grid draws tessellation x 4: tessellation must be <= 128, got " +
                              p.text("tessellation"));
    }
    if (p.text("light") == "directional" && p.num("light_x") == 0 && p.num("light_y") == 0 && p.num("light_z") == 0) {
      throw cglab::UsageError("a directional light needs a direction: light_x, light_y, light_z are all 0");
    }
  }

  void init(const cglab::Frame&) override {
    provoking_vertex_ = glProvokingVertex ? glProvokingVertex : glProvokingVertexEXT;
  }

  void draw(const cglab::Frame& f) override {
    const ParamValues& p = f.params;
    scene_.set_frame(f.width, f.height, f.time);
    time_ = f.time;
    panels_ = shading::layout_panels(p, f.width, f.height);
    for (const shading::Panel& panel : panels_) {
      if (panel.method == "exact") continue;
      glViewport(panel.viewport.x, panel.viewport.y, panel.viewport.width, panel.viewport.height);
      draw_mesh_panel(p, panel);
    }
    glViewport(0, 0, f.width, f.height);
    // The CPU's pictures go in by glDrawPixels: the exact one, and view=error's heat maps.
    errors_.clear();
    if (p.text("view") == "error" || p.text("layout") == "methods") {
      const cglab::Image frame = cglab::read_frame(f.width, f.height);
      cglab::Image composed = frame;
      errors_ = shading::put_reference_pictures(p, panels_, frame, scene_, composed);
      cglab::draw_frame(composed);
    }
    shading::draw_labels(p, f.width, f.height, panels_, errors_, scene_);
  }

  // Panels with lines over them are left out; view=error's frame is the heat map.
  cglab::Metrics metrics(const cglab::Frame& f) override {
    if (f.params.text("view") == "error") return {};
    return shading::panel_metrics(f.params, cglab::read_frame(f.width, f.height), panels_, scene_);
  }

  // Run time against error: every method over tessellations (8 to 261120 triangles).
  void bench(cglab::BenchRunner& runner) override { shading::bench_methods(runner, scene_); }

 private:
  static std::vector<cglab::Variant> variants() {
    return {
        {"flat", "glShadeModel(GL_FLAT): one colour per triangle, facets everywhere", {{"method", "flat"}}},
        {"gouraud", "glShadeModel(GL_SMOOTH): vertex colours interpolated; the highlight follows the mesh", {}},
        {"phong", "the Phong shader: the interpolated normal renormalised and lit per pixel", {{"method", "phong"}}},
        {"flat_fine",
         "flat at 64 cells: the facets shrink, the steps remain",
         {{"method", "flat"}, {"tessellation", "64"}}},
        {"gouraud_coarse", "Gouraud at 8 cells: the highlight turns into a star", {{"tessellation", "8"}}},
        {"phong_coarse",
         "Phong at 8 cells: a round highlight on a polygonal outline",
         {{"method", "phong"}, {"tessellation", "8"}}},
        {"methods", "flat, Gouraud, Phong and the exact surface lit per pixel, 16 cells", {{"layout", "methods"}}},
        {"comparison",
         "methods x tessellation 8, 16, 32: simpler shading needs a finer mesh",
         {{"layout", "grid"}, {"tessellation", "8"}}},
        {"table",
         "the slide's table: which normal, where the lighting is evaluated, the pixel colour",
         {{"layout", "table"}, {"tessellation", "6"}}},
        {"provoking_last", "flat, 8 cells, the light close: each triangle has the colour of its last vertex (dot)",
         kProvoking},
        {"provoking_first", "glProvokingVertex(GL_FIRST_VERTEX_CONVENTION): now the first vertex's colour",
         with(kProvoking, {{"provoking", "first"}})},
        {"error_flat", "|flat - exact| per pixel", {{"method", "flat"}, {"view", "error"}}},
        {"error_gouraud", "|Gouraud - exact| per pixel: the error sits between the vertices", {{"view", "error"}}},
        {"error_phong",
         "|Phong - exact| per pixel: only the outline's facets remain",
         {{"method", "phong"}, {"view", "error"}}},
        {"error_methods", "the three differences side by side, 16 cells", {{"layout", "methods"}, {"view", "error"}}},
        {"highlight_missed",
         "8 cells, S = 90, the highlight between vertices: Gouraud misses it",
         {{"layout", "methods"}, {"tessellation", "8"}, {"shininess", "90"}, {"light_angle", "12"}}},
        {"flicker_on_vertex", "the orbiting light (7.5 degrees/s) puts the highlight on a vertex: Gouraud flashes up",
         kFlicker},
        {"flicker_between", "3 s later the highlight lies between two vertices: Gouraud's is gone, Phong's stays",
         with(kFlicker, {{"light_angle", "22.5"}})},
        {"spot_ragged",
         "a spotlight's cone on 12 cells: Gouraud frays its edge, Phong keeps it round",
         {{"layout", "methods"},
          {"tessellation", "12"},
          {"light", "spot"},
          {"light_x", "0"},
          {"light_y", "0"},
          {"light_z", "2"},
          {"spot_cutoff", "18"}}},
        {"silhouette",
         "8 cells with the exact outline: the silhouette stays polygonal for every method",
         {{"layout", "methods"}, {"tessellation", "8"}, {"overlay", "silhouette"}}},
        {"torus", "the torus, Gouraud, 24 cells", {{"surface", "torus"}, {"tessellation", "24"}}},
        {"cube_crease", "the cube, crease 60: the edges stay sharp", {{"surface", "cube"}, {"tessellation", "4"}}},
        {"cube_no_crease",
         "crease 100: corners averaged over faces 90 degrees apart, the cube looks dented",
         {{"surface", "cube"}, {"tessellation", "4"}, {"crease", "100"}}},
        {"saddle", "the open saddle, Phong, 16 cells", {{"surface", "saddle"}, {"method", "phong"}}},
    };
  }

  // The lesson: one mesh, one light, one material; the method decides the normals and where GL lights.
  void draw_mesh_panel(const ParamValues& p, const shading::Panel& panel) {
    const shading::Ortho o = shading::panel_ortho(panel.viewport);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-o.half_width, o.half_width, -o.half_height, o.half_height, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();  // glLight positions are eye coordinates

    const shading::SceneLight light = shading::scene_light(p, time_);
    glLightfv(GL_LIGHT0, GL_POSITION, &light.position[0]);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &light.spot_direction[0]);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, light.spot_cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, light.spot_exponent);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, shading::kSceneAmbient);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, shading::kDiffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, shading::kSpecular);
    glMaterialf(GL_FRONT, GL_SHININESS, GLfloat(p.num("shininess")));
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);

    const shading::Pose base = shading::pose(p.text("surface"));
    glTranslated(0, 0, shading::kObjectZ);
    glRotated(base.rot_x + p.num("rot_x"), 1, 0, 0);
    glRotated(base.rot_y + p.num("rot_y"), 0, 1, 0);
    glScaled(base.scale, base.scale, base.scale);
    glEnable(GL_RESCALE_NORMAL);  // the uniform scale would shorten the normals

    const cglab::Mesh& mesh = scene_.arrays(p, panel.method, panel.tessellation);
    if (panel.method == "flat") {
      glShadeModel(GL_FLAT);  // the provoking vertex's colour fills the triangle
      set_provoking_vertex(GLenum(p.choice_value("provoking")));
    } else {
      glShadeModel(GL_SMOOTH);  // Gouraud: vertex colours interpolated
    }
    if (panel.method == "phong") phong().use(cglab::lighting::SpecularTerm::blinn);
    if (panel.overlay != "none") {  // the panel's own overlay: the table's top row has one whatever --set overlay says
      glEnable(GL_POLYGON_OFFSET_FILL);  // the overlay's lines and dots lie on the surface
      glPolygonOffset(1, 1);
    }
    cglab::draw_mesh(mesh);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glUseProgram(0);  // the overlay and the labels are unlit, and the colour bar smooth
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);

    shading::draw_overlay(p, panel, mesh, scene_);
    glDisable(GL_DEPTH_TEST);  // the colour bar lies over the meshes
  }

  void set_provoking_vertex(GLenum convention) {
    if (provoking_vertex_) {
      provoking_vertex_(convention);
    } else if (convention != GL_LAST_VERTEX_CONVENTION) {
      throw cglab::RuntimeError(
          "provoking=first needs glProvokingVertex (GL 3.2, GL_ARB_provoking_vertex or GL_EXT_provoking_vertex), which "
          "this context lacks");
    }
  }

  cglab::PhongShader& phong() {
    if (!phong_) phong_ = std::make_unique<cglab::PhongShader>();  // a broken shader throws RuntimeError
    return *phong_;
  }

  shading::SceneCache scene_;
  std::unique_ptr<cglab::PhongShader> phong_;
  PFNGLPROVOKINGVERTEXPROC provoking_vertex_ = nullptr;
  // The frame being drawn: its panels, and the error of each mesh panel for view=error.
  std::vector<shading::Panel> panels_;
  std::vector<cglab::ExactError> errors_;
  double time_ = 0;
};

}  // namespace

CGLAB_DEMO(Shading)
