// Marching cubes over a regular grid, parallel over z slabs.
//
// Vertices are welded by construction: every crossing belongs to one grid
// edge, and every grid edge to the z plane of its lower end. A first pass
// counts each plane's crossings, a prefix sum gives each plane its vertex
// range, and a second pass (tasks over runs of cell slabs) numbers the
// crossings of each plane in the same fixed order, writes the vertices of the
// planes it owns and the triangles of its cells. Each plane is first reduced
// to one byte per sample (inside, usable), which is all the topology needs.
// The result does not depend on how many threads ran it.

#include "engine/meshing/marching_cubes.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/meshing/marching_cubes_table.h"

namespace headscan {

namespace {

using mc_detail::caseTable;
using mc_detail::kEdgeAxis;
using mc_detail::kEdgeCorners;
using mc_detail::kFaceCorners;

// Crossings are kept this fraction of a voxel away from the grid samples, so
// that no two vertices of a triangle coincide when the surface passes through
// a sample (zero-area faces upset printers' slicers and admesh).
constexpr double kMinEdgeFraction = 0.01;

class Grid {
 public:
  explicit Grid(const ScalarGridView& view)
      : view_(view),
        nx_(view.dims.x()),
        ny_(view.dims.y()),
        nz_(view.dims.z()),
        plane_(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_)) {}

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  std::size_t plane() const { return plane_; }
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(nx_) * static_cast<std::size_t>(y) +
           plane_ * static_cast<std::size_t>(z);
  }
  float value(std::size_t i) const { return view_.values[i]; }
  /// A sample the surface may use: finite, and valid when there is a mask.
  bool usable(std::size_t i) const {
    return std::isfinite(view_.values[i]) && (view_.valid == nullptr || view_.valid[i] != 0);
  }

 private:
  const ScalarGridView& view_;
  int nx_, ny_, nz_;
  std::size_t plane_;
};

constexpr std::uint8_t kInside = 1;
constexpr std::uint8_t kUsable = 2;

/// One byte per sample of plane z: kInside | kUsable.
void classifyPlane(const Grid& g, int z, float iso, std::vector<std::uint8_t>& out) {
  out.resize(g.plane());
  const std::size_t base = g.index(0, 0, z);
  for (std::size_t i = 0; i < g.plane(); ++i) {
    const std::uint8_t usable = g.usable(base + i) ? kUsable : 0;
    out[i] = static_cast<std::uint8_t>(usable | (usable && g.value(base + i) < iso ? kInside : 0));
  }
}

/// Whether an edge between samples of classes a and b carries a crossing.
inline bool crosses(std::uint8_t a, std::uint8_t b) {
  return (a & b & kUsable) && ((a ^ b) & kInside);
}

/// Visits the crossing edges owned by a plane (classes `lo`; `hi` is the
/// plane above, or null for the top plane) in the fixed order every pass
/// uses: points row by row, and at each point its x, y then z edge.
template <typename F>
void forEachPlaneEdge(const Grid& g, const std::uint8_t* lo, const std::uint8_t* hi, F&& visit) {
  const int nx = g.nx(), ny = g.ny();
  for (int y = 0; y < ny; ++y) {
    const std::uint8_t* row = lo + static_cast<std::size_t>(nx) * y;
    const std::uint8_t* rowUp = row + nx;
    const std::uint8_t* rowHi = hi ? hi + static_cast<std::size_t>(nx) * y : nullptr;
    for (int x = 0; x < nx; ++x) {
      const std::uint8_t c = row[x];
      if (x + 1 < nx && crosses(c, row[x + 1])) visit(x, y, 0);
      if (y + 1 < ny && crosses(c, rowUp[x])) visit(x, y, 1);
      if (rowHi && crosses(c, rowHi[x])) visit(x, y, 2);
    }
  }
}

