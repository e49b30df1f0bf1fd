#include "engine/compare/distance.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "engine/compare/closest_point.h"
#include "engine/core/error.h"

namespace headscan::compare {

namespace {
// A literal source name would be ambiguous between InputError's string and path constructors.
InputError inputError(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}
}  // namespace

namespace {

using detail::Feature;

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

struct TriangleIndex::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  /// Corners of the non-degenerate faces side by side, in BVH primitive
  /// order: the query callback reads one primitive's 36 bytes in a row
  /// instead of three scattered vertices. Float as in the mesh (the distance
  /// is computed in double from them, exactly).
  std::vector<std::array<Vec3f, 3>> corners;
  std::vector<int> original_face;  // BVH primitive -> face index of the input mesh
  // Only with `sides`:
  std::vector<Vec3i> faces;          // vertex indices per primitive
  std::vector<Vec3d> vertex_pseudo;  // angle-weighted vertex normals
  std::vector<Vec3d>
      edge_pseudo;  // per primitive, 3 edges (01, 12, 20): sum of adjacent face normals
  std::size_t degenerate = 0;
  bool sides = false;
  bool closed = false;

  Vec3d faceNormal(std::size_t prim) const {
    const std::array<Vec3f, 3>& t = corners[prim];
    const Vec3d a = t[0].cast<double>();
    return (t[1].cast<double>() - a).cross(t[2].cast<double>() - a).normalized();
  }

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

struct QueryState {
  const TriangleIndex::Impl* index;
  Vec3d p;
  double best_d2;
  int best_prim;
  Feature best_feature;
  Vec3d best_point;
};

// Embree calls this for every primitive whose bounds reach the query sphere;
// shrinking the radius prunes the rest of the BVH.
bool closestPointCallback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<QueryState*>(args->userPtr);
  const TriangleIndex::Impl& index = *state->index;
  const std::array<Vec3f, 3>& t = index.corners[args->primID];
  const detail::TrianglePoint tp = detail::closestOnTriangle(
      state->p, t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>());
  const double d2 = (tp.point - state->p).squaredNorm();
  if (d2 < state->best_d2) {
    state->best_d2 = d2;
    state->best_prim = static_cast<int>(args->primID);
    state->best_feature = tp.feature;
    state->best_point = tp.point;
    // Rounded up so that float rounding never prunes a primitive at the same distance.
    args->query->radius = static_cast<float>(std::sqrt(d2) * (1.0 + 1e-6)) + 1e-30f;
    return true;
  }
  return false;
}

}  // namespace

