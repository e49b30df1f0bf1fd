// bench_mesh_io [scratch-dir]: wall time (median of 5 runs) of reading the
// real heads, writing and reading a 1M-triangle mesh in each format, and the
// statistics of mesh-info; assimp reads the same files as the peer figure.

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <vector>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"

namespace fs = std::filesystem;
using namespace headscan;

namespace {

double medianMs(const std::function<void()>& fn, int runs = 5) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto a = std::chrono::steady_clock::now();
    fn();
    t.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// A wavy grid of 2 * 708 * 707 = 1,001,112 triangles.
TriangleMesh grid() {
  const int n = 708;
  TriangleMesh m;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x)
      m.vertices.emplace_back(static_cast<float>(x) * 1e-3f, static_cast<float>(y) * 1e-3f,
                              0.01f * std::sin(0.05f * static_cast<float>(x * y)));
  for (int y = 0; y < n - 1; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x;
      m.faces.emplace_back(a, a + 1, a + n + 2);
      m.faces.emplace_back(a, a + n + 2, a + n + 1);
    }
  return m;
}

std::size_t assimpFaces(const fs::path& file) {
  Assimp::Importer imp;
  const aiScene* s =
      imp.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  std::size_t f = 0;
  if (s)
    for (unsigned i = 0; i < s->mNumMeshes; ++i)
      f += s->mMeshes[i]->mNumFaces;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path data = HEADSCAN_BENCH_DATA_DIR;
  const fs::path scratch =
      argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "headscan-bench-mesh-io";
  fs::create_directories(scratch);
  std::printf("%-44s %10s %10s %12s %12s\n", "case", "ms", "faces", "assimp ms", "assimp faces");
  for (const char* head :
       {"igea.ply", "mannequin.ply", "nefertiti-nefertitihack-lowres.obj", "max-planck.obj"}) {
    const fs::path f = data / "heads" / head;
    if (!fs::exists(f)) continue;
    std::size_t faces = 0, peerFaces = 0;
    const double ours = medianMs([&] { faces = readMesh(f).faces.size(); });
    const double peer = medianMs([&] { peerFaces = assimpFaces(f); });
    std::printf("%-44s %10.1f %10zu %12.1f %12zu\n", (std::string("read ") + head).c_str(), ours,
                faces, peer, peerFaces);
  }
  const TriangleMesh big = grid();
  std::printf("1M-triangle grid: %zu vertices, %zu faces\n", big.vertices.size(), big.faces.size());
  for (const char* ext : {"ply", "stl", "obj", "off"}) {
    const fs::path f = scratch / (std::string("grid.") + ext);
    const double w = medianMs([&] { writeMesh(f, big); });
    std::size_t faces = 0;
    const double r = medianMs([&] { faces = readMesh(f).faces.size(); });
    std::printf(
        "%-44s %10.1f\n",
        (std::string("write 1M ") + ext + " (" + std::to_string(fs::file_size(f) >> 20) + " MiB)")
            .c_str(),
        w);
    std::printf("%-44s %10.1f %10zu\n", (std::string("read 1M ") + ext).c_str(), r, faces);
  }
  MeshWriteOptions ascii;
  ascii.binary = false;
  const fs::path a = scratch / "grid_ascii.ply";
  std::printf("%-44s %10.1f\n", "write 1M ply ascii", medianMs([&] { writeMesh(a, big, ascii); }));
  std::printf("%-44s %10.1f\n", "read 1M ply ascii", medianMs([&] { readMesh(a); }));
  std::printf("%-44s %10.1f\n", "mesh stats 1M", medianMs([&] { computeMeshStats(big); }));
  for (const char* ext : {"ply", "stl", "obj", "off"})
    fs::remove(scratch / (std::string("grid.") + ext));
  fs::remove(a);
  return 0;
}
