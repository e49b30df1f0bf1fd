#include "engine/compare/sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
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

// Area-uniform points on the faces, stratified: the faces are laid end to
// end by area and cut at `count` evenly spaced positions with one random
// offset (systematic sampling), so each face gets the floor or ceiling of
// its expected share; inside a face the point is uniform (square-root
// parametrisation). Same density as Monte Carlo, less variance, O(F + N),
// and the samples come out face by face, which keeps queries coherent.
void sampleFaces(const TriangleMesh& mesh, std::size_t count, std::mt19937_64& rng,
                 SurfaceSamples& out, const Progress& progress) {
  std::vector<double> area(mesh.faces.size());
  double total = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Vec3i& face = mesh.faces[f];
    const Vec3d a = vertexOf(mesh, face[0]);
    area[f] = 0.5 * (vertexOf(mesh, face[1]) - a).cross(vertexOf(mesh, face[2]) - a).norm();
    total += area[f];
  }
  if (total <= 0.0 || count == 0) return;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double step = total / static_cast<double>(count);
  double next = unit(rng) * step;  // position of the next cut along the laid-out area
  double start = 0.0;
  std::size_t made = 0;
  out.points.reserve(out.points.size() + count);
  out.vertex.reserve(out.vertex.size() + count);
  for (std::size_t f = 0; f < mesh.faces.size() && made < count; ++f) {
    if ((f & 0xffff) == 0) progress.checkCancelled();
    const double end = start + area[f];
    if (next < end) {
      const Vec3i& face = mesh.faces[f];
      const Vec3d a = vertexOf(mesh, face[0]), b = vertexOf(mesh, face[1]),
                  c = vertexOf(mesh, face[2]);
      while (next < end && made < count) {
        const double s = std::sqrt(unit(rng));
        const double t = unit(rng);
        out.points.push_back((1.0 - s) * a + s * (1.0 - t) * b + s * t * c);
        out.vertex.push_back(-1);
        ++made;
        next += step;
      }
    }
    start = end;
  }
  // Rounding can leave the last cut just past the end: give it to the largest face.
  if (made < count) {
    const auto f =
        static_cast<std::size_t>(std::max_element(area.begin(), area.end()) - area.begin());
    const Vec3i& face = mesh.faces[f];
    while (made < count) {
      const double s = std::sqrt(unit(rng));
      const double t = unit(rng);
      out.points.push_back((1.0 - s) * vertexOf(mesh, face[0]) +
                           s * (1.0 - t) * vertexOf(mesh, face[1]) +
                           s * t * vertexOf(mesh, face[2]));
      out.vertex.push_back(-1);
      ++made;
    }
  }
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
