// Mesh statistics. Edges are found by sorting the 3F half-edges by their
// undirected key (one pass, no hash map), components by union-find over
// vertices, and non-manifold vertices by union-find over face corners: two
// corners at the same vertex join when their faces share an edge through it,
// so a vertex whose corners end in more than one set is a "bow tie".

#include "engine/io/mesh_stats.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

namespace headscan {

namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];  // path halving
      x = parent_[x];
    }
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

struct HalfEdge {
  std::uint64_t key;  // min(a,b) << 32 | max(a,b)
  std::uint32_t face;
  std::uint8_t corner;  // the edge runs from corner to corner+1 (mod 3)
  bool forward;         // a < b in the face's own order
};

bool validFace(const Vec3i& f, std::size_t n) {
  for (int k = 0; k < 3; ++k)
    if (f[k] < 0 || static_cast<std::size_t>(f[k]) >= n) return false;
  return true;
}

}  // namespace

std::size_t labelFaceComponents(const TriangleMesh& mesh, std::vector<int>& faceLabel) {
  const std::size_t nv = mesh.vertices.size();
  UnionFind uf(nv);
  for (const Vec3i& f : mesh.faces) {
    if (!validFace(f, nv)) continue;
    uf.unite(static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[1]));
    uf.unite(static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[2]));
  }
  std::vector<int> rootLabel(nv, -1);
  int next = 0;
  faceLabel.assign(mesh.faces.size(), -1);
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const Vec3i& f = mesh.faces[i];
    if (!validFace(f, nv)) continue;
    const std::size_t r = uf.find(static_cast<std::size_t>(f[0]));
    if (rootLabel[r] < 0) rootLabel[r] = next++;
    faceLabel[i] = rootLabel[r];
  }
  return static_cast<std::size_t>(next);
}

MeshStats computeMeshStats(const TriangleMesh& mesh) {
  MeshStats s;
  const std::size_t nv = mesh.vertices.size();
  s.vertices = nv;
  s.faces = mesh.faces.size();
  s.bounds = mesh.bounds();

  std::vector<HalfEdge> edges;
  edges.reserve(3 * mesh.faces.size());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const Vec3i& f = mesh.faces[i];
    if (!validFace(f, nv)) {
      ++s.degenerate_faces;
      continue;
    }
    const Vec3d a = mesh.vertices[f[0]].cast<double>();
    const Vec3d b = mesh.vertices[f[1]].cast<double>();
    const Vec3d c = mesh.vertices[f[2]].cast<double>();
    const Vec3d cr = (b - a).cross(c - a);
    s.area += 0.5 * cr.norm();
    // Divergence theorem: each face adds the signed volume of the tetrahedron
    // it spans with the origin.
    s.volume += a.dot(b.cross(c)) / 6.0;
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || cr.squaredNorm() == 0.0) {
      ++s.degenerate_faces;
    }
    for (int k = 0; k < 3; ++k) {
      const auto u = static_cast<std::uint32_t>(f[k]);
      const auto v = static_cast<std::uint32_t>(f[(k + 1) % 3]);
      if (u == v) continue;  // a collapsed edge is no edge
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
      edges.push_back({key, static_cast<std::uint32_t>(i), static_cast<std::uint8_t>(k), u < v});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });

  UnionFind corners(3 * mesh.faces.size());
  auto cornerAt = [&](const HalfEdge& e, bool start) {
    return 3 * static_cast<std::size_t>(e.face) + (start ? e.corner : (e.corner + 1) % 3);
  };
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key)
      ++j;
    const std::size_t count = j - i;
    if (count == 1)
      ++s.boundary_edges;
    else if (count >= 3)
      ++s.non_manifold_edges;
    else if (edges[i].forward == edges[i + 1].forward)
      ++s.inconsistent_orientation_edges;
    // Join the corners at each end of the edge across the faces sharing it.
    for (std::size_t k = i + 1; k < j; ++k) {
      const HalfEdge& a = edges[i];
      const HalfEdge& b = edges[k];
      // The corner of `a` at the edge's smaller vertex matches the corner of
      // `b` at that same vertex: start or end depending on each direction.
      corners.unite(cornerAt(a, a.forward), cornerAt(b, b.forward));
      corners.unite(cornerAt(a, !a.forward), cornerAt(b, !b.forward));
    }
    i = j;
  }

  std::vector<std::size_t> firstRoot(nv, SIZE_MAX);
  std::vector<char> bowTie(nv, 0);
  UnionFind vertexSets(nv);
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const Vec3i& f = mesh.faces[i];
    if (!validFace(f, nv)) continue;
    vertexSets.unite(static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[1]));
    vertexSets.unite(static_cast<std::size_t>(f[0]), static_cast<std::size_t>(f[2]));
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(f[k]);
      const std::size_t r = corners.find(3 * i + static_cast<std::size_t>(k));
      if (firstRoot[v] == SIZE_MAX)
        firstRoot[v] = r;
      else if (firstRoot[v] != r)
        bowTie[v] = 1;
    }
  }
  s.non_manifold_vertices = static_cast<std::size_t>(std::count(bowTie.begin(), bowTie.end(), 1));
  std::vector<char> isRoot(nv, 0);
  for (std::size_t v = 0; v < nv; ++v)
    if (firstRoot[v] != SIZE_MAX) {
      const std::size_t r = vertexSets.find(v);
      if (!isRoot[r]) {
        isRoot[r] = 1;
        ++s.components;
      }
    }
  s.watertight = s.faces > 0 && s.boundary_edges == 0 && s.non_manifold_edges == 0 &&
                 s.inconsistent_orientation_edges == 0;
  return s;
}

}  // namespace headscan
