#include "geometry/surface.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <unordered_map>

#include "core/errors.h"

namespace cglab {

namespace {

// The smaller root t > 0 of a t^2 + b t + c = 0 that `accept` takes, in the numerically stable form.
template <typename Accept>
std::optional<double> first_root(double a, double b, double c, Accept&& accept) {
  double roots[2];
  int count = 0;
  if (a == 0) {
    if (b == 0) return std::nullopt;
    roots[count++] = -c / b;
  } else {
    const double discriminant = b * b - 4 * a * c;
    if (discriminant < 0) return std::nullopt;
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    if (q != 0) roots[count++] = c / q;
    roots[count++] = q / a;
  }
  std::sort(roots, roots + count);
  for (int i = 0; i < count; ++i) {
    if (roots[i] > 0 && accept(roots[i])) return roots[i];
  }
  return std::nullopt;
}

class Sphere final : public Surface {
 public:
  std::string name() const override { return "sphere"; }
  IndexedMesh tessellate(int tessellation) const override {
    const int slices = tessellation, stacks = std::max(2, tessellation / 2);
    return grid_mesh(slices, stacks, [&](int i, int j) {
      // j from the -y pole (0) to the +y pole (stacks), i around: counter-clockwise from outside.
      if (j == 0) return glm::dvec3(0, -1, 0);
      if (j == stacks) return glm::dvec3(0, 1, 0);
      const double polar = std::numbers::pi * (1 - double(j) / stacks);  // from +y
      const double around = 2 * std::numbers::pi * (i % slices) / slices;
      return glm::dvec3(std::sin(polar) * std::sin(around), std::cos(polar), std::sin(polar) * std::cos(around));
    });
  }
  std::optional<SurfaceHit> intersect(const Ray& ray) const override {
    const glm::dvec3& o = ray.origin;
    const glm::dvec3& d = ray.direction;
    const auto t = first_root(glm::dot(d, d), 2 * glm::dot(o, d), glm::dot(o, o) - 1, [](double) { return true; });
    if (!t) return std::nullopt;
    const glm::dvec3 p = o + *t * d;
    return SurfaceHit{*t, p, normal_at(p)};
  }
  glm::dvec3 normal_at(const glm::dvec3& point) const override { return glm::normalize(point); }
};

class Torus final : public Surface {
 public:
  std::string name() const override { return "torus"; }
  IndexedMesh tessellate(int tessellation) const override {
    const int ring = tessellation, tube = std::max(3, tessellation / 2);
    return grid_mesh(ring, tube, [&](int i, int j) {
      const double around = 2 * std::numbers::pi * (i % ring) / ring, across = 2 * std::numbers::pi * (j % tube) / tube;
      const double distance = 1 + kTorusTube * std::cos(across);  // from the y axis
      return glm::dvec3(distance * std::sin(around), kTorusTube * std::sin(across), distance * std::cos(around));
    });
  }
  // Sphere tracing with the torus's exact distance function: a step never passes the surface.
  std::optional<SurfaceHit> intersect(const Ray& ray) const override {
    const double length = glm::length(ray.direction);
    const glm::dvec3 o = ray.origin, d = ray.direction / length;
    const double bound = 1 + kTorusTube;  // the bounding sphere
    const double b = glm::dot(o, d), c = glm::dot(o, o) - bound * bound;
    const double discriminant = b * b - c;
    if (discriminant < 0) return std::nullopt;
    const double exit = -b + std::sqrt(discriminant);
    if (exit <= 0) return std::nullopt;
    double s = std::max(0.0, -b - std::sqrt(discriminant));
    for (int step = 0; step < 100000 && s <= exit; ++step) {
      const glm::dvec3 p = o + s * d;
      const double distance = glm::length(glm::dvec2(std::hypot(p.x, p.z) - 1, p.y)) - kTorusTube;
      if (distance < 1e-10) {
        if (s == 0) break;  // the origin inside the tube: no hit in front
        return SurfaceHit{s / length, p, normal_at(p)};
      }
      s += distance;
    }
    return std::nullopt;
  }
  glm::dvec3 normal_at(const glm::dvec3& point) const override {
    const glm::dvec3 ring = glm::normalize(glm::dvec3(point.x, 0, point.z));
    return glm::normalize(point - ring);
  }
};

class Cube final : public Surface {
 public:
  std::string name() const override { return "cube"; }
  IndexedMesh tessellate(int tessellation) const override {
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    // Each face: its normal and two edge directions with first x second = normal.
    const glm::dvec3 faces[6][3] = {{x, y, z}, {-x, z, y}, {y, z, x}, {-y, x, z}, {z, x, y}, {-z, y, x}};
    IndexedMesh cube;
    for (const auto& face : faces) {
      const IndexedMesh part = grid_mesh(tessellation, tessellation, [&](int i, int j) {
        return face[0] + (-1 + 2.0 * i / tessellation) * face[1] + (-1 + 2.0 * j / tessellation) * face[2];
      });
      const int offset = int(cube.positions.size());
      cube.positions.insert(cube.positions.end(), part.positions.begin(), part.positions.end());
      for (const auto& t : part.triangles) cube.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }
    return weld(cube);  // the faces share their edges
  }
  std::optional<SurfaceHit> intersect(const Ray& ray) const override {
    double near = -INFINITY, far = INFINITY;
    int near_axis = 0, far_axis = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double o = ray.origin[axis], d = ray.direction[axis];
      if (d == 0) {
        if (std::abs(o) > 1) return std::nullopt;
        continue;
      }
      const double t0 = std::min((-1 - o) / d, (1 - o) / d), t1 = std::max((-1 - o) / d, (1 - o) / d);
      if (t0 > near) near = t0, near_axis = axis;
      if (t1 < far) far = t1, far_axis = axis;
    }
    if (near > far || far <= 0) return std::nullopt;
    const double t = near > 0 ? near : far;
    glm::dvec3 p = ray.origin + t * ray.direction;
    const int axis = near > 0 ? near_axis : far_axis;
    p[axis] = std::copysign(1.0, p[axis]);  // exactly on the face
    glm::dvec3 normal(0);
    normal[axis] = p[axis];
    return SurfaceHit{t, p, normal};
  }
  glm::dvec3 normal_at(const glm::dvec3& point) const override {
    const glm::dvec3 a = glm::abs(point);
    const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    glm::dvec3 normal(0);
    normal[axis] = std::copysign(1.0, point[axis]);
    return normal;
  }
};

class Saddle final : public Surface {
 public:
  std::string name() const override { return "saddle"; }
  IndexedMesh tessellate(int tessellation) const override {
    return grid_mesh(tessellation, tessellation, [&](int i, int j) {
      const double x = -1 + 2.0 * i / tessellation, y = -1 + 2.0 * j / tessellation;
      return glm::dvec3(x, y, (x * x - y * y) / 2);
    });
  }
  // (o + t d) on z = (x^2 - y^2) / 2 is a quadratic in t; the hit must lie over [-1,1]^2.
  std::optional<SurfaceHit> intersect(const Ray& ray) const override {
    const glm::dvec3& o = ray.origin;
    const glm::dvec3& d = ray.direction;
    const auto t = first_root((d.x * d.x - d.y * d.y) / 2, o.x * d.x - o.y * d.y - d.z,
                              (o.x * o.x - o.y * o.y) / 2 - o.z, [&](double t) {
                                const glm::dvec3 p = o + t * d;
                                return std::abs(p.x) <= 1 && std::abs(p.y) <= 1;
                              });
    if (!t) return std::nullopt;
    const glm::dvec3 p = o + *t * d;
    return SurfaceHit{*t, p, normal_at(p)};
  }
  glm::dvec3 normal_at(const glm::dvec3& point) const override {
    return glm::normalize(glm::dvec3(-point.x, point.y, 1));  // (-dz/dx, -dz/dy, 1)
  }
};

// A position's bits, with -0 as +0: the key that welds equal positions.
struct PositionKey {
  std::uint64_t bits[3];
  explicit PositionKey(const glm::dvec3& p) {
    for (int i = 0; i < 3; ++i) {
      const double v = p[i] == 0 ? 0.0 : p[i];
      std::memcpy(&bits[i], &v, sizeof v);
    }
  }
  bool operator==(const PositionKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return std::hash<std::uint64_t>()(k.bits[0] ^ (k.bits[1] * 0x9e3779b97f4a7c15ull) ^ (k.bits[2] << 21));
  }
};

}  // namespace