/// Central-difference gradient (one-sided at the border or next to an unusable sample).
Eigen::Vector3d gradientAt(const Grid& g, int x, int y, int z) {
  const int p[3] = {x, y, z};
  const int n[3] = {g.nx(), g.ny(), g.nz()};
  const std::size_t stride[3] = {1, static_cast<std::size_t>(g.nx()), g.plane()};
  const std::size_t i = g.index(x, y, z);
  Eigen::Vector3d grad = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    const bool lo = p[a] > 0 && g.usable(i - stride[a]);
    const bool hi = p[a] + 1 < n[a] && g.usable(i + stride[a]);
    if (lo && hi) {
      grad[a] = 0.5 * (double(g.value(i + stride[a])) - double(g.value(i - stride[a])));
    } else if (hi) {
      grad[a] = double(g.value(i + stride[a])) - double(g.value(i));
    } else if (lo) {
      grad[a] = double(g.value(i)) - double(g.value(i - stride[a]));
    }
  }
  return grad;
}

/// The centre vertex of a loop, in cell coordinates: the mean of its
/// crossings pulled a quarter of the way to the cell's middle, so that a loop
/// lying in one face does not put its centre in that face too.
Eigen::Vector3d loopCentre(std::uint16_t edges, const float gv[8]) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int e = 0; e < 12; ++e) {
    if (!((edges >> e) & 1)) continue;
    const int c0 = kEdgeCorners[e][0], c1 = kEdgeCorners[e][1];
    double t = double(gv[c0]) / (double(gv[c0]) - double(gv[c1]));
    t = std::clamp(t, kMinEdgeFraction, 1.0 - kMinEdgeFraction);
    Eigen::Vector3d p(c0 & 1, (c0 >> 1) & 1, (c0 >> 2) & 1);
    p[kEdgeAxis[e]] += t;
    sum += p;
    ++n;
  }
  const Eigen::Vector3d mean = sum / std::max(n, 1);
  return mean + 0.25 * (Eigen::Vector3d::Constant(0.5) - mean);
}

/// Unit gradient of the cell's trilinear interpolant at `p` (cell coordinates).
Vec3f trilinearNormal(const float gv[8], const Eigen::Vector3d& p) {
  Eigen::Vector3d grad = Eigen::Vector3d::Zero();
  for (int c = 0; c < 8; ++c) {
    const int b[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
    double w[3];
    for (int a = 0; a < 3; ++a)
      w[a] = b[a] ? p[a] : 1.0 - p[a];
    for (int a = 0; a < 3; ++a) {
      const double dw = b[a] ? 1.0 : -1.0;
      grad[a] += double(gv[c]) * dw * w[(a + 1) % 3] * w[(a + 2) % 3];
    }
  }
  const double len = grad.norm();
  return len > 0 ? Vec3f((grad / len).cast<float>()) : Vec3f::Zero();
}

void validate(const ScalarGridView& grid, const MarchingCubesParams& params) {
  const std::string source = "marching cubes grid";
  if ((grid.dims.array() < 2).any())
    throw InputError(source, "needs at least 2 samples along each axis (dims " +
                                 std::to_string(grid.dims.x()) + " x " +
                                 std::to_string(grid.dims.y()) + " x " +
                                 std::to_string(grid.dims.z()) + ")");
  if (grid.values == nullptr) throw InputError(source, "no values");
  if (!(grid.voxel > 0.0) || !std::isfinite(grid.voxel))
    throw InputError(source, "voxel size must be positive and finite");
  if (!grid.origin.allFinite()) throw InputError(source, "origin is not finite");
  if (!std::isfinite(params.iso)) throw InputError(source, "iso value is not finite");
  const double samples = double(grid.dims.x()) * double(grid.dims.y()) * double(grid.dims.z());
  // Vertex ids are 32-bit; a grid of 2^31 samples could overflow them.
  if (samples > double(std::numeric_limits<int>::max()))
    throw InputError(source, "too many samples for 32-bit vertex ids");
}

}  // namespace

