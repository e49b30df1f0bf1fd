#include "engine/meshing/hole_filling.h"

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

#include "engine/core/error.h"

namespace headscan {

namespace {

constexpr double kPi = std::numbers::pi;

using Key = std::uint64_t;
Key edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<Key>(lo) << 32) | hi;
}

// A boundary loop in the orientation the patch's faces take: the mesh's face
// beside loop edge (v[i], v[i+1]) runs it the other way, and opposite[i] is
// that face's third vertex (for the dihedral angle across the loop).
struct Loop {
  std::vector<int> v;
  std::vector<int> opposite;
};

// Liepa's weight of a triangulation: the largest dihedral angle between
// neighbouring triangles first, then the total area.
struct Weight {
  double angle = std::numeric_limits<double>::infinity();
  double area = std::numeric_limits<double>::infinity();
  bool operator<(const Weight& o) const {
    return angle < o.angle || (angle == o.angle && area < o.area);
  }
};

Eigen::Vector3d pos(const TriangleMesh& m, int i) {
  return m.vertices[static_cast<std::size_t>(i)].cast<double>();
}

// Unit normal and area of triangle (a, b, c); zero normal when degenerate.
void triangle(const TriangleMesh& m, int a, int b, int c, Eigen::Vector3d& n, double& area) {
  const Eigen::Vector3d cr = (pos(m, b) - pos(m, a)).cross(pos(m, c) - pos(m, a));
  const double len = cr.norm();
  area = 0.5 * len;
  n = len > 0 ? Eigen::Vector3d(cr / len) : Eigen::Vector3d::Zero();
}

// Angle between two oriented faces' normals: 0 where one continues the other
// flat, pi where it folds back onto it.
double dihedral(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  if (n1.isZero() || n2.isZero()) return kPi;
  return std::acos(std::clamp(n1.dot(n2), -1.0, 1.0));
}

// The minimum-weight triangulation of the loop's polygon (Barequet & Sharir;
// Liepa's weight). False when every triangulation would repeat an edge the
// mesh already has.
bool triangulate(const TriangleMesh& mesh, const Loop& loop,
                 const std::unordered_set<Key>& mesh_edges, std::vector<std::array<int, 3>>& out) {
  const int n = static_cast<int>(loop.v.size());
  const auto N = static_cast<std::size_t>(n);
  std::vector<Weight> W(N * N);
  std::vector<int> best(N * N, -1);
  auto at = [N](int i, int k) {
    return static_cast<std::size_t>(i) * N + static_cast<std::size_t>(k);
  };
  for (int i = 0; i + 1 < n; ++i)
    W[at(i, i + 1)] = Weight{0.0, 0.0};
  // The normal of the triangle on the other side of chord (i, k) inside the
  // sub-polygon i..k: the mesh's face for a loop edge, else the chosen one.
  auto innerNormal = [&](int i, int k, Eigen::Vector3d& n_out) {
    if (k == i + 1) {
      double a;
      triangle(mesh, loop.v[static_cast<std::size_t>(k)], loop.v[static_cast<std::size_t>(i)],
               loop.opposite[static_cast<std::size_t>(i)], n_out, a);
      return;
    }
    const int m = best[at(i, k)];
    double a;
    triangle(mesh, loop.v[static_cast<std::size_t>(i)], loop.v[static_cast<std::size_t>(m)],
             loop.v[static_cast<std::size_t>(k)], n_out, a);
  };
  for (int len = 2; len < n; ++len) {
    for (int i = 0; i + len < n; ++i) {
      const int k = i + len;
      const bool chord = !(i == 0 && k == n - 1);
      if (chord && mesh_edges.count(edgeKey(loop.v[static_cast<std::size_t>(i)],
                                            loop.v[static_cast<std::size_t>(k)])))
        continue;  // W stays infinite
      Weight w_best;
      int m_best = -1;
      for (int m = i + 1; m < k; ++m) {
        const Weight& a = W[at(i, m)];
        const Weight& b = W[at(m, k)];
        if (!std::isfinite(a.area) || !std::isfinite(b.area)) continue;
        Eigen::Vector3d nt;
        double area;
        triangle(mesh, loop.v[static_cast<std::size_t>(i)], loop.v[static_cast<std::size_t>(m)],
                 loop.v[static_cast<std::size_t>(k)], nt, area);
        Eigen::Vector3d n1, n2;
        innerNormal(i, m, n1);
        innerNormal(m, k, n2);
        double angle = std::max({a.angle, b.angle, dihedral(nt, n1), dihedral(nt, n2)});
        if (!chord) {
          // The last triangle also meets the mesh across the loop's closing edge.
          Eigen::Vector3d n3;
          double a3;
          triangle(mesh, loop.v[0], loop.v[N - 1], loop.opposite[N - 1], n3, a3);
          angle = std::max(angle, dihedral(nt, n3));
        }
        const Weight w{angle, a.area + b.area + area};
        if (w < w_best) {
          w_best = w;
          m_best = m;
        }
      }
      W[at(i, k)] = w_best;
      best[at(i, k)] = m_best;
    }
  }
  if (best[at(0, n - 1)] < 0) return false;
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, k] = stack.back();
    stack.pop_back();
    if (k - i < 2) continue;
    const int m = best[at(i, k)];
    out.push_back({loop.v[static_cast<std::size_t>(i)], loop.v[static_cast<std::size_t>(m)],
                   loop.v[static_cast<std::size_t>(k)]});
    stack.push_back({i, m});
    stack.push_back({m, k});
  }
  return true;
}

