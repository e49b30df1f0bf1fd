// Volumetric repair of a selected bust into one printable shell (see
// printable.h for the method and its source).

#include "engine/print/printable.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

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
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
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
  std::sort(out.begin(), out.end(), [](const Crossing& x, const Crossing& y) {
    return x.column < y.column || (x.column == y.column && x.t < y.t);
  });
  return out;
}

// Votes and axis distances from one axis's crossings.
void castVotes(const std::vector<Crossing>& cr, const Grid& g, int axis, bool fromBelow,
               std::vector<std::uint8_t>& votes, std::vector<float>& dist) {
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const std::size_t sa = g.stride(axis), sb = g.stride(b), sc = g.stride(c);
  const int na = g.n[axis];
  std::size_t q = 0;
  while (q < cr.size()) {
    const std::uint32_t col = cr[q].column;
    std::size_t e = q;
    while (e < cr.size() && cr[e].column == col)
      ++e;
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
    q = e;
  }
}

// Fills enclosed voids and keeps the largest 6-connected solid piece.
void cleanTopology(std::vector<std::uint8_t>& inside, const Grid& g, std::size_t& voids,
                   std::size_t& islands) {
  const std::size_t N = g.size();
  std::vector<std::uint8_t> mark(N, 0);  // 1: outside reached from the border
  std::vector<std::uint32_t> queue;
  queue.reserve(1 << 20);
  auto neighbours = [&](std::size_t i, auto&& visit) {
    const int x = static_cast<int>(i % g.n[0]);
    const int y = static_cast<int>((i / g.n[0]) % g.n[1]);
    const int z = static_cast<int>(i / (static_cast<std::size_t>(g.n[0]) * g.n[1]));
    if (x > 0) visit(i - 1);
    if (x + 1 < g.n[0]) visit(i + 1);
    if (y > 0) visit(i - g.n[0]);
    if (y + 1 < g.n[1]) visit(i + g.n[0]);
    if (z > 0) visit(i - static_cast<std::size_t>(g.n[0]) * g.n[1]);
    if (z + 1 < g.n[2]) visit(i + static_cast<std::size_t>(g.n[0]) * g.n[1]);
  };
  for (int z = 0; z < g.n[2]; ++z)
    for (int y = 0; y < g.n[1]; ++y)
      for (int x = 0; x < g.n[0]; ++x) {
        if (x != 0 && y != 0 && z != 0 && x != g.n[0] - 1 && y != g.n[1] - 1 && z != g.n[2] - 1)
          continue;
        const std::size_t i = g.index(x, y, z);
        if (!inside[i] && !mark[i]) {
          mark[i] = 1;
          queue.push_back(static_cast<std::uint32_t>(i));
        }
      }
  for (std::size_t h = 0; h < queue.size(); ++h) {
    neighbours(queue[h], [&](std::size_t j) {
      if (!inside[j] && !mark[j]) {
        mark[j] = 1;
        queue.push_back(static_cast<std::uint32_t>(j));
      }
    });
  }
  for (std::size_t i = 0; i < N; ++i)
    if (!inside[i] && !mark[i]) {
      inside[i] = 1;
      ++voids;
    }
  // Solid pieces: label, remember the largest.
  std::vector<std::uint32_t> label(N, 0);
  std::uint32_t next = 0, best = 0;
  std::size_t bestSize = 0;
  for (std::size_t s = 0; s < N; ++s) {
    if (!inside[s] || label[s]) continue;
    ++next;
    queue.clear();
    queue.push_back(static_cast<std::uint32_t>(s));
    label[s] = next;
    for (std::size_t h = 0; h < queue.size(); ++h) {
      neighbours(queue[h], [&](std::size_t j) {
        if (inside[j] && !label[j]) {
          label[j] = next;
          queue.push_back(static_cast<std::uint32_t>(j));
        }
      });
    }
    if (queue.size() > bestSize) {
      bestSize = queue.size();
      best = next;
    }
  }
  for (std::size_t i = 0; i < N; ++i)
    if (inside[i] && label[i] != best) {
      inside[i] = 0;
      ++islands;
    }
}