TriangleMesh marchingCubes(const ScalarGridView& view, const MarchingCubesParams& params,
                           const Progress& progress) {
  validate(view, params);
  const Grid g(view);
  const float iso = params.iso;
  const auto& table = caseTable();
  const int nz = g.nz();

  // Pass 1: crossings per plane.
  std::vector<std::size_t> planeCount(static_cast<std::size_t>(nz), 0);
  std::atomic<bool> stop{false};
  struct Scratch {
    std::vector<std::uint8_t> classLo, classHi;
    std::vector<int> mapLo, mapHi;  // vertex id per (point, axis), -1 where none
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& r) {
    Scratch& s = scratch.local();
    classifyPlane(g, r.begin(), iso, s.classLo);
    for (int z = r.begin(); z != r.end(); ++z) {
      if (stop.load(std::memory_order_relaxed)) return;
      if (progress.cancelled()) {
        stop = true;
        return;
      }
      const bool top = z + 1 == nz;
      if (!top) classifyPlane(g, z + 1, iso, s.classHi);
      std::size_t n = 0;
      forEachPlaneEdge(g, s.classLo.data(), top ? nullptr : s.classHi.data(),
                       [&n](int, int, int) { ++n; });
      planeCount[static_cast<std::size_t>(z)] = n;
      std::swap(s.classLo, s.classHi);
    }
  });
  if (stop) throw Cancelled();
  progress.report(0.2, "marching cubes");

  std::vector<std::size_t> planeOffset(static_cast<std::size_t>(nz) + 1, 0);
  for (int z = 0; z < nz; ++z)
    planeOffset[static_cast<std::size_t>(z) + 1] =
        planeOffset[static_cast<std::size_t>(z)] + planeCount[static_cast<std::size_t>(z)];
  const std::size_t vertexCount = planeOffset.back();
  if (vertexCount > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InputError(std::string("marching cubes grid"),
                     "too many crossings for 32-bit vertex ids");

  TriangleMesh mesh;
  mesh.vertices.resize(vertexCount);
  if (params.compute_normals) mesh.normals.resize(vertexCount);

  // For each cell edge: which plane (0 lower, 1 upper) and which point of it
  // owns the edge, and along which axis.
  struct EdgeRef {
    int dz;
    std::size_t point_offset;
    int axis;
  };
  std::array<EdgeRef, 12> edgeRef{};
  for (int e = 0; e < 12; ++e) {
    const int c = kEdgeCorners[e][0];
    edgeRef[e] = {(c >> 2) & 1,
                  static_cast<std::size_t>(c & 1) +
                      static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>((c >> 1) & 1),
                  kEdgeAxis[e]};
  }
  std::array<std::size_t, 4> cornerOffset{};  // in-plane offsets of corners 0..3 (4..7 above)
  for (int c = 0; c < 4; ++c)
    cornerOffset[c] = static_cast<std::size_t>(c & 1) +
                      static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>((c >> 1) & 1);

  const int slabs = nz - 1;
  std::vector<std::vector<Vec3i>> slabFaces(static_cast<std::size_t>(slabs));
  // Centre vertices of loops that cannot be triangulated off the cell's faces
  // (see marching_cubes_table.cpp); a slab numbers its own as -1, -2, ...
  // until all slabs are done.
  std::vector<std::vector<Vec3f>> slabCentres(static_cast<std::size_t>(slabs));
  std::vector<std::vector<Vec3f>> slabCentreNormals(static_cast<std::size_t>(slabs));
  std::atomic<int> slabsDone{0};

  auto numberPlane = [&](int z, const std::vector<std::uint8_t>& lo,
                         const std::vector<std::uint8_t>* hi, std::vector<int>& map) {
    map.assign(3 * g.plane(), -1);
    int id = static_cast<int>(planeOffset[static_cast<std::size_t>(z)]);
    forEachPlaneEdge(g, lo.data(), hi ? hi->data() : nullptr, [&](int x, int y, int a) {
      map[3 * (static_cast<std::size_t>(x) + static_cast<std::size_t>(g.nx()) * y) +
          static_cast<std::size_t>(a)] = id++;
    });
  };
  auto writePlaneVertices = [&](int z, const std::vector<int>& map) {
    for (int y = 0; y < g.ny(); ++y) {
      for (int x = 0; x < g.nx(); ++x) {
        const std::size_t point =
            static_cast<std::size_t>(x) + static_cast<std::size_t>(g.nx()) * y;
        for (int a = 0; a < 3; ++a) {
          const int id = map[3 * point + static_cast<std::size_t>(a)];
          if (id < 0) continue;
          const std::size_t i = g.index(x, y, z);
          const std::size_t j = i + (a == 0   ? 1
                                     : a == 1 ? static_cast<std::size_t>(g.nx())
                                              : g.plane());
          const double vi = g.value(i), vj = g.value(j);
          double t = (double(iso) - vi) / (vj - vi);
          t = std::clamp(t, kMinEdgeFraction, 1.0 - kMinEdgeFraction);
          Eigen::Vector3d p(x, y, z);
          p[a] += t;
          mesh.vertices[static_cast<std::size_t>(id)] =
              (view.origin + view.voxel * p).cast<float>();
          if (params.compute_normals) {
            Eigen::Vector3i q(x, y, z);
            const Eigen::Vector3d g0 = gradientAt(g, q.x(), q.y(), q.z());
            q[a] += 1;
            const Eigen::Vector3d g1 = gradientAt(g, q.x(), q.y(), q.z());
            const Eigen::Vector3d n = (1.0 - t) * g0 + t * g1;
            const double len = n.norm();
            mesh.normals[static_cast<std::size_t>(id)] =
                len > 0 ? Vec3f((n / len).cast<float>()) : Vec3f::Zero();
          }
        }
      }
    }
  };

  tbb::parallel_for(tbb::blocked_range<int>(0, slabs), [&](const tbb::blocked_range<int>& r) {
    Scratch& s = scratch.local();
    // The lower plane of the first slab: numbered here, its vertices written here.
    classifyPlane(g, r.begin(), iso, s.classLo);
    classifyPlane(g, r.begin() + 1, iso, s.classHi);
    numberPlane(r.begin(), s.classLo, &s.classHi, s.mapLo);
    for (int z = r.begin(); z != r.end(); ++z) {
      if (stop.load(std::memory_order_relaxed)) return;
      if (progress.cancelled()) {
        stop = true;
        return;
      }
      writePlaneVertices(z, s.mapLo);
      // The upper plane: numbered for this slab's cells; its vertices are
      // written by the slab above (or here for the top plane).
      const bool top = z + 2 == nz;
      std::swap(s.classLo, s.classHi);  // classLo is now plane z + 1
      if (!top) classifyPlane(g, z + 2, iso, s.classHi);
      numberPlane(z + 1, s.classLo, top ? nullptr : &s.classHi, s.mapHi);
      if (top) writePlaneVertices(z + 1, s.mapHi);
      const std::vector<int>* maps[2] = {&s.mapLo, &s.mapHi};
      const float* lowerValues = view.values + g.index(0, 0, z);
      auto& faces = slabFaces[static_cast<std::size_t>(z)];
      for (int y = 0; y + 1 < g.ny(); ++y) {
        for (int x = 0; x + 1 < g.nx(); ++x) {
          const std::size_t point =
              static_cast<std::size_t>(x) + static_cast<std::size_t>(g.nx()) * y;
          // A cell with no crossing edge has nothing to mesh: its 12 edge
          // slots are all -1. Checking the lower plane's owned edges and the
          // upper plane's is cheaper than reading 8 values.
          const int* lo = s.mapLo.data() + 3 * point;
          const int* hi = s.mapHi.data() + 3 * point;
          const std::size_t nx3 = 3 * static_cast<std::size_t>(g.nx());
          if ((lo[0] & lo[1] & lo[2] & lo[3 + 1] & lo[3 + 2] & lo[nx3] & lo[nx3 + 2] &
               lo[nx3 + 3 + 2] & hi[0] & hi[1] & hi[3 + 1] & hi[nx3]) < 0) {
            continue;  // the AND of ids is negative only when all twelve are -1
          }
          float gv[8];
          int config = 0;
          bool usable = true;
          for (int c = 0; c < 8; ++c) {
            const std::size_t i = point + cornerOffset[c & 3] + (c >> 2) * g.plane();
            if (!g.usable(g.index(0, 0, z) + i)) {
              usable = false;
              break;
            }
            gv[c] = lowerValues[i] - iso;
            config |= (gv[c] < 0.0f ? 1 : 0) << c;
          }
          if (!usable || config == 0 || config == 255) continue;
          int connected = 0;
          const int ambiguous = table.ambiguous_faces[config];
          if (ambiguous != 0) {
            for (int f = 0; f < 6; ++f) {
              if (!((ambiguous >> f) & 1)) continue;
              const auto& q = kFaceCorners[f];
              // Asymptotic decider: the bilinear interpolant's saddle lies
              // inside exactly when the inside diagonal's product of
              // distances exceeds the outside one's. Both cells sharing the
              // face compute it from the same four floats.
              const double d03 = double(gv[q[0]]) * double(gv[q[3]]);
              const double d12 = double(gv[q[1]]) * double(gv[q[2]]);
              const bool inside03 = gv[q[0]] < 0.0f;
              if (inside03 ? d03 > d12 : d12 > d03) connected |= 1 << f;
            }
          }
          const auto& entry = table.entry(config, connected);
          int centreId[4] = {0, 0, 0, 0};
          for (int k = 0; k < entry.centre_count; ++k) {
            auto& centres = slabCentres[static_cast<std::size_t>(z)];
            centreId[k] = -static_cast<int>(centres.size()) - 1;
            const Eigen::Vector3d local = loopCentre(entry.centre_edges[k], gv);
            centres.push_back(
                (view.origin + view.voxel * (Eigen::Vector3d(x, y, z) + local)).cast<float>());
            if (params.compute_normals)
              slabCentreNormals[static_cast<std::size_t>(z)].push_back(trilinearNormal(gv, local));
          }
          for (int t = 0; t < entry.triangle_count; ++t) {
            Vec3i tri;
            for (int k = 0; k < 3; ++k) {
              const int id = entry.edges[3 * t + k];
              if (id >= 12) {
                tri[k] = centreId[id - 12];
                continue;
              }
              const EdgeRef& ref = edgeRef[id];
              tri[k] = (*maps[ref.dz])[3 * (point + ref.point_offset) +
                                       static_cast<std::size_t>(ref.axis)];
            }
            faces.push_back(tri);
          }
        }
      }
      std::swap(s.mapLo, s.mapHi);
      const int done = ++slabsDone;
      if ((done & 7) == 0) progress.report(0.2 + 0.7 * double(done) / slabs, "marching cubes");
    }
  });
  if (stop) throw Cancelled();

  std::size_t faceCount = 0;
  for (const auto& f : slabFaces)
    faceCount += f.size();
  mesh.faces.reserve(faceCount);
  for (std::size_t z = 0; z < slabFaces.size(); ++z) {
    const int centreBase = static_cast<int>(mesh.vertices.size());
    for (Vec3i f : slabFaces[z]) {
      for (int k = 0; k < 3; ++k)
        if (f[k] < 0) f[k] = centreBase - f[k] - 1;
      mesh.faces.push_back(f);
    }
    std::vector<Vec3i>().swap(slabFaces[z]);
    mesh.vertices.insert(mesh.vertices.end(), slabCentres[z].begin(), slabCentres[z].end());
    if (params.compute_normals)
      mesh.normals.insert(mesh.normals.end(), slabCentreNormals[z].begin(),
                          slabCentreNormals[z].end());
  }
  if (mesh.vertices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InputError(std::string("marching cubes grid"), "too many vertices for 32-bit ids");

  // Crossings on edges whose cells were all skipped (a mask, a NaN) belong
  // to no triangle: drop them so the mesh has no stray vertices.
  const std::size_t total = mesh.vertices.size();
  std::vector<int> remap(total, -1);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k)
      remap[static_cast<std::size_t>(f[k])] = 0;
  std::size_t used = 0;
  for (auto& r : remap)
    if (r == 0) r = static_cast<int>(used++);
  if (used != total) {
    for (std::size_t i = 0; i < total; ++i) {
      if (remap[i] < 0) continue;
      mesh.vertices[static_cast<std::size_t>(remap[i])] = mesh.vertices[i];
      if (params.compute_normals)
        mesh.normals[static_cast<std::size_t>(remap[i])] = mesh.normals[i];
    }
    mesh.vertices.resize(used);
    if (params.compute_normals) mesh.normals.resize(used);
    for (auto& f : mesh.faces)
      for (int k = 0; k < 3; ++k)
        f[k] = remap[static_cast<std::size_t>(f[k])];
  }
  progress.report(1.0, "marching cubes");
  return mesh;
}

}  // namespace headscan
