// Volumetric repair of a selected bust into one printable shell (see
// printable.h for the method and its source).

#include "engine/print/printable.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>

#include "engine/core/error.h"
#include "engine/io/mesh_stats.h"
#include "engine/meshing/marching_cubes.h"

namespace headscan {

namespace {

InputError err(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}

struct Grid {
  int n[3] = {0, 0, 0};
  double o[3] = {0, 0, 0};
  double h = 1;
  std::size_t size() const { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(n[0]) * (y + static_cast<std::size_t>(n[1]) * z);
  }
  std::size_t stride(int axis) const {
    return axis == 0   ? 1
           : axis == 1 ? static_cast<std::size_t>(n[0])
                       : static_cast<std::size_t>(n[0]) * n[1];
  }
};

// The two axes across a column along `axis`, the lower-stride one first, so
// that consecutive columns are neighbours in memory.
void acrossAxes(int axis, int& b, int& c) {
  b = axis == 0 ? 1 : 0;
  c = axis == 2 ? 1 : 2;
}

struct Crossing {
  std::uint32_t column;
  float t;
};

// Scan-converts the mesh along `axis`: every crossing of the line through
// each grid column (samples of the two other axes) with a triangle. A line
// through a shared edge is counted once: on an edge, a point belongs to the
// triangle on the positive side of the edge taken from its lower to its
// higher vertex index (the same for both neighbours, so exactly one wins).
std::vector<Crossing> scanConvert(const TriangleMesh& mesh, const Grid& g, int axis) {
  int b, c;
  acrossAxes(axis, b, c);
  std::vector<Crossing> out;
  out.reserve(mesh.faces.size() * 2);
  for (const auto& f : mesh.faces) {
    double P[3][2], A[3];
    for (int k = 0; k < 3; ++k) {
      const auto& v = mesh.vertices[f[k]];
      P[k][0] = (v[b] - g.o[b]) / g.h;
      P[k][1] = (v[c] - g.o[c]) / g.h;
      A[k] = v[axis];
    }
    // Edge k is opposite vertex k; orient it lower index -> higher index.
    int lo[3], hi[3];
    double side[3];
    bool degenerate = false;
    for (int k = 0; k < 3; ++k) {
      int i = (k + 1) % 3, j = (k + 2) % 3;
      if (f[i] > f[j]) std::swap(i, j);
      lo[k] = i;
      hi[k] = j;
      const double e =
          (P[j][0] - P[i][0]) * (P[k][1] - P[i][1]) - (P[j][1] - P[i][1]) * (P[k][0] - P[i][0]);
      if (e == 0) degenerate = true;
      side[k] = e;
    }
    if (degenerate) continue;  // edge-on: its neighbours' shared edges catch the line
    const double minu = std::min({P[0][0], P[1][0], P[2][0]}),
                 maxu = std::max({P[0][0], P[1][0], P[2][0]});
    const double minv = std::min({P[0][1], P[1][1], P[2][1]}),
                 maxv = std::max({P[0][1], P[1][1], P[2][1]});
    const int j0 = std::max(0, static_cast<int>(std::ceil(minu))),
              j1 = std::min(g.n[b] - 1, static_cast<int>(std::floor(maxu)));
    const int k0 = std::max(0, static_cast<int>(std::ceil(minv))),
              k1 = std::min(g.n[c] - 1, static_cast<int>(std::floor(maxv)));
    for (int kv = k0; kv <= k1; ++kv) {
      for (int ju = j0; ju <= j1; ++ju) {
        double w[3];
        bool in = true;
        for (int k = 0; k < 3 && in; ++k) {
          const int i = lo[k], j = hi[k];
          const double e =
              (P[j][0] - P[i][0]) * (kv - P[i][1]) - (P[j][1] - P[i][1]) * (ju - P[i][0]);
          if (e == 0)
            in = side[k] > 0;
          else
            in = (e > 0) == (side[k] > 0);
          w[k] = e / side[k];
        }
        if (!in) continue;
        const double sw = w[0] + w[1] + w[2];
        const double t = (w[0] * A[0] + w[1] * A[1] + w[2] * A[2]) / sw;
        out.push_back({static_cast<std::uint32_t>(ju + g.n[b] * kv), static_cast<float>(t)});
      }
    }
  }
  tbb::parallel_sort(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) {
    return x.column < y.column || (x.column == y.column && x.t < y.t);
  });
  return out;
}

// Votes and axis distances from one axis's crossings (sorted by column),
// parallel over columns: a column's samples belong to it alone.
void castVotes(const std::vector<Crossing>& cr, const Grid& g, int axis, bool fromBelow,
               std::vector<std::uint8_t>& votes, std::vector<float>& dist) {
  int b, c;
  acrossAxes(axis, b, c);
  const std::size_t sa = g.stride(axis), sb = g.stride(b), sc = g.stride(c);
  const int na = g.n[axis];
  std::vector<std::size_t> starts;
  for (std::size_t q = 0; q < cr.size(); ++q)
    if (q == 0 || cr[q].column != cr[q - 1].column) starts.push_back(q);
  starts.push_back(cr.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, starts.size() - 1), [&](const auto& range) {
    for (std::size_t s = range.begin(); s != range.end(); ++s) {
      const std::size_t q = starts[s], e = starts[s + 1];
      const std::uint32_t col = cr[q].column;
      const int ju = static_cast<int>(col % static_cast<std::uint32_t>(g.n[b]));
      const int kv = static_cast<int>(col / static_cast<std::uint32_t>(g.n[b]));
      const std::size_t base = ju * sb + kv * sc;
      const std::size_t m = e - q;
      std::size_t below = 0;
      for (int i = 0; i < na; ++i) {
        const double pa = g.o[axis] + i * g.h;
        while (q + below < e && cr[q + below].t < pa)
          ++below;
        const std::size_t idx = base + i * sa;
        if (fromBelow && (below & 1)) ++votes[idx];
        if ((m - below) & 1) ++votes[idx];
      }
      for (std::size_t k = q; k < e; ++k) {
        const double u = (cr[k].t - g.o[axis]) / g.h;
        const int i0 = static_cast<int>(std::floor(u));
        for (int i = i0; i <= i0 + 1; ++i) {
          if (i < 0 || i >= na) continue;
          const float d = static_cast<float>(std::abs(u - i) * g.h);
          float& slot = dist[base + i * sa];
          slot = std::min(slot, d);
        }
      }
    }
  });
}

