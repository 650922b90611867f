#include "geometry/normals.h"

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>

#include "reference/lighting_model.h"

namespace cglab {

namespace {

// Faces whose normals differ by the rounding of equal directions still count as within 0 degrees.
constexpr double kCreaseSlack = 1e-12;

void add_vertex(Mesh& mesh, const glm::dvec3& p, const glm::dvec3& n) {
  mesh.positions.insert(mesh.positions.end(), {GLfloat(p.x), GLfloat(p.y), GLfloat(p.z)});
  mesh.normals.insert(mesh.normals.end(), {GLfloat(n.x), GLfloat(n.y), GLfloat(n.z)});
}

}  // namespace

glm::dvec3 face_normal(const glm::dvec3& v1, const glm::dvec3& v2, const glm::dvec3& v3) {
  return {(v1.y - v2.y) * (v2.z - v3.z) - (v1.z - v2.z) * (v2.y - v3.y),
          (v1.z - v2.z) * (v2.x - v3.x) - (v1.x - v2.x) * (v2.z - v3.z),
          (v1.x - v2.x) * (v2.y - v3.y) - (v1.y - v2.y) * (v2.x - v3.x)};
}

std::vector<glm::dvec3> unit_face_normals(const IndexedMesh& mesh) {
  std::vector<glm::dvec3> normals;
  normals.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 &v1 = mesh.positions[t[0]], &v2 = mesh.positions[t[1]], &v3 = mesh.positions[t[2]];
    const glm::dvec3 n = face_normal(v1, v2, v3);
    // |n| = |v1 - v2| |v2 - v3| sin(angle): a sine below 1e-12 leaves only rounding as direction.
    const bool has_area = glm::length(n) > 1e-12 * glm::length(v1 - v2) * glm::length(v2 - v3);
    normals.push_back(has_area ? lighting::safe_normalize(n) : glm::dvec3(0));
  }
  return normals;
}

std::vector<glm::dvec3> vertex_normals(const IndexedMesh& mesh, double crease_degrees) {
  const std::vector<glm::dvec3> faces = unit_face_normals(mesh);
  // The faces around each vertex, as offsets into one list.
  std::vector<int> first(mesh.positions.size() + 1, 0);
  for (const auto& t : mesh.triangles) {
    for (int v : t) ++first[v + 1];
  }
  for (size_t v = 0; v < mesh.positions.size(); ++v) first[v + 1] += first[v];
  std::vector<int> around(first.back()), filled(first.begin(), first.end() - 1);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int v : mesh.triangles[f]) around[filled[v]++] = int(f);
  }
  const double min_cosine = std::cos(crease_degrees * std::numbers::pi / 180) - kCreaseSlack;
  std::vector<glm::dvec3> normals;
  normals.reserve(mesh.triangles.size() * 3);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::dvec3& own = faces[f];
    for (int v : mesh.triangles[f]) {
      glm::dvec3 sum(0);
      for (int k = first[v]; k < first[v + 1]; ++k) {
        const glm::dvec3& other = faces[around[k]];
        if (other == glm::dvec3(0)) continue;
        if (own == glm::dvec3(0) || glm::dot(own, other) >= min_cosine) sum += other;
      }
      const glm::dvec3 n = lighting::safe_normalize(sum);
      normals.push_back(n == glm::dvec3(0) ? own : n);  // opposite faces (crease 180) may cancel
    }
  }
  return normals;
}

Mesh flat_mesh(const IndexedMesh& mesh) {
  const std::vector<glm::dvec3> faces = unit_face_normals(mesh);
  Mesh arrays;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int v : mesh.triangles[f]) add_vertex(arrays, mesh.positions[v], faces[f]);
  }
  return arrays;
}

Mesh smooth_mesh(const IndexedMesh& mesh, double crease_degrees) {
  const std::vector<glm::dvec3> normals = vertex_normals(mesh, crease_degrees);
  Mesh arrays;
  // Corners of one vertex with bit-equal normals (the same faces averaged) share a GL vertex.
  std::map<std::pair<int, std::array<double, 3>>, GLuint> shared;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      const glm::dvec3& n = normals[3 * f + k];
      const auto [it, inserted] = shared.try_emplace({v, {n.x, n.y, n.z}}, GLuint(arrays.positions.size() / 3));
      if (inserted) add_vertex(arrays, mesh.positions[v], n);
      arrays.indices.push_back(it->second);
    }
  }
  return arrays;
}

}  // namespace cglab