TriangleIndex::TriangleIndex(const TriangleMesh& mesh, const std::string& name, bool sides)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.degenerate = validateMesh(mesh, name);
  m.sides = sides;
  auto vertex = [&mesh](int i) {
    return mesh.vertices[static_cast<std::size_t>(i)].cast<double>();
  };

  // The kept faces' BVH slots: an exclusive prefix count of the non-degenerate
  // ones, so that the faces are copied in parallel and stay in mesh order.
  const std::size_t nf = mesh.faces.size();
  if (nf >= std::numeric_limits<std::uint32_t>::max())
    throw inputError(name, "more than 4 billion faces");
  std::vector<std::uint32_t> slot(nf + 1, 0);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nf, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t fi = r.begin(); fi != r.end(); ++fi) {
          const Vec3i& f = mesh.faces[fi];
          const Vec3d a = vertex(f[0]);
          slot[fi + 1] = (vertex(f[1]) - a).cross(vertex(f[2]) - a).squaredNorm() != 0.0;
        }
      });
  for (std::size_t fi = 0; fi < nf; ++fi)
    slot[fi + 1] += slot[fi];
  const std::size_t kept = slot[nf];
  m.corners.resize(kept);
  m.original_face.resize(kept);
  if (sides) m.faces.resize(kept);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nf, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t fi = r.begin(); fi != r.end(); ++fi) {
          if (slot[fi + 1] == slot[fi]) continue;
          const std::size_t p = slot[fi];
          const Vec3i& f = mesh.faces[fi];
          m.corners[p] = {mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]};
          m.original_face[p] = static_cast<int>(fi);
          if (sides) m.faces[p] = f;
        }
      });
  if (sides) {
    // Angle-weighted vertex normals and per-edge sums of the two face normals
    // (Baerentzen and Aanaes); edges matched by sorting, not hashing, for speed.
    m.vertex_pseudo.assign(mesh.vertices.size(), Vec3d::Zero());
    struct EdgeUse {
      std::uint64_t key;
      std::uint32_t slot;  // 3 * primitive + local edge
      bool operator<(const EdgeUse& o) const {
        return key < o.key || (key == o.key && slot < o.slot);
      }
    };
    std::vector<Vec3d> face_normals(kept);
    for (std::size_t p = 0; p < kept; ++p)
      face_normals[p] = m.faceNormal(p);
    std::vector<EdgeUse> uses;
    uses.reserve(kept * 3);
    for (std::size_t p = 0; p < kept; ++p) {
      const Vec3i& f = m.faces[p];
      const Vec3d& n = face_normals[p];
      for (int k = 0; k < 3; ++k) {
        const Vec3d v = vertex(f[k]);
        const Vec3d e1 = (vertex(f[(k + 1) % 3]) - v).normalized();
        const Vec3d e2 = (vertex(f[(k + 2) % 3]) - v).normalized();
        m.vertex_pseudo[f[k]] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
        uses.push_back({edgeKey(f[k], f[(k + 1) % 3]), static_cast<std::uint32_t>(3 * p + k)});
      }
    }
    std::sort(uses.begin(), uses.end());
    m.edge_pseudo.assign(kept * 3, Vec3d::Zero());
    m.closed = !uses.empty();
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i;
      Vec3d sum = Vec3d::Zero();
      while (j < uses.size() && uses[j].key == uses[i].key)
        sum += face_normals[uses[j++].slot / 3];
      if (j - i != 2) m.closed = false;
      for (std::size_t k = i; k < j; ++k)
        m.edge_pseudo[uses[k].slot] = sum;
      i = j;
    }
  }

  m.device = rtcNewDevice(nullptr);
  if (!m.device)
    throw std::runtime_error("Embree: cannot create a device (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  m.scene = rtcNewScene(m.device);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                         RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                         mesh.vertices.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), kept));
  if (!vb || !ib)
    throw std::runtime_error("Embree: cannot allocate the buffers of " + name + " (error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(m.device))) + ")");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.vertices.size(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i)
                        for (int k = 0; k < 3; ++k)
                          vb[3 * i + k] = mesh.vertices[i][k];
                    });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t fi = r.begin(); fi != r.end(); ++fi) {
                        if (slot[fi + 1] == slot[fi]) continue;
                        for (int k = 0; k < 3; ++k)
                          ib[3 * slot[fi] + k] = static_cast<unsigned>(mesh.faces[fi][k]);
                      }
                    });
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(m.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(m.scene);
  const RTCError error = rtcGetDeviceError(m.device);
  if (error != RTC_ERROR_NONE)
    throw std::runtime_error("Embree: building the BVH of " + name + " failed (error " +
                             std::to_string(static_cast<int>(error)) + ")");
}

TriangleIndex::~TriangleIndex() = default;

std::size_t TriangleIndex::degenerateFaces() const {
  return impl_->degenerate;
}
bool TriangleIndex::closed() const {
  return impl_->closed;
}

TriangleIndex::Hit TriangleIndex::closest(const Vec3d& p, double max_distance, double bound) const {
  const Impl& m = *impl_;
  QueryState state{&m,           p, std::numeric_limits<double>::infinity(), -1, Feature::Face,
                   Vec3d::Zero()};
  if (std::isfinite(max_distance)) state.best_d2 = max_distance * max_distance;
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.0f;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  if (bound < max_distance) {
    // The slack covers the query point's rounding to float, which the BVH sees.
    query.radius = static_cast<float>(bound * (1.0 + 1e-5) + 1e-6 * p.cwiseAbs().maxCoeff());
    rtcPointQuery(m.scene, &query, &context, closestPointCallback, &state);
    if (state.best_prim < 0) {  // the bound was wrong after all: search without it
      query.radius = std::isfinite(max_distance) ? static_cast<float>(max_distance * (1.0 + 1e-6))
                                                 : std::numeric_limits<float>::infinity();
      rtcPointQuery(m.scene, &query, &context, closestPointCallback, &state);
    }
  } else {
    query.radius = std::isfinite(max_distance) ? static_cast<float>(max_distance * (1.0 + 1e-6))
                                               : std::numeric_limits<float>::infinity();
    rtcPointQuery(m.scene, &query, &context, closestPointCallback, &state);
  }

  Hit hit;
  if (state.best_prim < 0) return hit;
  const auto prim = static_cast<std::size_t>(state.best_prim);
  hit.point = state.best_point;
  hit.distance = std::sqrt(state.best_d2);
  hit.face = m.original_face[prim];
  hit.normal = m.faceNormal(prim);
  if (!m.sides) return hit;
  const Vec3i& f = m.faces[prim];
  Vec3d pseudo;
  switch (state.best_feature) {
    case Feature::V0:
      pseudo = m.vertex_pseudo[f[0]];
      break;
    case Feature::V1:
      pseudo = m.vertex_pseudo[f[1]];
      break;
    case Feature::V2:
      pseudo = m.vertex_pseudo[f[2]];
      break;
    case Feature::E01:
      pseudo = m.edge_pseudo[3 * prim + 0];
      break;
    case Feature::E12:
      pseudo = m.edge_pseudo[3 * prim + 1];
      break;
    case Feature::E20:
      pseudo = m.edge_pseudo[3 * prim + 2];
      break;
    case Feature::Face:
    default:
      pseudo = hit.normal;
      break;
  }
  hit.side = (p - hit.point).dot(pseudo) < 0.0 ? -1 : 1;
  return hit;
}