double angleAt(const TriangleMesh& m, int apex, int a, int b) {
  const Eigen::Vector3d u = pos(m, a) - pos(m, apex), w = pos(m, b) - pos(m, apex);
  const double d = u.norm() * w.norm();
  return d > 0 ? std::acos(std::clamp(u.dot(w) / d, -1.0, 1.0)) : kPi;
}

// Flips the patch's inner edges that are not locally Delaunay (the angles
// opposite them sum to more than pi) until none is; an edge is flipped only
// when the new one exists nowhere yet. True when anything changed.
bool relax(const TriangleMesh& mesh, std::vector<std::array<int, 3>>& faces,
           const std::unordered_set<Key>& mesh_edges) {
  bool changed = false;
  for (int round = 0; round < 50; ++round) {
    // directed edge -> face
    std::unordered_map<Key, int> dir;
    std::unordered_set<Key> patch_edges;
    auto dkey = [](int a, int b) {
      return (static_cast<Key>(static_cast<std::uint32_t>(a)) << 32) |
             static_cast<std::uint32_t>(b);
    };
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int e = 0; e < 3; ++e) {
        dir[dkey(faces[f][e], faces[f][(e + 1) % 3])] = static_cast<int>(f);
        patch_edges.insert(edgeKey(faces[f][e], faces[f][(e + 1) % 3]));
      }
    std::vector<std::uint8_t> touched(faces.size(), 0);
    bool flipped = false;
    for (std::size_t f1 = 0; f1 < faces.size(); ++f1) {
      for (int e = 0; e < 3; ++e) {
        if (touched[f1]) break;
        const int a = faces[f1][e], b = faces[f1][(e + 1) % 3], c = faces[f1][(e + 2) % 3];
        const auto it = dir.find(dkey(b, a));
        if (it == dir.end()) continue;  // a loop edge: the mesh's face is across
        const auto f2 = static_cast<std::size_t>(it->second);
        if (touched[f2]) continue;
        int d = -1;
        for (int k = 0; k < 3; ++k)
          if (faces[f2][k] != a && faces[f2][k] != b) d = faces[f2][k];
        if (d < 0 || d == c) continue;
        if (angleAt(mesh, c, a, b) + angleAt(mesh, d, b, a) <= kPi + 1e-9) continue;
        const Key cd = edgeKey(c, d);
        if (patch_edges.count(cd) || mesh_edges.count(cd)) continue;
        faces[f1] = {a, d, c};
        faces[f2] = {d, b, c};
        touched[f1] = touched[f2] = 1;
        patch_edges.insert(cd);
        flipped = changed = true;
      }
    }
    if (!flipped) break;
  }
  return changed;
}

