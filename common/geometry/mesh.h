// Geometry with vertex normals for the lighting and shading demos: a tessellated unit sphere
// (optionally cut open) and a tessellated square, and the indexed triangle meshes of surface.h
// turned into vertex arrays by normals.h. The tessellation is the demos' quality knob:
// fixed-function GL lights per vertex (Gouraud), so a coarse mesh shows its facets in the highlights.
#pragma once
#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "backends/gl.h"

namespace cglab {

// Vertex arrays, counter-clockwise seen from the side the normals point to: GL_TRIANGLES over the
// arrays in order, or over `indices` where there are any.
struct Mesh {
  std::vector<GLfloat> positions;  // x y z per vertex
  std::vector<GLfloat> normals;    // unit, x y z per vertex
  std::vector<GLfloat> colours;    // r g b a per vertex (the glColor GL_COLOR_MATERIAL reads), or none
  std::vector<GLuint> indices;     // three per triangle, or none

  size_t triangles() const { return (indices.empty() ? positions.size() / 3 : indices.size()) / 3; }
};

// Triangles over shared vertices (the polygon mesh of lecture 7.4: a vertex belongs to every face
// around it), counter-clockwise seen from outside. Normals are computed from it (normals.h).
struct IndexedMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<int, 3>> triangles;  // indices into positions
};

// A grid's cells as two triangles each, row by row: calls corner(i, j) for the six corners of
// each cell (i, j), i in [first_i, end_i), j in [first_j, end_j); counter-clockwise seen with i
// to the right and j up.
template <typename Corner>
void for_each_cell_corner(int first_i, int end_i, int first_j, int end_j, Corner&& corner) {
  for (int j = first_j; j < end_j; ++j) {
    for (int i = first_i; i < end_i; ++i) {
      corner(i, j);
      corner(i + 1, j);
      corner(i + 1, j + 1);
      corner(i, j);
      corner(i + 1, j + 1);
      corner(i, j + 1);
    }
  }
}

// The unit sphere around the origin, its poles on the y axis: `slices` around, `stacks` from pole
// to pole. `open_degrees` > 0 leaves out the cap within that angle of the +y pole (an open bowl
// whose inside shows the back faces).
Mesh sphere_mesh(int slices, int stacks, double open_degrees = 0);

// The square [-1,1]^2 in the plane z = 0, normal +z, `cells` x `cells` quads.
Mesh square_mesh(int cells);

// Draws the mesh through client-side vertex, normal (and colour) arrays.
void draw_mesh(const Mesh& mesh);

}  // namespace cglab