// The grid as runs of equal samples along x, joined into 6-connected
// components by union-find over the runs (run-length component labelling):
// a grid row holds a handful of runs where it holds hundreds of samples, so
// this touches each sample once, sequentially, and keeps no per-sample label
// (flood-filling the outside with a queue of sample indices cost more than
// the voxelisation at 256^3, mostly in page faults for the queue and labels).
struct RunComponents {
  struct Run {
    int x0, x1;  // samples [x0, x1) of the row
    std::uint8_t value;
  };
  std::vector<Run> runs;
  std::vector<std::size_t> rowStart;  // runs of row y + ny * z: [rowStart[r], rowStart[r + 1])
  std::vector<std::uint32_t> parent;

  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Joins runs of equal value whose x ranges overlap in rows r and q.
void joinRows(RunComponents& rc, std::size_t r, std::size_t q) {
  std::size_t i = rc.rowStart[r], j = rc.rowStart[q];
  const std::size_t ie = rc.rowStart[r + 1], je = rc.rowStart[q + 1];
  while (i < ie && j < je) {
    const auto& a = rc.runs[i];
    const auto& b = rc.runs[j];
    if (a.value == b.value && a.x0 < b.x1 && b.x0 < a.x1)
      rc.unite(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    if (a.x1 < b.x1)
      ++i;
    else
      ++j;
  }
}

RunComponents labelRuns(const std::vector<std::uint8_t>& inside, const Grid& g) {
  RunComponents rc;
  const std::size_t rows = static_cast<std::size_t>(g.n[1]) * g.n[2];
  rc.rowStart.resize(rows + 1);
  rc.runs.reserve(rows * 4);
  for (std::size_t r = 0; r < rows; ++r) {
    rc.rowStart[r] = rc.runs.size();
    const std::uint8_t* row = inside.data() + r * g.n[0];
    int x = 0;
    while (x < g.n[0]) {
      const std::uint8_t v = row[x] ? 1 : 0;
      int e = x + 1;
      while (e < g.n[0] && (row[e] ? 1 : 0) == v)
        ++e;
      rc.runs.push_back({x, e, v});
      x = e;
    }
  }
  rc.rowStart[rows] = rc.runs.size();
  rc.parent.resize(rc.runs.size());
  for (std::size_t i = 0; i < rc.parent.size(); ++i)
    rc.parent[i] = static_cast<std::uint32_t>(i);
  for (int z = 0; z < g.n[2]; ++z)
    for (int y = 0; y < g.n[1]; ++y) {
      const std::size_t r = y + static_cast<std::size_t>(g.n[1]) * z;
      if (y > 0) joinRows(rc, r, r - 1);
      if (z > 0) joinRows(rc, r, r - g.n[1]);
    }
  return rc;
}

// Fills enclosed voids and keeps the largest 6-connected solid piece.
void cleanTopology(std::vector<std::uint8_t>& inside, const Grid& g, std::size_t& voids,
                   std::size_t& islands) {
  const std::size_t ny = g.n[1];
  {
    // Outside runs not joined to the grid's border are enclosed voids.
    RunComponents rc = labelRuns(inside, g);
    std::vector<std::uint8_t> open(rc.runs.size(), 0);
    for (int z = 0; z < g.n[2]; ++z)
      for (int y = 0; y < g.n[1]; ++y) {
        const std::size_t r = y + ny * z;
        const bool borderRow = y == 0 || z == 0 || y == g.n[1] - 1 || z == g.n[2] - 1;
        for (std::size_t k = rc.rowStart[r]; k < rc.rowStart[r + 1]; ++k) {
          const auto& run = rc.runs[k];
          if (!run.value && (borderRow || run.x0 == 0 || run.x1 == g.n[0]))
            open[rc.find(static_cast<std::uint32_t>(k))] = 1;
        }
      }
    for (std::size_t r = 0; r + 1 < rc.rowStart.size(); ++r)
      for (std::size_t k = rc.rowStart[r]; k < rc.rowStart[r + 1]; ++k) {
        const auto& run = rc.runs[k];
        if (run.value || open[rc.find(static_cast<std::uint32_t>(k))]) continue;
        std::fill(inside.begin() + r * g.n[0] + run.x0, inside.begin() + r * g.n[0] + run.x1, 1);
        voids += static_cast<std::size_t>(run.x1 - run.x0);
      }
  }
  // Solid pieces, after the voids joined the solid round them: keep the largest.
  RunComponents rc = labelRuns(inside, g);
  std::vector<std::size_t> size(rc.runs.size(), 0);
  for (std::size_t k = 0; k < rc.runs.size(); ++k)
    if (rc.runs[k].value)
      size[rc.find(static_cast<std::uint32_t>(k))] +=
          static_cast<std::size_t>(rc.runs[k].x1 - rc.runs[k].x0);
  const std::size_t best =
      static_cast<std::size_t>(std::max_element(size.begin(), size.end()) - size.begin());
  for (std::size_t r = 0; r + 1 < rc.rowStart.size(); ++r)
    for (std::size_t k = rc.rowStart[r]; k < rc.rowStart[r + 1]; ++k) {
      const auto& run = rc.runs[k];
      if (!run.value || rc.find(static_cast<std::uint32_t>(k)) == best) continue;
      std::fill(inside.begin() + r * g.n[0] + run.x0, inside.begin() + r * g.n[0] + run.x1, 0);
      islands += static_cast<std::size_t>(run.x1 - run.x0);
    }
}

// 1-D squared distance transform (Felzenszwalb & Huttenlocher, "Distance
// transforms of sampled functions", ToC 2012) of f[0..n), in place, sample
// spacing 1. Every value of f is an integer below 2^24, so float is exact
// but for the parabolas' meeting points, which only order the envelope.
void edt1d(float* f, float* d, int* v, float* zb, int n) {
  auto meet = [&](int q, int p) {
    return ((f[q] + float(q) * q) - (f[p] + float(p) * p)) / (2.0f * q - 2.0f * p);
  };
  int k = 0;
  v[0] = 0;
  zb[0] = -std::numeric_limits<float>::infinity();
  zb[1] = std::numeric_limits<float>::infinity();
  for (int q = 1; q < n; ++q) {
    float s = meet(q, v[k]);
    while (s <= zb[k]) {
      --k;
      s = meet(q, v[k]);
    }
    ++k;
    v[k] = q;
    zb[k] = s;
    zb[k + 1] = std::numeric_limits<float>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (zb[k + 1] < q)
      ++k;
    const float dq = static_cast<float>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
  std::copy(d, d + n, f);
}

// Euclidean distance (in samples) from each inside sample to the nearest
// outside one: exact, separable (x by two sweeps, since the sources are a
// binary set, then y and z by Felzenszwalb & Huttenlocher), each pass
// parallel over columns with the columns of one pass visited x-fastest so
// that neighbouring columns share cache lines.
std::vector<float> distanceInside(const std::vector<std::uint8_t>& inside, const Grid& g,
                                  const Progress& progress) {
  const std::size_t N = g.size();
  std::vector<float> dt(N);
  const int nx = g.n[0], ny = g.n[1], nz = g.n[2];
  // Larger than any squared distance in the grid, still exact in float.
  const float big = 3.0f * static_cast<float>(std::max({nx, ny, nz})) * std::max({nx, ny, nz}) + 1;
  const std::size_t rows = static_cast<std::size_t>(ny) * nz;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows), [&](const auto& range) {
    for (std::size_t r = range.begin(); r != range.end(); ++r) {
      const std::uint8_t* in = inside.data() + r * nx;
      float* out = dt.data() + r * nx;
      float last = big;  // distance to the last outside sample on the left
      for (int x = 0; x < nx; ++x) {
        last = in[x] ? std::min(big, last + 1) : 0;
        out[x] = last;
      }
      last = big;
      for (int x = nx - 1; x >= 0; --x) {
        last = in[x] ? std::min(big, last + 1) : 0;
        out[x] = std::min(out[x], last);
      }
      for (int x = 0; x < nx; ++x)
        out[x] = out[x] >= big ? big : out[x] * out[x];
    }
  });
  for (int axis = 1; axis < 3; ++axis) {
    progress.checkCancelled();
    const std::size_t sa = g.stride(axis);
    const int na = g.n[axis];
    const int outer = axis == 1 ? nz : ny;  // the axis that is neither x nor `axis`
    const std::size_t so = g.stride(axis == 1 ? 2 : 1);
    tbb::parallel_for(tbb::blocked_range<int>(0, outer), [&](const tbb::blocked_range<int>& range) {
      // A block of neighbouring x columns at once: one cache line per step.
      constexpr int B = 16;
      std::vector<float> f(static_cast<std::size_t>(na) * B), d(na), zb(na + 1);
      std::vector<int> v(na);
      for (int o = range.begin(); o != range.end(); ++o)
        for (int x0 = 0; x0 < nx; x0 += B) {
          const int bw = std::min(B, nx - x0);
          for (int i = 0; i < na; ++i) {
            const float* src = dt.data() + x0 + o * so + i * sa;
            for (int b = 0; b < bw; ++b)
              f[static_cast<std::size_t>(b) * na + i] = src[b];
          }
          for (int b = 0; b < bw; ++b)
            edt1d(f.data() + static_cast<std::size_t>(b) * na, d.data(), v.data(), zb.data(), na);
          for (int i = 0; i < na; ++i) {
            float* dst = dt.data() + x0 + o * so + i * sa;
            for (int b = 0; b < bw; ++b)
              dst[b] = f[static_cast<std::size_t>(b) * na + i];
          }
        }
    });
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, N), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i)
      dt[i] = std::sqrt(dt[i]);
  });
  return dt;
}

}  // namespace