std::unique_ptr<Surface> make_sphere() { return std::make_unique<Sphere>(); }
std::unique_ptr<Surface> make_torus() { return std::make_unique<Torus>(); }
std::unique_ptr<Surface> make_cube() { return std::make_unique<Cube>(); }
std::unique_ptr<Surface> make_saddle() { return std::make_unique<Saddle>(); }

const std::vector<std::string>& surface_names() {
  static const std::vector<std::string> names{"sphere", "torus", "cube", "saddle"};
  return names;
}

std::unique_ptr<Surface> make_surface(const std::string& name) {
  if (name == "sphere") return make_sphere();
  if (name == "torus") return make_torus();
  if (name == "cube") return make_cube();
  if (name == "saddle") return make_saddle();
  throw RuntimeError("no surface " + name);
}

IndexedMesh grid_mesh(int cells_i, int cells_j, const std::function<glm::dvec3(int, int)>& point) {
  IndexedMesh grid;
  for (int j = 0; j <= cells_j; ++j) {
    for (int i = 0; i <= cells_i; ++i) grid.positions.push_back(point(i, j));
  }
  const auto index = [&](int i, int j) { return j * (cells_i + 1) + i; };
  for (int j = 0; j < cells_j; ++j) {
    for (int i = 0; i < cells_i; ++i) {
      grid.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      grid.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  return weld(grid);
}

IndexedMesh weld(const IndexedMesh& mesh) {
  IndexedMesh welded;
  std::unordered_map<PositionKey, int, PositionHash> first;
  std::vector<int> remap(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto [it, inserted] = first.try_emplace(PositionKey(mesh.positions[v]), int(welded.positions.size()));
    if (inserted) welded.positions.push_back(mesh.positions[v]);
    remap[v] = it->second;
  }
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> w{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (w[0] != w[1] && w[1] != w[2] && w[0] != w[2]) welded.triangles.push_back(w);
  }
  return welded;
}

}  // namespace cglab
