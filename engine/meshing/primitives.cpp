#include "engine/meshing/primitives.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "engine/core/error.h"

namespace headscan {

TriangleMesh icosphere(int subdivisions, double radius, const Vec3d& center) {
  if (subdivisions < 0 || subdivisions > 10)
    throw InputError(std::string("icosphere"),
                     "subdivisions must be 0 to 10 (got " + std::to_string(subdivisions) + ")");
  if (!std::isfinite(radius) || !(radius > 0.0))
    throw InputError(std::string("icosphere"), "radius must be finite and positive");
  if (!center.allFinite()) throw InputError(std::string("icosphere"), "centre must be finite");
  // The 12 corners (0, +-1, +-phi) cyclically permuted, and the 20 faces,
  // each listed counter-clockwise seen from outside.
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Vec3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                          {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                          {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                          {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3d& p : v)
    p.normalize();
  for (int level = 0; level < subdivisions; ++level) {
    // One midpoint per edge, shared by its two faces, so the mesh stays welded.
    std::unordered_map<std::uint64_t, int> midpoints;
    midpoints.reserve(f.size() * 2);
    auto midpoint = [&](int a, int b) {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                static_cast<std::uint32_t>(std::max(a, b));
      const auto [it, fresh] = midpoints.emplace(key, static_cast<int>(v.size()));
      if (fresh) v.push_back((v[a] + v[b]).normalized());
      return it->second;
    };
    std::vector<Vec3i> next;
    next.reserve(f.size() * 4);
    for (const Vec3i& tri : f) {
      const int ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]),
                ca = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], ab, ca});
      next.push_back({tri[1], bc, ab});
      next.push_back({tri[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  TriangleMesh mesh;
  mesh.vertices.reserve(v.size());
  for (const Vec3d& p : v)
    mesh.vertices.push_back((center + radius * p).cast<float>());
  mesh.faces = std::move(f);
  return mesh;
}

TriangleMesh heightFieldGrid(int n, double spacing, const Eigen::Vector2d& origin,
                             const std::function<double(double, double)>& height) {
  if (n < 2) throw InputError(std::string("heightFieldGrid"), "needs at least 2 x 2 vertices");
  if (!std::isfinite(spacing) || !(spacing > 0.0))
    throw InputError(std::string("heightFieldGrid"), "spacing must be finite and positive");
  TriangleMesh m;
  m.vertices.reserve(std::size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = origin.x() + i * spacing, y = origin.y() + j * spacing;
      m.vertices.emplace_back(float(x), float(y), float(height(x, y)));
    }
  m.faces.reserve(std::size_t(n - 1) * (n - 1) * 2);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      m.faces.emplace_back(a, a + 1, a + n + 1);
      m.faces.emplace_back(a, a + n + 1, a + n);
    }
  return m;
}

}  // namespace headscan
