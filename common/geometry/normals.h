// Normals of a polygon mesh as lecture 7.4 computes them, and the vertex arrays each shading
// method draws.
//  - Face normal (flat shading): the slide's cross product of two edge vectors,
//        n = (v1 - v2) x (v2 - v3),
//    counter-clockwise vertices v1 v2 v3 give the outward normal; its length is twice the area.
//  - Vertex normal (Gouraud and Phong shading): at every vertex the average of the normals of the
//    adjacent faces ("Mittelung der Normalen angrenzender Flaechen"), limited by the crease angle
//    ("Limitierung durch Grenzwinkel"): a corner of face f averages the faces around its vertex
//    whose normal lies within `crease_degrees` of f's. So a vertex on a sharp edge (a cube's) gets
//    one normal per side, a vertex on a smooth surface one normal for all its faces.
// Zero-area triangles (collinear or coincident vertices) have no direction: their face normal is
// the zero vector, they take part in no average, and their own corners average every face around
// the vertex. No normal is ever NaN.
#pragma once
#include <vector>

#include "geometry/mesh.h"

namespace cglab {

// The slide's (v1 - v2) x (v2 - v3), written out component by component as the slide does.
glm::dvec3 face_normal(const glm::dvec3& v1, const glm::dvec3& v2, const glm::dvec3& v3);

// Per triangle: the unit face normal, or the zero vector where the triangle has no area (its
// edges are parallel to within 1e-12 of their lengths).
std::vector<glm::dvec3> unit_face_normals(const IndexedMesh& mesh);

// Per triangle corner (3 per triangle, in the triangles' order): the unit vertex normal, averaged
// over the adjacent faces within the crease angle of the corner's own face (0..180 degrees).
std::vector<glm::dvec3> vertex_normals(const IndexedMesh& mesh, double crease_degrees);

// Flat shading's arrays: three vertices of its own per triangle, each with the face normal, so
// that GL lights the provoking vertex with it (glShadeModel(GL_FLAT)).
Mesh flat_mesh(const IndexedMesh& mesh);
// Gouraud's and Phong's arrays: one vertex per position and vertex normal, shared by the
// triangles that have it (indices), so GL lights each of them once.
Mesh smooth_mesh(const IndexedMesh& mesh, double crease_degrees);

}  // namespace cglab
