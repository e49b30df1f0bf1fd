#pragma once
// Meshes built in code for the comparison tests (PMP's habit): spheres by
// icosahedron subdivision, flat grid patches.

#include <cmath>
#include <map>
#include <utility>

#include "engine/core/mesh.h"

namespace headscan::test {

/// Unit icosahedron subdivided `levels` times, projected on a sphere of `radius`
/// about `center`; outward-oriented and closed.
inline TriangleMesh icosphere(int levels, double radius = 1.0,
                              const Vec3d& center = Vec3d::Zero()) {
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
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int i = static_cast<int>(v.size()) - 1;
      mid.emplace(key, i);
      return i;
    };
    std::vector<Vec3i> next;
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
  for (const Vec3d& p : v)
    mesh.vertices.push_back((center + radius * p).cast<float>());
  mesh.faces = f;
  return mesh;
}

/// A flat n x n grid of squares (two triangles each) of side `size` in the
/// plane z = `z`, corner at the origin, normal +z.
inline TriangleMesh gridPatch(int n, double size, double z = 0.0) {
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      mesh.vertices.push_back(Vec3f(static_cast<float>(size * i / n),
                                    static_cast<float>(size * j / n), static_cast<float>(z)));
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

}  // namespace headscan::test
