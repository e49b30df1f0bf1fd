#include "engine/compare/sampling.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_set>

#include "engine/core/error.h"

namespace headscan::compare {

namespace {
// A literal source name would be ambiguous between InputError's string and path constructors.
InputError inputError(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}
}  // namespace

Sampling parseSampling(const std::string& name, const std::string& field) {
  if (name == "vertex") return Sampling::Vertex;
  if (name == "edge") return Sampling::Edge;
  if (name == "face") return Sampling::Face;
  if (name == "metro") return Sampling::Metro;
  throw inputError(field, "unknown sampling '" + name + "' (expected vertex, edge, face or metro)");
}

const char* samplingName(Sampling sampling) {
  switch (sampling) {
    case Sampling::Vertex:
      return "vertex";
    case Sampling::Edge:
      return "edge";
    case Sampling::Face:
      return "face";
    case Sampling::Metro:
      return "metro";
  }
  return "?";
}

std::size_t validateMesh(const TriangleMesh& mesh, const std::string& name) {
  if (mesh.vertices.empty() || mesh.faces.empty())
    throw inputError(name, "the mesh is empty (" + std::to_string(mesh.vertices.size()) +
                               " vertices, " + std::to_string(mesh.faces.size()) +
                               " faces); a distance needs triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite())
      throw inputError(
          name, "vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or infinity)");
  }
  const int n = static_cast<int>(mesh.vertices.size());
  std::size_t degenerate = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Vec3i& face = mesh.faces[f];
    for (int k = 0; k < 3; ++k) {
      if (face[k] < 0 || face[k] >= n)
        throw inputError(name, "face " + std::to_string(f) + " refers to vertex " +
                                   std::to_string(face[k]) + " but the mesh has " +
                                   std::to_string(n) + " vertices");
    }
    const Vec3d a = mesh.vertices[face[0]].cast<double>();
    const Vec3d b = mesh.vertices[face[1]].cast<double>();
    const Vec3d c = mesh.vertices[face[2]].cast<double>();
    if ((b - a).cross(c - a).squaredNorm() == 0.0) ++degenerate;
  }
  if (degenerate == mesh.faces.size())
    throw inputError(
        name, "all " + std::to_string(degenerate) +
                  " faces are degenerate (zero area); there is no surface to measure against");
  return degenerate;
}

namespace {

Vec3d vertexOf(const TriangleMesh& mesh, int i) {
  return mesh.vertices[static_cast<std::size_t>(i)].cast<double>();
}

void sampleVertices(const TriangleMesh& mesh, std::size_t count, std::mt19937_64& rng,
                    SurfaceSamples& out) {
  const std::size_t n = mesh.vertices.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (count != 0 && count < n) {
    // Partial Fisher-Yates: a uniform subset without repetition.
    for (std::size_t i = 0; i < count; ++i) {
      std::uniform_int_distribution<std::size_t> pick(i, n - 1);
      std::swap(order[i], order[pick(rng)]);
    }
    order.resize(count);
    std::sort(order.begin(), order.end());  // memory order: faster queries, stable output
  }
  out.points.reserve(out.points.size() + order.size());
  for (int v : order) {
    out.points.push_back(vertexOf(mesh, v));
    out.vertex.push_back(v);
  }
}

// Points along the unique edges: each edge gets floor(len / step) evenly
// spaced interior points plus one more with the remaining probability, so
// the expected total is `count` and the density is uniform in length.
void sampleEdges(const TriangleMesh& mesh, std::size_t count, std::mt19937_64& rng,
                 SurfaceSamples& out, const Progress& progress) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(mesh.faces.size() * 3 / 2 + 3);
  {
    std::unordered_set<std::uint64_t> seen;
    seen.reserve(mesh.faces.size() * 3);
    for (const Vec3i& f : mesh.faces) {
      for (int k = 0; k < 3; ++k) {
        int a = f[k], b = f[(k + 1) % 3];
        if (a == b) continue;
        if (a > b) std::swap(a, b);
        const std::uint64_t key =
            (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
        if (seen.insert(key).second) edges.emplace_back(a, b);
      }
    }
  }
  double total = 0.0;
  for (const auto& [a, b] : edges)
    total += (vertexOf(mesh, a) - vertexOf(mesh, b)).norm();
  if (total <= 0.0 || count == 0) return;
  const double per_length = static_cast<double>(count) / total;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if ((e & 0xffff) == 0) progress.checkCancelled();
    const Vec3d a = vertexOf(mesh, edges[e].first);
    const Vec3d b = vertexOf(mesh, edges[e].second);
    const double expected = (b - a).norm() * per_length;
    std::size_t k = static_cast<std::size_t>(expected);
    if (unit(rng) < expected - static_cast<double>(k)) ++k;
    for (std::size_t i = 0; i < k; ++i) {
      const double t = (static_cast<double>(i) + 0.5) / static_cast<double>(k);
      out.points.push_back(a + t * (b - a));
      out.vertex.push_back(-1);
    }
  }
}

