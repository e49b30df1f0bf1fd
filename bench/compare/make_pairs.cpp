// make_pairs: writes the derived meshes the MeshLab side-by-side bench
// compares (nothing derived is committed): a noisy and a decimated copy of a
// mesh, two concentric spheres, a smoothed and a noisy copy of a mesh.
//
//   make_pairs noisy IN OUT SIGMA [SEED]   Gaussian noise along the normals (SIGMA in IN's units)
//   make_pairs decimate IN OUT CELL        vertex clustering on a grid of CELL (IN's units)
//   make_pairs smooth IN OUT ITERATIONS    Laplacian smoothing, lambda 0.5
//   make_pairs sphere OUT RADIUS LEVEL     icosphere (engine/meshing/primitives.h)
//   make_pairs convert IN OUT              rewrite in another format (MeshLab wants PLY)

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <unordered_map>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/meshing/primitives.h"

namespace {

using namespace headscan;

void addNoise(TriangleMesh& mesh, double sigma, unsigned seed) {
  mesh.computeVertexNormals();
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    mesh.vertices[i] += (mesh.normals[i].cast<double>() * noise(rng)).cast<float>();
  mesh.normals.clear();
}

// Rossignac and Borrel's vertex clustering: one vertex (the mean) per occupied
// grid cell, faces that collapse are dropped.
TriangleMesh decimate(const TriangleMesh& mesh, double cell) {
  const AxisBox box = mesh.bounds();
  std::unordered_map<std::uint64_t, int> cells;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Vec3d> sum;
  std::vector<int> count;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3d q = (mesh.vertices[i].cast<double>() - box.min) / cell;
    const auto key = (static_cast<std::uint64_t>(q.x()) << 42) |
                     (static_cast<std::uint64_t>(q.y()) << 21) | static_cast<std::uint64_t>(q.z());
    auto [it, fresh] = cells.emplace(key, static_cast<int>(sum.size()));
    if (fresh) {
      sum.push_back(Vec3d::Zero());
      count.push_back(0);
    }
    remap[i] = it->second;
    sum[it->second] += mesh.vertices[i].cast<double>();
    count[it->second]++;
  }
  TriangleMesh out;
  for (std::size_t c = 0; c < sum.size(); ++c)
    out.vertices.push_back((sum[c] / count[c]).cast<float>());
  for (const Vec3i& f : mesh.faces) {
    const Vec3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] != g[1] && g[1] != g[2] && g[2] != g[0]) out.faces.push_back(g);
  }
  return out;
}

void smooth(TriangleMesh& mesh, int iterations) {
  std::vector<std::vector<int>> neighbours(mesh.vertices.size());
  for (const Vec3i& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      neighbours[f[k]].push_back(f[(k + 1) % 3]);
      neighbours[f[k]].push_back(f[(k + 2) % 3]);
    }
  for (int it = 0; it < iterations; ++it) {
    std::vector<Vec3f> next = mesh.vertices;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      if (neighbours[i].empty()) continue;
      Vec3f mean = Vec3f::Zero();
      for (int n : neighbours[i])
        mean += mesh.vertices[n];
      mean /= static_cast<float>(neighbours[i].size());
      next[i] = mesh.vertices[i] + 0.5f * (mean - mesh.vertices[i]);
    }
    mesh.vertices = std::move(next);
  }
}

int usage() {
  std::cerr << "usage: make_pairs noisy IN OUT SIGMA [SEED] | decimate IN OUT CELL | smooth IN OUT "
               "ITERATIONS |"
               " sphere OUT RADIUS LEVEL | convert IN OUT\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string verb = argv[1];
  try {
    if (verb == "sphere" && argc == 5) {
      writeMesh(argv[2], icosphere(std::atoi(argv[4]), std::atof(argv[3])));
      return 0;
    }
    if (argc < 4) return usage();
    TriangleMesh mesh = readMesh(argv[2]);
    mesh.colors.clear();
    mesh.quality.clear();
    if (verb == "noisy" && argc >= 5) {
      addNoise(mesh, std::atof(argv[4]), argc > 5 ? static_cast<unsigned>(std::atoi(argv[5])) : 1u);
    } else if (verb == "decimate" && argc == 5) {
      mesh = decimate(mesh, std::atof(argv[4]));
    } else if (verb == "smooth" && argc == 5) {
      smooth(mesh, std::atoi(argv[4]));
    } else if (verb != "convert") {
      return usage();
    }
    mesh.normals.clear();
    writeMesh(argv[3], mesh);
    std::cerr << argv[3] << ": " << mesh.vertices.size() << " vertices, " << mesh.faces.size()
              << " faces\n";
  } catch (const std::exception& e) {
    std::cerr << "make_pairs: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