// 1-D squared distance transform (Felzenszwalb & Huttenlocher 2012) of f
// (0 on sources, large elsewhere), in place; sample spacing 1.
void edt1d(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
           std::vector<double>& zb, int n) {
  auto meet = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  int k = 0;
  v[0] = 0;
  zb[0] = -std::numeric_limits<double>::infinity();
  zb[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= zb[k]) {
      --k;
      s = meet(q, v[k]);
    }
    ++k;
    v[k] = q;
    zb[k] = s;
    zb[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (zb[k + 1] < q)
      ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
  for (int q = 0; q < n; ++q)
    f[q] = d[q];
}

// Euclidean distance (in samples) from each inside sample to the nearest outside one.
std::vector<float> distanceInside(const std::vector<std::uint8_t>& inside, const Grid& g,
                                  const Progress& progress) {
  const std::size_t N = g.size();
  std::vector<float> dt(N);
  const double big = 1e12;
  for (std::size_t i = 0; i < N; ++i)
    dt[i] = inside[i] ? static_cast<float>(big) : 0.f;
  const int nmax = std::max({g.n[0], g.n[1], g.n[2]});
  std::vector<double> f(nmax), d(nmax), zb(nmax + 1);
  std::vector<int> v(nmax);
  for (int axis = 0; axis < 3; ++axis) {
    progress.checkCancelled();
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const std::size_t sa = g.stride(axis), sb = g.stride(b), sc = g.stride(c);
    for (int kc = 0; kc < g.n[c]; ++kc)
      for (int jb = 0; jb < g.n[b]; ++jb) {
        const std::size_t base = jb * sb + kc * sc;
        for (int i = 0; i < g.n[axis]; ++i)
          f[i] = dt[base + i * sa];
        edt1d(f, d, v, zb, g.n[axis]);
        for (int i = 0; i < g.n[axis]; ++i)
          dt[base + i * sa] = static_cast<float>(f[i]);
      }
  }
  for (auto& x : dt)
    x = std::sqrt(x);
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
  std::vector<std::uint8_t> votes(N, 0);
  std::vector<float> dist(N, static_cast<float>(h));
  for (int axis = 0; axis < 3; ++axis) {
    progress.checkCancelled();
    progress.report(0.1 + 0.15 * axis, "printable: voxelise");
    const auto cr = scanConvert(mesh, g, axis);
    // Along z only from above: from below, a line enters the bust through
    // its open cut without crossing anything.
    castVotes(cr, g, axis, axis != 2, votes, dist);
  }
  PrintableReport rep;
  rep.voxel = h;
  for (int a = 0; a < 3; ++a)
    rep.dims[a] = g.n[a];
  rep.cut_z = cut;
  std::vector<std::uint8_t> inside(N);
  for (std::size_t i = 0; i < N; ++i) {
    inside[i] = votes[i] >= 3;
    if (votes[i] != 0 && votes[i] != 5) ++rep.disputed_samples;
  }
  votes.clear();
  votes.shrink_to_fit();
  const std::size_t plane = static_cast<std::size_t>(g.n[0]) * g.n[1];
  std::fill(inside.begin(), inside.begin() + 2 * plane, 0);  // below the cut
  progress.checkCancelled();
  progress.report(0.55, "printable: repair");
  cleanTopology(inside, g, rep.voids_filled, rep.island_samples);
  if (std::find(inside.begin(), inside.end(), 1) == inside.end())
    throw err("mesh", "no solid above the cut: the surface does not enclose a volume");

  const float minMag = static_cast<float>(0.02 * h);
  std::vector<float> value(N);
  for (std::size_t i = 0; i < N; ++i) {
    const float d = std::max(dist[i], minMag);
    const double z = g.o[2] + static_cast<double>(i / plane) * h;
    value[i] = std::max(inside[i] ? -d : d, static_cast<float>(cut - z));
  }
  dist.clear();
  dist.shrink_to_fit();

  if (params.wall_thickness > 0) {
    progress.report(0.65, "printable: hollow");
    const double t = params.wall_thickness;
    const std::vector<float> depthSamples = distanceInside(inside, g, progress);
    // Depth below the surface: the surface lies about half a sample outside
    // the last inside sample.
    auto depth = [&](std::size_t i) { return inside[i] ? (depthSamples[i] - 0.5) * h : 0.0; };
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
    for (int z = 0; z < g.n[2]; ++z)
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
    // A cavity the wall sealed off (a narrow neck) is made solid again.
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
  value.clear();
  value.shrink_to_fit();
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