DistanceStats summarize(const std::vector<float>& distances) {
  DistanceStats s;
  double sum = 0.0, sum2 = 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (float d : distances) {
    if (!std::isfinite(d)) {
      ++s.ignored;
      continue;
    }
    ++s.samples;
    sum += d;
    sum2 += static_cast<double>(d) * d;
    lo = std::min(lo, static_cast<double>(d));
    hi = std::max(hi, static_cast<double>(d));
  }
  if (s.samples > 0) {
    const auto n = static_cast<double>(s.samples);
    s.min = lo;
    s.max = hi;
    s.mean = sum / n;
    s.rms = std::sqrt(sum2 / n);
  }
  return s;
}

namespace {

Histogram histogramOf(const std::vector<float>& distances, double max, int bins) {
  Histogram h;
  h.lower = 0.0;
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  h.bin_width = max > 0.0 ? max / bins : 1.0 / bins;
  for (float d : distances) {
    if (!std::isfinite(d)) continue;
    auto bin = static_cast<std::size_t>(std::max(0.0, static_cast<double>(d)) / h.bin_width);
    h.counts[std::min(bin, h.counts.size() - 1)]++;
  }
  return h;
}

// Spreads the low 10 bits of v two apart (for a 30-bit Morton code).
std::uint32_t spreadBits(std::uint32_t v) {
  v &= 0x3ff;
  v = (v | v << 16) & 0x030000ff;
  v = (v | v << 8) & 0x0300f00f;
  v = (v | v << 4) & 0x030c30c3;
  v = (v | v << 2) & 0x09249249;
  return v;
}

// The points in Morton (Z-curve) order, so that consecutive queries are
// neighbours and each one's answer bounds the next one's search. A 1024^3
// grid is fine enough for that (a million samples put about one per
// occupied cell), and its 30-bit codes sort by three 10-bit radix passes,
// several times faster than a comparison sort of a million keys.
std::vector<std::uint32_t> spatialOrder(const std::vector<Vec3d>& points) {
  AxisBox box;
  for (const Vec3d& p : points)
    box.extend(p);
  const Vec3d size = box.size().cwiseMax(Vec3d::Constant(1e-300));
  // (code << 32 | index): sorting by the high half keeps the index with it.
  std::vector<std::uint64_t> keyed(points.size()), other(points.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, points.size(), 8192),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const Vec3d q = ((points[i] - box.min).array() / size.array() * 1023.0).matrix();
          const std::uint32_t code = spreadBits(static_cast<std::uint32_t>(q.x())) |
                                     spreadBits(static_cast<std::uint32_t>(q.y())) << 1 |
                                     spreadBits(static_cast<std::uint32_t>(q.z())) << 2;
          keyed[i] = static_cast<std::uint64_t>(code) << 32 | i;
        }
      });
  // LSD radix sort, stable, on bits 32..61.
  for (int shift = 32; shift < 62; shift += 10) {
    std::vector<std::size_t> offset(1025, 0);
    for (std::uint64_t k : keyed)
      ++offset[((k >> shift) & 0x3ff) + 1];
    for (std::size_t b = 1; b < offset.size(); ++b)
      offset[b] += offset[b - 1];
    for (std::uint64_t k : keyed)
      other[offset[(k >> shift) & 0x3ff]++] = k;
    keyed.swap(other);
  }
  std::vector<std::uint32_t> order(points.size());
  for (std::size_t i = 0; i < keyed.size(); ++i)
    order[i] = static_cast<std::uint32_t>(keyed[i]);
  return order;
}