// Liepa's refinement: a triangle is split at its centroid while the centroid
// lies farther (times sqrt 2) from each corner than the local edge length
// there, interpolated from the loop's edges; the patch is relaxed after each
// pass. New vertices are appended to `mesh`.
void refine(TriangleMesh& mesh, const Loop& loop, std::vector<std::array<int, 3>>& faces,
            const std::unordered_set<Key>& mesh_edges) {
  std::unordered_map<int, double> sigma;
  const std::size_t n = loop.v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int prev = loop.v[(i + n - 1) % n], cur = loop.v[i], next = loop.v[(i + 1) % n];
    sigma[cur] = 0.5 * ((pos(mesh, cur) - pos(mesh, prev)).norm() +
                        (pos(mesh, cur) - pos(mesh, next)).norm());
  }
  const double alpha = std::sqrt(2.0);
  // A budget from the patch's area and the loop's edge length, so that a
  // loop of degenerate edges cannot refine without end.
  double area = 0, mean_sigma = 0;
  for (const auto& f : faces) {
    Eigen::Vector3d nn;
    double a;
    triangle(mesh, f[0], f[1], f[2], nn, a);
    area += a;
  }
  for (const int v : loop.v)
    mean_sigma += sigma[v];
  mean_sigma /= static_cast<double>(n);
  const double unit = std::max(0.433 * mean_sigma * mean_sigma, 1e-30);
  const std::size_t budget = std::min<std::size_t>(
      200000, 8 * n + static_cast<std::size_t>(std::min(4.0 * area / unit, 1e6)));
  // The patch grows by at most a factor 3 a pass; a hole the parameters let
  // through needs far fewer passes than this.
  for (int pass = 0; pass < 30; ++pass) {
    bool split = false;
    const std::size_t count = faces.size();
    for (std::size_t f = 0; f < count && faces.size() + 2 <= budget; ++f) {
      const auto [i, j, k] = faces[f];
      const Eigen::Vector3d c = (pos(mesh, i) + pos(mesh, j) + pos(mesh, k)) / 3.0;
      const double sc = (sigma[i] + sigma[j] + sigma[k]) / 3.0;
      bool ok = true;
      for (const int m : {i, j, k}) {
        const double d = alpha * (c - pos(mesh, m)).norm();
        if (!(d > sc && d > sigma[m])) ok = false;
      }
      if (!ok) continue;
      const int vc = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(c.cast<float>());
      sigma[vc] = sc;
      faces[f] = {i, j, vc};
      faces.push_back({j, k, vc});
      faces.push_back({k, i, vc});
      split = true;
    }
    if (!split) break;
    relax(mesh, faces, mesh_edges);
  }
}

// Moves the patch's inner vertices (index >= first_new) to the solution of
// the uniform bi-Laplace equation, with every other vertex fixed: the patch
// meets the surface round the loop with its slope. `ring` holds the
// neighbours each loop vertex has in the mesh outside the patch.
void fair(TriangleMesh& mesh, const std::vector<std::array<int, 3>>& faces, int first_new,
          const std::unordered_map<int, std::vector<int>>& ring) {
  std::unordered_map<int, std::vector<int>> nb;
  for (const auto& f : faces)
    for (int e = 0; e < 3; ++e) {
      nb[f[e]].push_back(f[(e + 1) % 3]);
      nb[f[e]].push_back(f[(e + 2) % 3]);
    }
  for (auto& [v, list] : nb) {
    if (v < first_new) {
      const auto it = ring.find(v);
      if (it != ring.end()) list.insert(list.end(), it->second.begin(), it->second.end());
    }
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  const int unknowns = static_cast<int>(mesh.vertices.size()) - first_new;
  if (unknowns <= 0) return;
  // L(x)_v = mean of the neighbours - x_v, as coefficients per vertex.
  auto laplacian = [&](int v, double scale, std::unordered_map<int, double>& coef) {
    const auto it = nb.find(v);
    if (it == nb.end() || it->second.empty()) return;
    const double w = scale / static_cast<double>(it->second.size());
    for (const int u : it->second)
      coef[u] += w;
    coef[v] -= scale;
  };
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 3);
  for (int r = 0; r < unknowns; ++r) {
    const int v = first_new + r;
    std::unordered_map<int, double> coef;
    const auto& list = nb[v];
    const double w = 1.0 / static_cast<double>(list.size());
    for (const int u : list)
      laplacian(u, w, coef);
    laplacian(v, -1.0, coef);
    for (const auto& [u, c] : coef) {
      if (u >= first_new)
        trip.emplace_back(r, u - first_new, c);
      else
        rhs.row(r) -= c * pos(mesh, u).transpose();
    }
  }
  Eigen::SparseMatrix<double> A(unknowns, unknowns);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) return;  // keep the refined patch as it is
  const Eigen::MatrixXd x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite()) return;
  for (int r = 0; r < unknowns; ++r)
    mesh.vertices[static_cast<std::size_t>(first_new + r)] = x.row(r).transpose().cast<float>();
}

}  // namespace

