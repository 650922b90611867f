// geometry/normals.h: the slide's face normal, vertex normals averaged within the crease angle,
// zero-area triangles, and the arrays each shading method draws.
#include <gtest/gtest.h>
#include <numbers>

#include <cmath>

#include "geometry/normals.h"
#include "geometry/surface.h"

namespace cglab {
namespace {

double degrees_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / std::numbers::pi;
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TEST(FaceNormal, IsTheSlidesCrossProductOfTwoEdges) {
  const glm::dvec3 v1(0.3, -1.2, 2.5), v2(1.7, 0.4, -0.6), v3(-0.8, 2.2, 0.9);
  const glm::dvec3 n = face_normal(v1, v2, v3);
  const glm::dvec3 expected = glm::cross(v1 - v2, v2 - v3);
  EXPECT_DOUBLE_EQ(n.x, expected.x);
  EXPECT_DOUBLE_EQ(n.y, expected.y);
  EXPECT_DOUBLE_EQ(n.z, expected.z);
  // The same as the usual (v2 - v1) x (v3 - v1): its length is twice the area, and it points to
  // the side from which v1 v2 v3 run counter-clockwise.
  const glm::dvec3 usual = glm::cross(v2 - v1, v3 - v1);
  EXPECT_NEAR(glm::length(n - usual), 0, 1e-12);
  EXPECT_GT(face_normal({0, 0, 0}, {1, 0, 0}, {0, 1, 0}).z, 0);
  EXPECT_DOUBLE_EQ(glm::length(face_normal({0, 0, 0}, {2, 0, 0}, {0, 3, 0})), 2 * 3.0);
}

TEST(FaceNormal, TheSlidesPolygonFacesPlusZ) {
  // The slide's glBegin(GL_POLYGON) example passes glNormal3f(0, 0, 1) for (0,0,1) (0,1,1) (1,0,1):
  // those vertices run clockwise seen from +z, so the cross product gives (0,0,-1).
  const glm::dvec3 n = face_normal({0, 0, 1}, {0, 1, 1}, {1, 0, 1});
  EXPECT_EQ(n, glm::dvec3(0, 0, -1));
}

TEST(UnitFaceNormals, ZeroAreaTrianglesGetTheZeroVector) {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1e-300, 0, 0}};
  mesh.triangles = {{0, 1, 3}, {0, 1, 2}, {0, 0, 3}, {0, 4, 3}};
  const auto n = unit_face_normals(mesh);
  EXPECT_EQ(n[0], glm::dvec3(0, 0, 1));
  EXPECT_EQ(n[1], glm::dvec3(0)) << "collinear";
  EXPECT_EQ(n[2], glm::dvec3(0)) << "a repeated vertex";
  EXPECT_TRUE(finite(n[3]));
}

// A fan of four faces around vertex 0, folded along the x axis by `fold` degrees each side.
IndexedMesh folded_fan(double fold) {
  const double s = std::sin(fold * std::numbers::pi / 180), c = std::cos(fold * std::numbers::pi / 180);
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, c, -s}, {-1, 0, 0}, {0, -c, -s}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  return mesh;
}

TEST(VertexNormals, AverageTheAdjacentFaces) {
  const IndexedMesh mesh = folded_fan(20);
  const auto faces = unit_face_normals(mesh);
  const auto normals = vertex_normals(mesh, 60);
  const glm::dvec3 expected = glm::normalize(faces[0] + faces[1] + faces[2] + faces[3]);
  for (int f = 0; f < 4; ++f) EXPECT_NEAR(glm::length(normals[3 * f] - expected), 0, 1e-12) << f;
  EXPECT_NEAR(glm::length(expected - glm::dvec3(0, 0, 1)), 0, 1e-12) << "symmetric fold: straight up";
  // Vertex 1 touches faces 0 and 3 only.
  EXPECT_NEAR(glm::length(normals[1] - glm::normalize(faces[0] + faces[3])), 0, 1e-12);
}

TEST(VertexNormals, TheCreaseAngleSeparatesSharpEdges) {
  const IndexedMesh mesh = folded_fan(30);  // faces 0,1 and 2,3 are 60 degrees apart, 0 and 1 not at all
  const auto faces = unit_face_normals(mesh);
  ASSERT_NEAR(degrees_between(faces[0], faces[3]), 60, 1e-9);
  const auto sharp = vertex_normals(mesh, 59);
  for (int f = 0; f < 4; ++f) EXPECT_NEAR(glm::length(sharp[3 * f] - faces[f]), 0, 1e-12) << "crease 59, face " << f;
  const auto smooth = vertex_normals(mesh, 61);
  for (int f = 0; f < 4; ++f) EXPECT_NEAR(degrees_between(smooth[3 * f], {0, 0, 1}), 0, 1e-9) << "crease 61";
  const auto flat = vertex_normals(mesh, 0);
  for (int f = 0; f < 4; ++f) EXPECT_NEAR(glm::length(flat[3 * f] - faces[f]), 0, 1e-12) << "crease 0";
}

