// The marching cubes case table, derived from one rule instead of typed in.
//
// For a configuration (which corners are inside), every face of the cube is
// crossed by the surface on 0, 2 or 4 of its edges. Two crossings are joined
// by a segment; four (two diagonal corners inside, an ambiguous face) are
// joined either around the inside corners (they stay separated) or around the
// outside corners (the inside corners are connected). That choice depends only
// on the face's four values (the asymptotic decider of Nielson & Hamann 1991,
// evaluated by the mesher), so both cells that share a face make the same
// segments and the surface has no cracks. Each crossing lies on two faces, so
// the segments chain into closed loops over the cube's surface, and each loop
// is triangulated. Segments are directed so that, seen from outside the cube,
// the outside corners lie on their left: the triangles then face towards
// increasing value.
//
// A diagonal between two crossings of one ambiguous face would lie in that
// face and could be shared with the neighbouring cell (an edge with four
// triangles), so each loop gets the triangulation with the best worst
// triangle among those with no such diagonal (dynamic programming over
// sub-polygons). A loop that runs round an ambiguous face has none; it is
// fanned round a vertex of the cell's own, so the mesh stays manifold.

#include "engine/meshing/marching_cubes_table.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace headscan::mc_detail {

const std::array<std::array<int, 2>, 12> kEdgeCorners = {{{0, 1},
                                                          {2, 3},
                                                          {4, 5},
                                                          {6, 7},
                                                          {0, 2},
                                                          {1, 3},
                                                          {4, 6},
                                                          {5, 7},
                                                          {0, 4},
                                                          {1, 5},
                                                          {2, 6},
                                                          {3, 7}}};
const std::array<int, 12> kEdgeAxis = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};

namespace {

std::array<std::array<int, 4>, 6> makeFaceCorners() {
  std::array<std::array<int, 4>, 6> faces{};
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    const int side = f % 2;
    const int u = axis == 0 ? 1 : 0;
    const int v = axis == 2 ? 1 : 2;
    for (int k = 0; k < 4; ++k) {
      const int uu = k & 1;
      const int vv = k >> 1;
      faces[f][k] = (side << axis) | (uu << u) | (vv << v);
    }
  }
  return faces;
}

}  // namespace

const std::array<std::array<int, 4>, 6> kFaceCorners = makeFaceCorners();

namespace {

Eigen::Vector3d cornerPosition(int c) {
  return Eigen::Vector3d(c & 1, (c >> 1) & 1, (c >> 2) & 1);
}

Eigen::Vector3d edgeMidpoint(int e) {
  return 0.5 * (cornerPosition(kEdgeCorners[e][0]) + cornerPosition(kEdgeCorners[e][1]));
}

int edgeBetween(int a, int b) {
  for (int e = 0; e < 12; ++e) {
    if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) ||
        (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
      return e;
  }
  throw std::logic_error("marching cubes table: corners not joined by an edge");
}

/// Faces each edge lies on (two per edge).
std::array<std::array<int, 2>, 12> edgeFaces() {
  std::array<std::array<int, 2>, 12> out{};
  std::array<int, 12> n{};
  for (int f = 0; f < 6; ++f) {
    const auto& q = kFaceCorners[f];
    const int ring[4] = {q[0], q[1], q[3], q[2]};
    for (int k = 0; k < 4; ++k) {
      const int e = edgeBetween(ring[k], ring[(k + 1) % 4]);
      out[e][n[e]++] = f;
    }
  }
  return out;
}

double triangleQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c) {
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double sum = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return sum > 0 ? 4.0 * 1.7320508075688772 * area / sum : 0.0;
}