// A uniform double in [0, 1) that depends only on (stream, index): a
// counter-based generator (SplitMix64's finaliser), so that samples can be
// drawn in parallel and still be the same for the same seed on any number
// of threads.
double hashUnit(std::uint64_t stream, std::uint64_t index) {
  std::uint64_t z = stream + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// Area-uniform points on the faces, stratified: the faces are laid end to
// end by area and cut at `count` evenly spaced positions with one random
// offset (systematic sampling), so each face gets the floor or ceiling of
// its expected share; inside a face the point is uniform (square-root
// parametrisation). Same density as Monte Carlo, less variance, O(F + N),
// and the samples come out face by face, which keeps queries coherent.
// Face f gets the cuts that fall in [start_f, start_f + area_f), which it
// can count alone: the faces are sampled in parallel, each sample from its
// own counter-based random numbers.
void sampleFaces(const TriangleMesh& mesh, std::size_t count, std::mt19937_64& rng,
                 SurfaceSamples& out, const Progress& progress) {
  const std::size_t nf = mesh.faces.size();
  std::vector<double> start(nf + 1, 0.0);  // laid-out area before each face
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nf, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t f = r.begin(); f != r.end(); ++f) {
          const Vec3i& face = mesh.faces[f];
          const Vec3d a = vertexOf(mesh, face[0]);
          start[f + 1] =
              0.5 * (vertexOf(mesh, face[1]) - a).cross(vertexOf(mesh, face[2]) - a).norm();
        }
      });
  std::size_t last = nf;  // the last face with an area: it takes what rounding leaves over
  for (std::size_t f = 0; f < nf; ++f) {
    if (start[f + 1] > 0.0) last = f;
    start[f + 1] += start[f];
  }
  const double total = start[nf];
  if (!(total > 0.0) || count == 0) return;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double step = total / static_cast<double>(count);
  const double first = unit(rng) * step;  // position of cut 0 along the laid-out area
  const std::uint64_t stream = rng();
  // The number of cuts before position x; monotonic in x, so the faces'
  // ranges of cuts tile [0, count).
  auto cutsBefore = [&](double x) -> std::size_t {
    if (x <= first) return 0;
    return std::min(count, static_cast<std::size_t>(std::ceil((x - first) / step)));
  };
  const std::size_t base = out.points.size();
  out.points.resize(base + count);
  out.vertex.resize(base + count, -1);
  std::atomic<bool> stop{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, last + 1, 2048),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      if (stop.load(std::memory_order_relaxed)) return;
                      if (progress.cancelled()) {
                        stop = true;
                        return;
                      }
                      for (std::size_t f = r.begin(); f != r.end(); ++f) {
                        const std::size_t lo = cutsBefore(start[f]);
                        const std::size_t hi = f == last ? count : cutsBefore(start[f + 1]);
                        if (lo >= hi) continue;
                        const Vec3i& face = mesh.faces[f];
                        const Vec3d a = vertexOf(mesh, face[0]), b = vertexOf(mesh, face[1]),
                                    c = vertexOf(mesh, face[2]);
                        for (std::size_t k = lo; k < hi; ++k) {
                          const double sq = std::sqrt(hashUnit(stream, 2 * k));
                          const double t = hashUnit(stream, 2 * k + 1);
                          out.points[base + k] = (1.0 - sq) * a + sq * (1.0 - t) * b + sq * t * c;
                        }
                      }
                    });
  if (stop) throw Cancelled();
}

}  // namespace

SurfaceSamples sampleSurface(const TriangleMesh& mesh, const SamplingParams& params,
                             const Progress& progress) {
  validateMesh(mesh, "sampled mesh");
  std::mt19937_64 rng(params.seed);
  SurfaceSamples out;
  const std::size_t count = params.samples == 0 ? mesh.vertices.size() : params.samples;
  progress.report(0.0, "sampling");
  switch (params.method) {
    case Sampling::Vertex:
      sampleVertices(mesh, params.samples, rng, out);
      break;
    case Sampling::Edge:
      sampleEdges(mesh, count, rng, out, progress);
      break;
    case Sampling::Face:
      sampleFaces(mesh, count, rng, out, progress);
      break;
    case Sampling::Metro:
      sampleVertices(mesh, 0, rng, out);
      sampleEdges(mesh, count / 2, rng, out, progress);
      sampleFaces(mesh, count - count / 2, rng, out, progress);
      break;
  }
  progress.report(1.0, "sampling");
  return out;
}

}  // namespace headscan::compare