TEST(VertexNormals, ZeroAreaTrianglesChangeNothingAndGetNoNaN) {
  IndexedMesh mesh = folded_fan(20);
  const auto before = vertex_normals(mesh, 60);
  mesh.positions.push_back({0.5, 0, 0});  // on the edge 0-1
  mesh.triangles.push_back({0, 5, 1});    // collinear
  mesh.triangles.push_back({0, 0, 5});    // a repeated vertex
  mesh.positions.push_back({0, 0, 0});    // a second vertex where vertex 0 is
  mesh.triangles.push_back({0, 6, 2});
  const auto after = vertex_normals(mesh, 60);
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(after[i], before[i]) << "corner " << i;
  for (size_t i = before.size(); i < after.size(); ++i) EXPECT_TRUE(finite(after[i])) << "corner " << i;
  // The collinear triangle's corner at vertex 0 averages every face there.
  EXPECT_NEAR(glm::length(after[before.size()] - before[0]), 0, 1e-12);
  // Vertex 6 belongs to no face with area: its corner keeps the zero vector, which GL lights as
  // the ambient and emissive terms only.
  EXPECT_EQ(after[3 * 6 + 1], glm::dvec3(0));
}

TEST(VertexNormals, ApproachTheExactNormalsAsTheTessellationGrows) {
  for (const auto& name : surface_names()) {
    if (name == "cube") continue;  // its normals are exact at every tessellation (below)
    const auto surface = make_surface(name);
    double previous = 180;
    for (int tessellation : {8, 16, 32, 64}) {
      const IndexedMesh mesh = surface->tessellate(tessellation);
      const auto normals = vertex_normals(mesh, 80);
      double worst = 0;
      for (size_t f = 0; f < mesh.triangles.size(); ++f) {
        for (int k = 0; k < 3; ++k) {
          const glm::dvec3& p = mesh.positions[mesh.triangles[f][k]];
          // The saddle's border vertices average faces on one side only: measured apart below.
          if (name == "saddle" && (std::abs(p.x) == 1 || std::abs(p.y) == 1)) continue;
          worst = std::max(worst, degrees_between(normals[3 * f + k], surface->normal_at(p)));
        }
      }
      EXPECT_LT(worst, previous * 0.6) << name << " at " << tessellation << ": the error must fall";
      previous = worst;
    }
    EXPECT_LT(previous, 1.0) << name << " at 64";
  }
}

TEST(VertexNormals, AnOpenBorderTiltsTheAverage) {
  const auto saddle = make_saddle();
  const IndexedMesh mesh = saddle->tessellate(32);
  const auto normals = vertex_normals(mesh, 80);
  double border = 0, inside = 0;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& p = mesh.positions[mesh.triangles[f][k]];
      double& worst = std::abs(p.x) == 1 || std::abs(p.y) == 1 ? border : inside;
      worst = std::max(worst, degrees_between(normals[3 * f + k], saddle->normal_at(p)));
    }
  }
  EXPECT_GT(border, 2 * inside) << "the border's one-sided average is off by more";
  EXPECT_LT(border, 3.0);
}

TEST(VertexNormals, TheCubeKeepsItsEdgesBelowNinetyDegrees) {
  const auto cube = make_cube();
  const IndexedMesh mesh = cube->tessellate(4);
  const auto faces = unit_face_normals(mesh);
  const auto sharp = vertex_normals(mesh, 89);
  for (size_t i = 0; i < sharp.size(); ++i) ASSERT_EQ(sharp[i], faces[i / 3]) << "corner " << i;
  const auto rounded = vertex_normals(mesh, 91);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& p = mesh.positions[mesh.triangles[f][k]];
      const glm::dvec3& n = rounded[3 * f + k];
      int on_faces = 0;  // how many of the cube's faces the vertex lies on
      for (int axis = 0; axis < 3; ++axis) {
        const bool on = std::abs(p[axis]) == 1;
        on_faces += on;
        if (on) {
          EXPECT_GT(n[axis] * p[axis], 0.3) << "a vertex on an edge leans to every face it lies on";
        } else {
          EXPECT_EQ(n[axis], 0) << "and to no other";
        }
      }
      if (on_faces == 1) {
        EXPECT_EQ(n, faces[f]);
      }
    }
  }
}

TEST(FlatMesh, EveryCornerCarriesItsFaceNormal) {
  const IndexedMesh mesh = make_sphere()->tessellate(8);
  const Mesh arrays = flat_mesh(mesh);
  const auto faces = unit_face_normals(mesh);
  ASSERT_TRUE(arrays.indices.empty());
  ASSERT_EQ(arrays.triangles(), mesh.triangles.size());
  for (size_t c = 0; c < arrays.positions.size() / 3; ++c) {
    const glm::dvec3 n(arrays.normals[3 * c], arrays.normals[3 * c + 1], arrays.normals[3 * c + 2]);
    EXPECT_NEAR(glm::length(n - faces[c / 3]), 0, 1e-7);
  }
}

TEST(SmoothMesh, SharesAVertexWhereTheNormalIsTheSame) {
  const auto sphere = make_sphere();
  const IndexedMesh mesh = sphere->tessellate(16);
  const Mesh arrays = smooth_mesh(mesh, 80);
  EXPECT_EQ(arrays.positions.size() / 3, mesh.positions.size()) << "a smooth sphere: one GL vertex per position";
  EXPECT_EQ(arrays.triangles(), mesh.triangles.size());
  const auto cube = make_cube();
  const IndexedMesh box = cube->tessellate(2);
  // 6 faces of 3 x 3 grid points, each its own: edges and corners split per face.
  EXPECT_EQ(box.positions.size(), 26u);
  EXPECT_EQ(smooth_mesh(box, 45).positions.size() / 3, 6u * 9);
  EXPECT_EQ(smooth_mesh(box, 135).positions.size() / 3, 26u);
}

}  // namespace
}  // namespace cglab