// Distances (signed by `side` when `signs` is given) of every point, in parallel.
void queryAll(const std::vector<Vec3d>& points, const TriangleIndex& target, double max_distance,
              std::vector<float>& distances, std::vector<signed char>* signs,
              const Progress& progress, const char* stage) {
  distances.assign(points.size(), std::numeric_limits<float>::quiet_NaN());
  if (signs) signs->assign(points.size(), 1);
  if (points.size() > std::numeric_limits<std::uint32_t>::max())
    throw inputError("samples", "more than 4 billion samples");
  const std::vector<std::uint32_t> order = spatialOrder(points);
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> done{0};
  const std::size_t grain = 2048;
  progress.report(0.0, stage);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, points.size(), grain),
      [&](const tbb::blocked_range<std::size_t>& range) {
        if (stop.load(std::memory_order_relaxed)) return;
        if (progress.cancelled()) {
          stop = true;
          return;
        }
        bool have_last = false;
        Vec3d last = Vec3d::Zero();
        for (std::size_t k = range.begin(); k != range.end(); ++k) {
          const std::size_t i = order[k];
          const double bound =
              have_last ? (points[i] - last).norm() : std::numeric_limits<double>::infinity();
          const TriangleIndex::Hit hit = target.closest(points[i], max_distance, bound);
          if (hit.face < 0) continue;
          last = hit.point;
          have_last = true;
          distances[i] = static_cast<float>(hit.distance);
          if (signs) (*signs)[i] = static_cast<signed char>(hit.side);
        }
        const std::size_t total = done.fetch_add(range.size()) + range.size();
        progress.report(static_cast<double>(total) / static_cast<double>(points.size()), stage);
      });
  if (stop) throw Cancelled();
}

}  // namespace

DirectionalDistances sampleDistances(const std::vector<Vec3d>& samples, const TriangleIndex& target,
                                     double max_distance, int histogram_bins,
                                     const Progress& progress) {
  DirectionalDistances out;
  queryAll(samples, target, max_distance, out.distances, nullptr, progress, "distance");
  out.stats = summarize(out.distances);
  out.histogram = histogramOf(out.distances, out.stats.max, std::max(1, histogram_bins));
  return out;
}

ComparisonResult compareMeshes(const TriangleMesh& a, const TriangleMesh& b,
                               const DistanceParams& params, const Progress& progress) {
  if (params.histogram_bins < 1)
    throw inputError("histogram_bins",
                     "must be at least 1 (got " + std::to_string(params.histogram_bins) + ")");
  if (!(params.max_distance > 0.0))
    throw inputError("max_distance",
                     "must be positive (got " + std::to_string(params.max_distance) + ")");
  ComparisonResult result;
  // Validate both before the expensive work so a bad B is reported at once.
  const std::size_t degenerate_a = validateMesh(a, "A");
  const std::size_t degenerate_b = validateMesh(b, "B");
  if (degenerate_a > 0)
    result.warnings.push_back("A: " + std::to_string(degenerate_a) + " zero-area faces ignored");
  if (degenerate_b > 0)
    result.warnings.push_back("B: " + std::to_string(degenerate_b) + " zero-area faces ignored");
  result.bbox_diagonal_a = a.bounds().diagonal();
  result.bbox_diagonal_b = b.bounds().diagonal();

  const double share = params.both_directions ? 0.5 : 1.0;
  {
    const Progress step = progress.sub(0.0, share);
    TriangleIndex index_b(b, "B", params.signed_distance);
    const SurfaceSamples samples = sampleSurface(a, params.sampling, step.sub(0.0, 0.1));
    result.a_to_b =
        sampleDistances(samples.points, index_b, params.max_distance, params.histogram_bins,
                        step.sub(0.1, params.per_vertex ? 0.8 : 1.0));
    if (params.per_vertex) {
      std::vector<Vec3d> vertices(a.vertices.size());
      for (std::size_t i = 0; i < a.vertices.size(); ++i)
        vertices[i] = a.vertices[i].cast<double>();
      const bool want_sign = params.signed_distance && index_b.closed();
      if (params.signed_distance && !want_sign)
        result.warnings.push_back(
            "B is not closed (some edge is not shared by exactly two faces): "
            "per-vertex distances are unsigned");
      std::vector<signed char> signs;
      queryAll(vertices, index_b, params.max_distance, result.vertex_distance_a,
               want_sign ? &signs : nullptr, step.sub(0.8, 1.0), "per-vertex distance");
      if (want_sign) {
        for (std::size_t i = 0; i < signs.size(); ++i)
          result.vertex_distance_a[i] *= signs[i];
        result.is_signed = true;
      }
    }
  }
  if (params.both_directions) {
    const Progress step = progress.sub(share, 1.0);
    TriangleIndex index_a(a, "A");
    const SurfaceSamples samples = sampleSurface(b, params.sampling, step.sub(0.0, 0.1));
    result.b_to_a = sampleDistances(samples.points, index_a, params.max_distance,
                                    params.histogram_bins, step.sub(0.1, 1.0));
  }
  result.hausdorff = std::max(result.a_to_b.stats.max, result.b_to_a.stats.max);
  return result;
}

}  // namespace headscan::compare
