// Prints how long marching cubes takes on a 256^3 sphere grid (the size the
// reconstruction meshes a TSDF at) and how long the default bust takes.
// Run: build/bench/meshing/bench_meshing

#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include "engine/meshing/marching_cubes.h"
#ifdef HEADSCAN_BENCH_SUBJECT
#include "engine/subject/procedural_bust.h"
#endif

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// CPU time of the process (all threads): the figure that stays meaningful
/// when other jobs share the machine's cores.
double cpuSeconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

int main() {
  using namespace headscan;
  const int n = 256;
  std::vector<float> values(static_cast<std::size_t>(n) * n * n);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const Eigen::Vector3d p = Eigen::Vector3d(x, y, z) - Eigen::Vector3d::Constant(127.3);
        values[static_cast<std::size_t>(x + n * (y + n * z))] =
            static_cast<float>(p.norm() - 100.0);
      }
  ScalarGridView grid;
  grid.dims = Eigen::Vector3i::Constant(n);
  grid.voxel = 1.0;
  grid.values = values.data();
  for (bool normals : {false, true}) {
    double best = 1e9, bestCpu = 1e9;
    std::size_t faces = 0;
    for (int run = 0; run < 3; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpuSeconds();
      const TriangleMesh mesh = marchingCubes(grid, {0.0f, normals});
      best = std::min(best, seconds(t0));
      bestCpu = std::min(bestCpu, cpuSeconds() - c0);
      faces = mesh.faces.size();
    }
    std::printf(
        "marching cubes 256^3 sphere r=100 voxels, normals %s: wall %.3f s, cpu %.3f s (best of "
        "3), %zu faces\n",
        normals ? "on" : "off", best, bestCpu, faces);
  }
#ifdef HEADSCAN_BENCH_SUBJECT
  for (double voxel : {0.0015, 0.001}) {
    BustParams params;
    params.voxel_m = voxel;
    double best = 1e9, bestCpu = 1e9;
    std::size_t faces = 0;
    for (int run = 0; run < 3; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpuSeconds();
      const TriangleMesh mesh = makeProceduralBust(params);
      best = std::min(best, seconds(t0));
      bestCpu = std::min(bestCpu, cpuSeconds() - c0);
      faces = mesh.faces.size();
    }
    std::printf("procedural bust, voxel %.4f m: wall %.3f s, cpu %.3f s (best of 3), %zu faces\n",
                voxel, best, bestCpu, faces);
  }
#endif
  return 0;
}
