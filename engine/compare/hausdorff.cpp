#include "engine/compare/hausdorff.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "engine/compare/closest_point.h"
#include "engine/core/error.h"

namespace headscan::compare {

namespace {

// A piece of one of A's triangles: its corners, their distances to B and
// the B triangle closest to each.
struct Piece {
  std::array<Vec3d, 3> p;
  std::array<double, 3> d;
  std::array<int, 3> face;
};

class Search {
 public:
  Search(const TriangleMesh& b, const TriangleIndex& index, double tolerance)
      : b_(b), index_(index), tolerance_(tolerance) {}

  // Distance of `p` to B's triangle `f`.
  double toFace(const Vec3d& p, int f) const {
    const Vec3i& t = b_.faces[static_cast<std::size_t>(f)];
    const Vec3d a = b_.vertices[static_cast<std::size_t>(t[0])].cast<double>();
    const Vec3d bb = b_.vertices[static_cast<std::size_t>(t[1])].cast<double>();
    const Vec3d c = b_.vertices[static_cast<std::size_t>(t[2])].cast<double>();
    return (detail::closestOnTriangle(p, a, bb, c).point - p).norm();
  }

  // No point of the piece lies farther from B than this.
  double upperBound(const Piece& q) const {
    const double longest =
        std::max({(q.p[0] - q.p[1]).norm(), (q.p[1] - q.p[2]).norm(), (q.p[2] - q.p[0]).norm()});
    double bound = *std::min_element(q.d.begin(), q.d.end()) + longest;
    for (int k = 0; k < 3; ++k) {
      if (q.face[k] < 0) continue;
      double worst = q.d[k];
      for (int i = 0; i < 3 && worst < bound; ++i)
        if (i != k) worst = std::max(worst, toFace(q.p[i], q.face[k]));
      bound = std::min(bound, worst);
    }
    return bound;
  }

  // Raises the largest distance found to `d` at `p` when it is larger.
  void offer(double d, const Vec3d& p) {
    double cur = best_.load(std::memory_order_relaxed);
    while (d > cur && !best_.compare_exchange_weak(cur, d, std::memory_order_relaxed)) {
    }
    if (d > cur) {
      const std::lock_guard<std::mutex> lock(where_mutex_);
      if (d >= where_d_) {
        where_d_ = d;
        where_ = p;
      }
    }
  }

  bool open(const Piece& q) const {
    return upperBound(q) > best_.load(std::memory_order_relaxed) + tolerance_;
  }

  // Splits `root` until no piece of it can beat the best by the tolerance.
  void refine(const Piece& root, const Progress& progress) {
    std::vector<Piece> stack{root};
    while (!stack.empty()) {
      if (progress.cancelled()) return;
      const Piece q = stack.back();
      stack.pop_back();
      if (!open(q)) continue;
      std::array<Vec3d, 3> m;
      std::array<double, 3> md;
      std::array<int, 3> mf;
      for (int e = 0; e < 3; ++e) {
        const int i = e, j = (e + 1) % 3;
        m[e] = 0.5 * (q.p[i] + q.p[j]);
        // 1-Lipschitz: the midpoint is no farther than a corner's distance
        // plus half the edge, which narrows the search.
        const double bound = std::min(q.d[i], q.d[j]) + 0.5 * (q.p[i] - q.p[j]).norm();
        const TriangleIndex::Hit h =
            index_.closest(m[e], std::numeric_limits<double>::infinity(), bound);
        md[e] = h.distance;
        mf[e] = h.face;
        offer(h.distance, m[e]);
      }
      queries_.fetch_add(3, std::memory_order_relaxed);
      // m[0] on p0-p1, m[1] on p1-p2, m[2] on p2-p0.
      const Piece children[4] = {
          {{q.p[0], m[0], m[2]}, {q.d[0], md[0], md[2]}, {q.face[0], mf[0], mf[2]}},
          {{m[0], q.p[1], m[1]}, {md[0], q.d[1], md[1]}, {mf[0], q.face[1], mf[1]}},
          {{m[2], m[1], q.p[2]}, {md[2], md[1], q.d[2]}, {mf[2], mf[1], q.face[2]}},
          {{m[0], m[1], m[2]}, {md[0], md[1], md[2]}, {mf[0], mf[1], mf[2]}}};
      for (const Piece& c : children)
        if (open(c)) stack.push_back(c);
    }
  }

  double best() const { return best_.load(); }
  Vec3d where() const { return where_; }
  std::size_t queries() const { return queries_.load(); }
  void addQueries(std::size_t n) { queries_.fetch_add(n, std::memory_order_relaxed); }

 private:
  const TriangleMesh& b_;
  const TriangleIndex& index_;
  const double tolerance_;
  std::atomic<double> best_{0.0};
  std::atomic<std::size_t> queries_{0};
  std::mutex where_mutex_;
  double where_d_ = -1.0;
  Vec3d where_ = Vec3d::Zero();
};

}  // namespace

DirectedHausdorff directedHausdorff(const TriangleMesh& a, const TriangleMesh& b, double tolerance,
                                    const Progress& progress) {
  const TriangleIndex index(b, "B");  // validates B
  return directedHausdorff(a, b, index, tolerance, progress);
}

DirectedHausdorff directedHausdorff(const TriangleMesh& a, const TriangleMesh& b,
                                    const TriangleIndex& index, double tolerance,
                                    const Progress& progress) {
  if (!(std::isfinite(tolerance) && tolerance > 0))
    throw InputError(std::string("A"), "the Hausdorff tolerance must be positive and finite");
  validateMesh(a, "A");
  Search search(b, index, tolerance);

  // Every vertex a face uses.
  std::vector<char> used(a.vertices.size(), 0);
  for (const Vec3i& f : a.faces)
    for (int k = 0; k < 3; ++k)
      used[static_cast<std::size_t>(f[k])] = 1;
  std::vector<double> d(a.vertices.size(), 0.0);
  std::vector<int> face(a.vertices.size(), -1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, a.vertices.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      if (progress.cancelled()) return;
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        if (!used[i]) continue;
                        const TriangleIndex::Hit h = index.closest(a.vertices[i].cast<double>());
                        d[i] = h.distance;
                        face[i] = h.face;
                      }
                    });
  progress.checkCancelled();
  std::size_t vertex_count = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (used[i]) {
      ++vertex_count;
      search.offer(d[i], a.vertices[i].cast<double>());
    }
  search.addQueries(vertex_count);
  progress.report(0.5, "Hausdorff distance");

  // The faces that could still hold a farther point, refined in parallel.
  std::vector<Piece> open;
  for (const Vec3i& f : a.faces) {
    Piece q;
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(f[k]);
      q.p[k] = a.vertices[v].cast<double>();
      q.d[k] = d[v];
      q.face[k] = face[v];
    }
    if (search.open(q)) open.push_back(q);
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, open.size(), 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i)
                        search.refine(open[i], progress);
                    });
  progress.checkCancelled();
  progress.report(1.0, "Hausdorff distance");
  DirectedHausdorff out;
  out.distance = search.best();
  out.where = search.where();
  out.queries = search.queries();
  return out;
}

}  // namespace headscan::compare
