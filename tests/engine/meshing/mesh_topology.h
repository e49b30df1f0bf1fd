#pragma once
// Test helper: a mesh's topology counted directly from its faces (edge uses,
// vertex fans, components), independent of engine/io/mesh_stats so the
// meshing tests check the mesher against a second, simple implementation.

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <vector>

#include "engine/core/mesh.h"

namespace headscan::test {

struct Topology {
  std::size_t boundary_edges = 0;         // undirected edges with one face
  std::size_t non_manifold_edges = 0;     // with three or more faces
  std::size_t misoriented_edges = 0;      // a directed edge used twice
  std::size_t non_manifold_vertices = 0;  // faces round a vertex form several fans
  std::size_t degenerate_faces = 0;       // repeated index or zero area
  std::size_t unused_vertices = 0;
  std::size_t components = 0;  // over faces, joined by shared vertices
  std::size_t edges = 0;
  long euler = 0;  // V - E + F (used vertices)
  double area = 0.0;
  double volume = 0.0;                        // signed, divergence theorem
  std::vector<std::pair<int, int>> boundary;  // the boundary edges
  bool closedManifold() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0 &&
           non_manifold_vertices == 0;
  }
};

inline int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a)
    a = parent[a] = parent[parent[a]];
  return a;
}

inline Topology computeTopology(const TriangleMesh& mesh) {
  Topology t;
  const int n = static_cast<int>(mesh.vertices.size());
  auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  };
  std::unordered_map<std::uint64_t, int> directed;
  std::unordered_map<std::uint64_t, int> undirected;
  directed.reserve(mesh.faces.size() * 3);
  undirected.reserve(mesh.faces.size() * 2);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(n, 0);
  // Per vertex, the link edges (b, c) of its faces (v, b, c).
  std::vector<std::vector<std::pair<int, int>>> link(n);
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[f[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[f[2]].cast<double>();
    const double doubleArea = (b - a).cross(c - a).norm();
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || doubleArea == 0.0) ++t.degenerate_faces;
    t.area += 0.5 * doubleArea;
    t.volume += a.dot(b.cross(c)) / 6.0;
    for (int k = 0; k < 3; ++k) {
      const int u = f[k], v = f[(k + 1) % 3], w = f[(k + 2) % 3];
      used[u] = 1;
      if (++directed[key(u, v)] == 2) ++t.misoriented_edges;
      ++undirected[key(std::min(u, v), std::max(u, v))];
      link[u].push_back({v, w});
      parent[findRoot(parent, u)] = findRoot(parent, v);
    }
  }
  for (const auto& [k, count] : undirected) {
    if (count == 1) {
      ++t.boundary_edges;
      t.boundary.push_back({static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu)});
    }
    if (count >= 3) ++t.non_manifold_edges;
  }
  t.edges = undirected.size();
  std::size_t usedCount = 0;
  for (int v = 0; v < n; ++v) {
    if (!used[v]) {
      ++t.unused_vertices;
      continue;
    }
    ++usedCount;
    if (findRoot(parent, v) == v) ++t.components;
    // Fans round v: components of its link graph.
    auto& l = link[v];
    std::vector<int> ids;
    for (auto [b, c] : l) {
      ids.push_back(b);
      ids.push_back(c);
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::vector<int> p(ids.size());
    std::iota(p.begin(), p.end(), 0);
    auto idx = [&ids](int x) {
      return static_cast<int>(std::lower_bound(ids.begin(), ids.end(), x) - ids.begin());
    };
    for (auto [b, c] : l)
      p[findRoot(p, idx(b))] = findRoot(p, idx(c));
    int fans = 0;
    for (int i = 0; i < static_cast<int>(p.size()); ++i)
      if (findRoot(p, i) == i) ++fans;
    if (fans > 1) ++t.non_manifold_vertices;
  }
  t.euler = static_cast<long>(usedCount) - static_cast<long>(t.edges) +
            static_cast<long>(mesh.faces.size());
  return t;
}

}  // namespace headscan::test