TriangleMesh makePrintable(const TriangleMesh& mesh, const PrintableParams& params,
                           PrintableReport* report, const Progress& progress) {
  if (mesh.faces.empty()) throw err("mesh", "no triangles to make printable");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) throw err("mesh", "a vertex is not finite");
  if (params.voxel <= 0 && (params.resolution < 16 || params.resolution > 1024))
    throw err("resolution",
              "must be in [16, 1024] samples, got " + std::to_string(params.resolution));
  if (!(params.wall_thickness >= 0)) throw err("hollow", "the wall thickness must be >= 0");
  if (params.wall_thickness > 0 && !(params.drain_hole_diameter > 0))
    throw err("drain hole",
              "hollowing needs a drain hole (a sealed void cannot drain and confuses slicers)");
  if (!(params.base_cut >= 0)) throw err("base cut", "must be >= 0");
  progress.report(0.0, "printable: voxelise");

  const AxisBox box = mesh.bounds();
  const double cut = params.cut_z ? *params.cut_z : box.min.z() + params.base_cut;
  if (!(cut < box.max.z())) throw err("base cut", "nothing of the model lies above the cut");
  const Eigen::Vector3d ext(box.size().x(), box.size().y(), box.max.z() - cut);
  const double h = params.voxel > 0 ? params.voxel : ext.maxCoeff() / params.resolution;
  Grid g;
  g.h = h;
  g.o[0] = box.min.x() - 2 * h;
  g.o[1] = box.min.y() - 2 * h;
  g.o[2] = cut - 1.5 * h;  // the cut falls half-way between two sample planes
  const double top[3] = {box.max.x(), box.max.y(), box.max.z()};
  for (int a = 0; a < 3; ++a)
    g.n[a] = static_cast<int>(std::ceil((top[a] - g.o[a]) / h)) + 3;
  if (static_cast<double>(g.n[0]) * g.n[1] * g.n[2] > 4.0e8)
    throw err("resolution",
              "the grid would have more than 400 million samples; use a coarser voxel");

  const std::size_t N = g.size();
  // Few big buffers, reused from stage to stage: at 256^3 each one is tens
  // of megabytes, and first touching a page costs more here than the work
  // done on it. `votes` becomes the inside mask, `dist` the signed field.
  std::vector<std::uint8_t> votes(N, 0);
  std::vector<float> dist(N, static_cast<float>(h));
  {
    std::vector<Crossing> cr[3];
    tbb::parallel_invoke([&] { cr[0] = scanConvert(mesh, g, 0); },
                         [&] { cr[1] = scanConvert(mesh, g, 1); },
                         [&] { cr[2] = scanConvert(mesh, g, 2); });
    for (int axis = 0; axis < 3; ++axis) {
      progress.checkCancelled();
      progress.report(0.1 + 0.15 * axis, "printable: voxelise");
      // Along z only from above: from below, a line enters the bust through
      // its open cut without crossing anything.
      castVotes(cr[axis], g, axis, axis != 2, votes, dist);
    }
  }
  PrintableReport rep;
  rep.voxel = h;
  for (int a = 0; a < 3; ++a)
    rep.dims[a] = g.n[a];
  rep.cut_z = cut;
  std::vector<std::uint8_t>& inside = votes;
  for (std::size_t i = 0; i < N; ++i) {
    const std::uint8_t v = votes[i];
    rep.disputed_samples += v != 0 && v != 5;
    inside[i] = v >= 3;
  }
  const std::size_t plane = static_cast<std::size_t>(g.n[0]) * g.n[1];
  std::fill(inside.begin(), inside.begin() + 2 * plane, 0);  // below the cut
  progress.checkCancelled();
  progress.report(0.55, "printable: repair");
  cleanTopology(inside, g, rep.voids_filled, rep.island_samples);
  if (std::find(inside.begin(), inside.end(), 1) == inside.end())
    throw err("mesh", "no solid above the cut: the surface does not enclose a volume");

  progress.report(0.6, "printable: field");
  const float minMag = static_cast<float>(0.02 * h);
  std::vector<float>& value = dist;
  tbb::parallel_for(tbb::blocked_range<int>(0, g.n[2]), [&](const tbb::blocked_range<int>& zs) {
    for (int z = zs.begin(); z != zs.end(); ++z) {
      const float below = static_cast<float>(cut - (g.o[2] + z * h));
      for (std::size_t i = z * plane; i < (z + 1) * plane; ++i) {
        const float d = std::max(dist[i], minMag);
        value[i] = std::max(inside[i] ? -d : d, below);
      }
    }
  });

  if (params.wall_thickness > 0) {
    progress.report(0.65, "printable: hollow");
    const double t = params.wall_thickness;
    const std::vector<float> depthSamples = distanceInside(inside, g, progress);
    // Depth below the surface: the surface lies about half a sample outside
    // the last inside sample.
    auto depth = [&](std::size_t i) { return inside[i] ? (depthSamples[i] - 0.5) * h : 0.0; };
    progress.checkCancelled();
    progress.report(0.72, "printable: drain and wall");
    const double r = 0.5 * params.drain_hole_diameter;
    // The drain goes up through the base where the cavity is widest: probe a
    // layer a hole's radius above the cavity floor, so that the base's own
    // distance does not decide, and take its deepest sample.
    const int layer = std::clamp(static_cast<int>(std::lround((cut + t + r + 2 * h - g.o[2]) / h)),
                                 0, g.n[2] - 1);
    double bestDepth = -1;
    int bx = 0, by = 0;
    for (int y = 0; y < g.n[1]; ++y)
      for (int x = 0; x < g.n[0]; ++x) {
        const double dd = depth(g.index(x, y, layer));
        if (dd > bestDepth) {
          bestDepth = dd;
          bx = x;
          by = y;
        }
      }
    if (bestDepth < t + r + h)
      throw err("hollow", "the model is too thin for a " + std::to_string(t) +
                              " wall with a drain hole; print it solid");
    const double hx = g.o[0] + bx * h, hy = g.o[1] + by * h, holeTop = cut + t + 1.5 * h;
    tbb::parallel_for(tbb::blocked_range<int>(0, g.n[2]), [&](const tbb::blocked_range<int>& zs) {
      for (int z = zs.begin(); z != zs.end(); ++z)
        for (int y = 0; y < g.n[1]; ++y)
          for (int x = 0; x < g.n[0]; ++x) {
            const std::size_t i = g.index(x, y, z);
            if (!inside[i]) continue;
            float f = std::max(value[i], static_cast<float>(depth(i) - t));
            const double px = g.o[0] + x * h - hx, py = g.o[1] + y * h - hy, pz = g.o[2] + z * h;
            const double hole = std::min(r - std::sqrt(px * px + py * py), holeTop - pz);
            f = std::max(f, static_cast<float>(hole));
            value[i] = f;
          }
    });
    // A cavity the wall sealed off (a narrow neck) is made solid again.
    progress.checkCancelled();
    progress.report(0.76, "printable: reseal");
    for (std::size_t i = 0; i < N; ++i)
      inside[i] = value[i] < 0;
    std::size_t sealed = 0, pieces = 0;
    cleanTopology(inside, g, sealed, pieces);
    for (std::size_t i = 0; i < N; ++i) {
      if (inside[i] && value[i] >= 0) value[i] = -0.5f * static_cast<float>(h);
      if (!inside[i] && value[i] < 0) value[i] = 0.5f * static_cast<float>(h);
    }
    rep.hollowed = true;
    rep.drain_hole_x = hx;
    rep.drain_hole_y = hy;
  }

  progress.checkCancelled();
  progress.report(0.8, "printable: surface");
  ScalarGridView view;
  view.dims = Eigen::Vector3i(g.n[0], g.n[1], g.n[2]);
  view.origin = Eigen::Vector3d(g.o[0], g.o[1], g.o[2]);
  view.voxel = h;
  view.values = value.data();
  MarchingCubesParams mcp;
  mcp.iso = 0.0f;
  mcp.compute_normals = false;
  TriangleMesh out = marchingCubes(view, mcp, progress.sub(0.8, 0.95));
  if (out.faces.empty()) throw err("mesh", "the repaired model has no surface");

  // Defensive: one shell only (the grid step above should already ensure it).
  std::vector<int> label;
  const std::size_t comps = labelFaceComponents(out, label);
  if (comps > 1) {
    std::vector<std::size_t> count(comps, 0);
    for (int l : label)
      ++count[l];
    const int keep = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
    TriangleMesh one;
    std::vector<int> remap(out.vertices.size(), -1);
    for (std::size_t f = 0; f < out.faces.size(); ++f) {
      if (label[f] != keep) continue;
      Vec3i t;
      for (int k = 0; k < 3; ++k) {
        int& r = remap[out.faces[f][k]];
        if (r < 0) {
          r = static_cast<int>(one.vertices.size());
          one.vertices.push_back(out.vertices[out.faces[f][k]]);
        }
        t[k] = r;
      }
      one.faces.push_back(t);
    }
    out = std::move(one);
  }
  if (params.place_on_bed) {
    const AxisBox b = out.bounds();
    rep.offset = Eigen::Vector3d(-b.center().x(), -b.center().y(), -b.min.z());
    out.transform(Eigen::Matrix3d::Identity(), rep.offset);
    rep.drain_hole_x += rep.offset.x();
    rep.drain_hole_y += rep.offset.y();
  }
  progress.report(1.0, "printable");
  if (report) *report = rep;
  return out;
}

}  // namespace headscan