HoleFillReport fillHoles(TriangleMesh& mesh, const HoleFillParams& params,
                         const Progress& progress) {
  if (!std::isfinite(params.max_diameter) || params.max_diameter < 0)
    throw InputError(std::string("hole filling"), "max_diameter must be finite and >= 0");
  if (params.max_boundary_edges < 3)
    throw InputError(std::string("hole filling"), "max_boundary_edges must be at least 3");
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || f[k] >= nv)
        throw InputError(
            std::string("hole filling"),
            "a face indexes vertex " + std::to_string(f[k]) + " of " + std::to_string(nv));
  HoleFillReport report;
  if (params.max_diameter <= 0 || mesh.faces.empty()) return report;

  std::unordered_map<Key, int> uses;
  uses.reserve(mesh.faces.size() * 2);
  for (const auto& f : mesh.faces)
    for (int e = 0; e < 3; ++e)
      ++uses[edgeKey(f[e], f[(e + 1) % 3])];
  std::unordered_set<Key> mesh_edges;
  mesh_edges.reserve(uses.size());
  for (const auto& [k, count] : uses)
    mesh_edges.insert(k);
  auto dkey = [](int a, int b) {
    return (static_cast<Key>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  };
  // Directed face edge -> its face, for the walk round a vertex.
  std::unordered_map<Key, int> face_of;
  face_of.reserve(mesh.faces.size() * 3);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int e = 0; e < 3; ++e)
      face_of[dkey(mesh.faces[f][e], mesh.faces[f][(e + 1) % 3])] = static_cast<int>(f);
  auto third = [&](int f, int a, int b) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces[static_cast<std::size_t>(f)][k];
      if (v != a && v != b) return v;
    }
    return -1;
  };
  // The hole's edges run opposite to their face's: face edge a -> b on the
  // boundary gives hole edge b -> a. The hole edge after u -> v leaves v
  // across the same fan of faces round v: from the face of v -> u, turn
  // round v through shared edges until the next boundary edge.
  struct HoleEdge {
    int from, to, opposite;
    int next = -1;
    bool used = false;
  };
  std::vector<HoleEdge> hole;
  std::unordered_map<Key, int> hole_index;  // hole edge from -> to
  for (const auto& f : mesh.faces)
    for (int e = 0; e < 3; ++e) {
      const int a = f[e], b = f[(e + 1) % 3];
      if (uses[edgeKey(a, b)] != 1) continue;
      hole_index[dkey(b, a)] = static_cast<int>(hole.size());
      hole.push_back({b, a, f[(e + 2) % 3]});
    }
  uses.clear();
  for (auto& h : hole) {
    // h = u -> v; its face has v -> u; turn round v.
    const int v = h.to;
    int f = face_of.count(dkey(v, h.from)) ? face_of[dkey(v, h.from)] : -1;
    int x = f >= 0 ? third(f, v, h.from) : -1;  // face (v, u, x): next edge round v is x -> v
    for (int step = 0; step < 64 && f >= 0 && x >= 0; ++step) {
      const auto across = face_of.find(dkey(v, x));  // the face on the other side of x -> v
      if (mesh_edges.count(edgeKey(v, x)) && across == face_of.end()) {
        // x -> v is a boundary edge: the hole continues v -> x.
        const auto it = hole_index.find(dkey(v, x));
        if (it != hole_index.end()) h.next = it->second;
        break;
      }
      if (across == face_of.end()) break;
      f = across->second;
      x = third(f, v, x);
    }
  }
  // The neighbours boundary vertices have in the mesh (the fixed ring the
  // fairing continues).
  std::unordered_map<int, std::vector<int>> ring;
  for (const auto& h : hole)
    ring[h.from];
  for (const auto& f : mesh.faces)
    for (int e = 0; e < 3; ++e) {
      const auto it = ring.find(f[e]);
      if (it == ring.end()) continue;
      it->second.push_back(f[(e + 1) % 3]);
      it->second.push_back(f[(e + 2) % 3]);
    }

  // Cycles of hole edges; a cycle that passes a vertex twice (a hole that
  // touches itself) is split there into simple loops.
  std::vector<Loop> loops;
  for (std::size_t s0 = 0; s0 < hole.size(); ++s0) {
    if (hole[s0].used) continue;
    std::vector<int> cycle;
    int e = static_cast<int>(s0);
    bool closed = false;
    while (e >= 0 && !hole[static_cast<std::size_t>(e)].used) {
      hole[static_cast<std::size_t>(e)].used = true;
      cycle.push_back(e);
      e = hole[static_cast<std::size_t>(e)].next;
      if (e == static_cast<int>(s0)) closed = true;
    }
    ++report.holes;
    if (!closed) {
      ++report.skipped_complex;
      continue;
    }
    std::vector<int> stack;                   // hole edges
    std::unordered_map<int, std::size_t> at;  // vertex -> position in stack
    for (const int he : cycle) {
      const HoleEdge& h = hole[static_cast<std::size_t>(he)];
      const auto it = at.find(h.from);
      if (it != at.end()) {
        const std::size_t first = it->second;  // `it` goes with the erasing below
        Loop sub;
        for (std::size_t k = first; k < stack.size(); ++k) {
          const HoleEdge& g = hole[static_cast<std::size_t>(stack[k])];
          at.erase(g.from);
          sub.v.push_back(g.from);
          sub.opposite.push_back(g.opposite);
        }
        stack.resize(first);
        if (sub.v.size() >= 3) loops.push_back(std::move(sub));
      }
      at[h.from] = stack.size();
      stack.push_back(he);
    }
    Loop rest;
    for (const int he : stack) {
      rest.v.push_back(hole[static_cast<std::size_t>(he)].from);
      rest.opposite.push_back(hole[static_cast<std::size_t>(he)].opposite);
    }
    if (rest.v.size() >= 3) loops.push_back(std::move(rest));
  }
  report.holes = loops.size() + report.skipped_complex;

  for (std::size_t li = 0; li < loops.size(); ++li) {
    progress.checkCancelled();
    progress.report(static_cast<double>(li) / static_cast<double>(loops.size()), "fill holes");
    const Loop& loop = loops[li];
    const std::size_t n = loop.v.size();
    if (n < 3) {
      ++report.skipped_complex;
      continue;
    }
    if (static_cast<int>(n) > params.max_boundary_edges) {
      ++report.skipped_large;
      continue;
    }
    double diameter = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        diameter = std::max(diameter, (pos(mesh, loop.v[i]) - pos(mesh, loop.v[j])).norm());
    if (diameter > params.max_diameter) {
      ++report.skipped_large;
      continue;
    }
    std::vector<std::array<int, 3>> patch;
    if (!triangulate(mesh, loop, mesh_edges, patch)) {
      ++report.skipped_complex;
      continue;
    }
    const int first_new = static_cast<int>(mesh.vertices.size());
    relax(mesh, patch, mesh_edges);
    refine(mesh, loop, patch, mesh_edges);
    if (params.fair) fair(mesh, patch, first_new, ring);
    for (const auto& f : patch) {
      mesh.faces.emplace_back(f[0], f[1], f[2]);
      for (int e = 0; e < 3; ++e)
        mesh_edges.insert(edgeKey(f[e], f[(e + 1) % 3]));
    }
    ++report.filled;
    report.faces_added += patch.size();
    report.vertices_added += mesh.vertices.size() - static_cast<std::size_t>(first_new);
    if (mesh.hasNormals() || !mesh.normals.empty()) {
      mesh.normals.resize(mesh.vertices.size(), Vec3f::Zero());
      std::vector<Eigen::Vector3d> acc(mesh.vertices.size() - static_cast<std::size_t>(first_new),
                                       Eigen::Vector3d::Zero());
      for (const auto& f : patch) {
        const Eigen::Vector3d cr =
            (pos(mesh, f[1]) - pos(mesh, f[0])).cross(pos(mesh, f[2]) - pos(mesh, f[0]));
        for (int k = 0; k < 3; ++k)
          if (f[k] >= first_new) acc[static_cast<std::size_t>(f[k] - first_new)] += cr;
      }
      for (std::size_t i = 0; i < acc.size(); ++i) {
        const double len = acc[i].norm();
        mesh.normals[static_cast<std::size_t>(first_new) + i] =
            len > 0 ? Vec3f((acc[i] / len).cast<float>()) : Vec3f::Zero();
      }
    }
  }
  if (!mesh.colors.empty()) mesh.colors.resize(mesh.vertices.size(), Rgb8(200, 200, 200));
  if (!mesh.quality.empty()) mesh.quality.resize(mesh.vertices.size(), 0.0f);
  progress.report(1.0, "fill holes");
  return report;
}

}  // namespace headscan
