// geometry/surface.h: every mesh is a welded, consistently oriented polygon mesh whose vertices lie
// on the exact surface, with the triangle count its tessellation promises; rays meet the exact
// surfaces where the meshes put their vertices.
#include <gtest/gtest.h>

#include <map>

#include "geometry/normals.h"
#include "geometry/surface.h"

namespace cglab {
namespace {

// Directed edges: in a consistently oriented mesh every inner edge appears once each way.
struct EdgeCount {
  int directed_twice = 0;  // an orientation error
  int border = 0;          // edges with one face
  int edges = 0;
};

EdgeCount count_edges(const IndexedMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  EdgeCount c;
  for (const auto& [edge, count] : directed) {
    if (count > 1) ++c.directed_twice;
    const bool reverse = directed.count({edge.second, edge.first}) > 0;
    if (!reverse) ++c.border;
    if (!reverse || edge.first < edge.second) ++c.edges;
  }
  return c;
}

TEST(Surfaces, AreWeldedOrientedAndOfTheirTopology) {
  struct Expected {
    std::string name;
    int euler;  // V - E + F
    int border_per_tessellation;
  };
  for (const Expected& e : {Expected{"sphere", 2, 0}, {"torus", 0, 0}, {"cube", 2, 0}, {"saddle", 1, 4}}) {
    const auto surface = make_surface(e.name);
    for (int tessellation : {kMinTessellation, 4, 7, 16}) {
      const IndexedMesh mesh = surface->tessellate(tessellation);
      const EdgeCount c = count_edges(mesh);
      EXPECT_EQ(c.directed_twice, 0) << e.name << " " << tessellation;
      EXPECT_EQ(c.border, e.border_per_tessellation * tessellation) << e.name << " " << tessellation;
      EXPECT_EQ(int(mesh.positions.size()) - c.edges + int(mesh.triangles.size()), e.euler)
          << e.name << " " << tessellation;
    }
  }
}

TEST(Surfaces, HaveTheTrianglesTheirTessellationPromises) {
  EXPECT_EQ(make_sphere()->tessellate(16).triangles.size(), 2u * 16 * 8 - 2 * 16) << "pole cells are single";
  EXPECT_EQ(make_torus()->tessellate(16).triangles.size(), 2u * 16 * 8);
  EXPECT_EQ(make_cube()->tessellate(5).triangles.size(), 12u * 5 * 5);
  EXPECT_EQ(make_saddle()->tessellate(5).triangles.size(), 2u * 5 * 5);
  EXPECT_EQ(make_sphere()->tessellate(3).triangles.size(), 2u * 3 * 2 - 2 * 3);
}

TEST(Surfaces, FaceNormalsPointOutwards) {
  for (const auto& name : surface_names()) {
    const auto surface = make_surface(name);
    const IndexedMesh mesh = surface->tessellate(12);
    const auto faces = unit_face_normals(mesh);
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      const auto& t = mesh.triangles[f];
      ASSERT_NE(faces[f], glm::dvec3(0)) << name << ": a face without area";
      // The exact normal near the centroid (on a cube's edge a vertex's would name another face).
      const glm::dvec3 exact =
          surface->normal_at((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0);
      EXPECT_GT(glm::dot(faces[f], exact), 0) << name << " face " << f;
    }
  }
}

// A ray towards each vertex from outside along the exact normal meets the surface at the vertex.
TEST(Surfaces, RaysMeetTheExactSurfaceAtTheMeshVertices) {
  for (const auto& name : surface_names()) {
    const auto surface = make_surface(name);
    const IndexedMesh mesh = surface->tessellate(10);
    int hits = 0;
    for (const glm::dvec3& p : mesh.positions) {
      const glm::dvec3 n = surface->normal_at(p);
      EXPECT_NEAR(glm::length(n), 1, 1e-12);
      const int on_faces = (std::abs(p.x) == 1) + (std::abs(p.y) == 1) + (std::abs(p.z) == 1);
      if (name == "cube" && on_faces > 1) continue;  // on an edge the normal names one face of two
      const Ray ray{p + 0.05 * n, -0.7 * n};
      const auto hit = surface->intersect(ray);
      ASSERT_TRUE(hit) << name << " at " << p.x << " " << p.y << " " << p.z;
      EXPECT_NEAR(glm::length(hit->point - p), 0, 1e-8) << name;
      EXPECT_NEAR(hit->t, 0.05 / 0.7, 1e-8) << name;
      EXPECT_NEAR(glm::length(hit->normal - n), 0, 1e-6) << name;
      ++hits;
    }
    EXPECT_GT(hits, 20) << name;
  }
}

TEST(Surfaces, RaysMissBesideThemAndSeeTheNearSide) {
  for (const auto& name : surface_names()) {
    const auto surface = make_surface(name);
    EXPECT_FALSE(surface->intersect({{3, 3, 5}, {0, 0, -1}})) << name;
    EXPECT_FALSE(surface->intersect({{0.2, 0.1, 5}, {0, 0, 1}})) << name << ": behind the origin";
  }
  const auto sphere = make_sphere();
  const auto hit = sphere->intersect({{0.6, 0, 5}, {0, 0, -2}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.z, 0.8, 1e-12);
  EXPECT_NEAR(hit->t, (5 - 0.8) / 2, 1e-12);
  const auto torus = make_torus();
  const auto front = torus->intersect({{0, 0, 5}, {0, 0, -1}});
  ASSERT_TRUE(front);
  EXPECT_NEAR(front->point.z, 1 + kTorusTube, 1e-9) << "the outer rim of the tube";
  const auto through_hole = torus->intersect({{0, 5, 0}, {0, -1, 0}});
  EXPECT_FALSE(through_hole) << "down the axis through the hole";
  const auto tube = torus->intersect({{1, 5, 0}, {0, -1, 0}});
  ASSERT_TRUE(tube);
  EXPECT_NEAR(tube->point.y, kTorusTube, 1e-9);
  const auto saddle = make_saddle();
  const auto from_below = saddle->intersect({{0.5, 0.5, -3}, {0, 0, 1}});
  ASSERT_TRUE(from_below);
  EXPECT_NEAR(from_below->point.z, 0, 1e-12);
  EXPECT_LT(from_below->normal.z, 1.01);
  EXPECT_FALSE(saddle->intersect({{1.01, 0, 3}, {0, 0, -1}})) << "outside [-1,1]^2";
}

}  // namespace
}  // namespace cglab