CaseEntry buildEntry(int config, int connected, const std::array<std::array<int, 2>, 12>& faces) {
  auto inside = [config](int c) { return ((config >> c) & 1) != 0; };
  std::array<int, 12> next;
  std::array<int, 12> incoming{};
  next.fill(-1);

  for (int f = 0; f < 6; ++f) {
    const auto& q = kFaceCorners[f];
    // The face's corners in order round the square and the edge after each.
    const int ring[4] = {q[0], q[1], q[3], q[2]};
    int ringEdge[4];
    for (int k = 0; k < 4; ++k)
      ringEdge[k] = edgeBetween(ring[k], ring[(k + 1) % 4]);
    auto crossed = [&](int k) { return inside(ring[k]) != inside(ring[(k + 1) % 4]); };
    const int crossings = crossed(0) + crossed(1) + crossed(2) + crossed(3);

    struct Segment {
      int a, b, reference_corner;
    };
    std::vector<Segment> segments;
    if (crossings == 2) {
      int ks[2], n = 0;
      for (int k = 0; k < 4; ++k)
        if (crossed(k)) ks[n++] = k;
      // Adjacent ring edges share the corner between them; opposite ones
      // split the face in halves and any corner tells the sides apart.
      int ref = ring[0];
      if (ks[1] == ks[0] + 1) ref = ring[ks[1]];
      if (ks[0] == 0 && ks[1] == 3) ref = ring[0];
      segments.push_back({ringEdge[ks[0]], ringEdge[ks[1]], ref});
    } else if (crossings == 4) {
      const bool joinInside = ((connected >> f) & 1) != 0;
      // Cut off the corners that are not joined: the outside ones when the
      // inside corners connect, the inside ones otherwise.
      for (int k = 0; k < 4; ++k) {
        if (inside(ring[k]) != joinInside) {
          segments.push_back({ringEdge[(k + 3) % 4], ringEdge[k], ring[k]});
        }
      }
    }

    const Eigen::Vector3d normal = Eigen::Vector3d::Unit(f / 2) * (f % 2 ? 1.0 : -1.0);
    for (const Segment& s : segments) {
      const Eigen::Vector3d pa = edgeMidpoint(s.a);
      const Eigen::Vector3d pb = edgeMidpoint(s.b);
      const Eigen::Vector3d toRef = cornerPosition(s.reference_corner) - 0.5 * (pa + pb);
      const double side = normal.cross(pb - pa).dot(toRef);
      const bool refOutside = !inside(s.reference_corner);
      int from = s.a, to = s.b;
      if ((side > 0) != refOutside) std::swap(from, to);
      if (next[from] != -1) throw std::logic_error("marching cubes table: edge leaves twice");
      next[from] = to;
      ++incoming[to];
    }
  }

  // Chain the directed segments into loops.
  std::vector<std::vector<int>> loops;
  std::array<bool, 12> used{};
  for (int e = 0; e < 12; ++e) {
    if (next[e] == -1 || used[e]) continue;
    if (incoming[e] != 1) throw std::logic_error("marching cubes table: open loop");
    std::vector<int> loop;
    for (int cur = e; !used[cur]; cur = next[cur]) {
      used[cur] = true;
      loop.push_back(cur);
      if (next[cur] == -1) throw std::logic_error("marching cubes table: open loop");
    }
    loops.push_back(std::move(loop));
  }

  CaseEntry entry;
  auto shareFace = [&faces](int a, int b) {
    for (int fa : faces[a])
      for (int fb : faces[b])
        if (fa == fb) return true;
    return false;
  };
  for (const auto& loop : loops) {
    const int n = static_cast<int>(loop.size());
    // Best triangulation of the loop (the one whose worst triangle is best)
    // among those with no diagonal inside a face: dynamic programming over
    // sub-polygons i..j, as for optimal polygon triangulation.
    auto allowed = [&](int i, int j) {
      return j - i == 1 || (i == 0 && j == n - 1) || !shareFace(loop[i], loop[j]);
    };
    auto quality = [&](int i, int k, int j) {
      return triangleQuality(edgeMidpoint(loop[i]), edgeMidpoint(loop[k]), edgeMidpoint(loop[j]));
    };
    std::vector<double> best(static_cast<std::size_t>(n * n), -1.0);
    std::vector<int> split(static_cast<std::size_t>(n * n), -1);
    auto at = [n](int i, int j) { return static_cast<std::size_t>(i * n + j); };
    for (int i = 0; i + 1 < n; ++i)
      best[at(i, i + 1)] = 2.0;
    for (int len = 2; len < n; ++len) {
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        if (!allowed(i, j)) continue;
        for (int k = i + 1; k < j; ++k) {
          if (best[at(i, k)] < 0 || best[at(k, j)] < 0) continue;
          const double q = std::min({best[at(i, k)], best[at(k, j)], quality(i, k, j)});
          if (q > best[at(i, j)]) {
            best[at(i, j)] = q;
            split[at(i, j)] = k;
          }
        }
      }
    }
    if (best[at(0, n - 1)] < 0) {
      // Every triangulation needs a diagonal in a face (the loop runs round
      // an ambiguous face): fan round a vertex of the cell's own instead.
      const int centre = entry.centre_count++;
      std::uint16_t mask = 0;
      for (int e : loop)
        mask = static_cast<std::uint16_t>(mask | (1u << e));
      entry.centre_edges[centre] = mask;
      for (int i = 0; i < n; ++i) {
        const int t = entry.triangle_count++;
        entry.edges[3 * t + 0] = static_cast<std::uint8_t>(12 + centre);
        entry.edges[3 * t + 1] = static_cast<std::uint8_t>(loop[i]);
        entry.edges[3 * t + 2] = static_cast<std::uint8_t>(loop[(i + 1) % n]);
      }
      continue;
    }
    std::vector<std::pair<int, int>> todo = {{0, n - 1}};
    while (!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if (j - i < 2) continue;
      const int k = split[at(i, j)];
      const int t = entry.triangle_count++;
      entry.edges[3 * t + 0] = static_cast<std::uint8_t>(loop[i]);
      entry.edges[3 * t + 1] = static_cast<std::uint8_t>(loop[k]);
      entry.edges[3 * t + 2] = static_cast<std::uint8_t>(loop[j]);
      todo.push_back({i, k});
      todo.push_back({k, j});
    }
  }
  return entry;
}

CaseTable buildTable() {
  CaseTable table;
  const auto faces = edgeFaces();
  for (int config = 0; config < 256; ++config) {
    std::uint8_t ambiguous = 0;
    for (int f = 0; f < 6; ++f) {
      const auto& q = kFaceCorners[f];
      auto in = [config](int c) { return (config >> c) & 1; };
      // (0,0),(1,1) one side, (1,0),(0,1) the other: the diagonal pattern.
      if (in(q[0]) == in(q[3]) && in(q[1]) == in(q[2]) && in(q[0]) != in(q[1]))
        ambiguous |= static_cast<std::uint8_t>(1u << f);
    }
    table.ambiguous_faces[config] = ambiguous;
    for (int connected = 0; connected < 64; ++connected) {
      if ((connected & ~ambiguous) != 0) continue;
      table.entries[static_cast<std::size_t>(config) * 64 + static_cast<std::size_t>(connected)] =
          buildEntry(config, connected, faces);
    }
  }
  return table;
}

}  // namespace

const CaseTable& caseTable() {
  static const CaseTable table = buildTable();
  return table;
}

}  // namespace headscan::mc_detail
