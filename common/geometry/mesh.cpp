#include "geometry/mesh.h"

#include <cmath>
#include <numbers>

namespace cglab {

namespace {

void add_vertex(Mesh& mesh, double x, double y, double z, double nx, double ny, double nz) {
  mesh.positions.insert(mesh.positions.end(), {GLfloat(x), GLfloat(y), GLfloat(z)});
  mesh.normals.insert(mesh.normals.end(), {GLfloat(nx), GLfloat(ny), GLfloat(nz)});
}

}  // namespace

Mesh sphere_mesh(int slices, int stacks, double open_degrees) {
  Mesh mesh;
  const double first_polar = open_degrees * std::numbers::pi / 180;
  const auto point = [&](int slice, int stack) {
    const double polar = first_polar + (std::numbers::pi - first_polar) * stack / stacks;  // from +y
    const double around = 2 * std::numbers::pi * slice / slices;
    const double x = std::sin(polar) * std::sin(around);
    const double y = std::cos(polar);
    const double z = std::sin(polar) * std::cos(around);
    return std::array<double, 3>{x, y, z};
  };
  const auto add = [&](int slice, int stack) {
    const auto p = point(slice, stack);
    add_vertex(mesh, p[0], p[1], p[2], p[0], p[1], p[2]);
  };
  for (int stack = 0; stack < stacks; ++stack) {
    for (int slice = 0; slice < slices; ++slice) {
      // Seen from outside, +around runs to the right and +stack downwards: counter-clockwise.
      add(slice, stack);
      add(slice, stack + 1);
      add(slice + 1, stack + 1);
      add(slice, stack);
      add(slice + 1, stack + 1);
      add(slice + 1, stack);
    }
  }
  return mesh;
}

Mesh square_mesh(int cells) {
  Mesh mesh;
  for_each_cell_corner(0, cells, 0, cells,
                       [&](int i, int j) { add_vertex(mesh, -1 + 2.0 * i / cells, -1 + 2.0 * j / cells, 0, 0, 0, 1); });
  return mesh;
}

void draw_mesh(const Mesh& mesh) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  if (!mesh.colours.empty()) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, mesh.colours.data());
  }
  if (mesh.indices.empty()) {
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(mesh.positions.size() / 3));
  } else {
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
  }
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace cglab
