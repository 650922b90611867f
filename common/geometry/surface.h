// Curved surfaces twice: exactly (a ray meets the analytic surface, which has an exact normal) and
// as a polygon mesh with `tessellation` as the quality knob (lecture 7.4: "Schattierungsverfahren
// und Polygonaufloesung (Tesselierung) sind austauschbar im Hinblick auf Bildqualitaet").
// The shading demo draws the mesh and compares it with the exact surface lit per pixel.
//
// Every mesh vertex lies on the exact surface. Meshes are welded (a vertex shared by all faces
// around it, also across seams and at poles) and counter-clockwise seen from outside; grid cells
// split along the diagonal from corner (i, j) to (i+1, j+1) into (i,j) (i+1,j) (i+1,j+1) and
// (i,j) (i+1,j+1) (i,j+1). No triangle repeats a vertex (pole cells are single triangles).
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"

namespace cglab {

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // need not be unit
};

struct SurfaceHit {
  double t;           // origin + t * direction
  glm::dvec3 point;   // on the surface
  glm::dvec3 normal;  // unit, outward (the side the mesh's counter-clockwise faces point to)
};

class Surface {
 public:
  virtual ~Surface() = default;
  virtual std::string name() const = 0;
  // The polygon mesh; tessellation >= kMinTessellation.
  virtual IndexedMesh tessellate(int tessellation) const = 0;
  // The nearest hit with t > 0, or none.
  virtual std::optional<SurfaceHit> intersect(const Ray& ray) const = 0;
  // The exact unit normal at a point of the surface.
  virtual glm::dvec3 normal_at(const glm::dvec3& point) const = 0;
};

constexpr int kMinTessellation = 3;

// The unit sphere around the origin, poles on the y axis: `tessellation` slices around,
// max(2, tessellation / 2) stacks from pole to pole.
std::unique_ptr<Surface> make_sphere();
// A torus around the y axis: ring radius 1, tube radius kTorusTube; `tessellation` segments
// around the ring, max(3, tessellation / 2) around the tube.
constexpr double kTorusTube = 0.4;
std::unique_ptr<Surface> make_torus();
// The cube [-1,1]^3: `tessellation` x `tessellation` cells per face. Its edges are the creases of
// normals.h: flat faces meet at 90 degrees.
std::unique_ptr<Surface> make_cube();
// An open saddle z = (x^2 - y^2) / 2 over [-1,1]^2 (normal towards +z): `tessellation` x
// `tessellation` cells. Its border vertices have faces on one side only.
std::unique_ptr<Surface> make_saddle();

// The surface names ("sphere", "torus", "cube", "saddle") in this order, and the one of a name.
const std::vector<std::string>& surface_names();
std::unique_ptr<Surface> make_surface(const std::string& name);  // throws RuntimeError for others

// The mesh of points(i, j), i in [0, cells_i], j in [0, cells_j], welded: grid points whose
// positions are bit for bit equal become one vertex, and cells that collapse lose their
// triangles with a repeated vertex.
IndexedMesh grid_mesh(int cells_i, int cells_j, const std::function<glm::dvec3(int, int)>& point);
// Merges vertices with bit-for-bit equal positions and drops triangles that then repeat a vertex.
IndexedMesh weld(const IndexedMesh& mesh);

}  // namespace cglab
