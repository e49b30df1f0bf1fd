#pragma once
// Helpers shared by the libFuzzer harnesses of tests/fuzz (built only with
// HEADSCAN_BUILD_FUZZERS=ON under clang; run by bench/fuzz/run_fuzzers.sh).
//
// The contract every harness checks: a reader given any bytes either returns
// a value that satisfies the reader's documented guarantees or throws
// InputError. Any other exception escapes the harness, and libFuzzer reports
// the resulting abort as a crash; ASan and UBSan report memory errors, leaks
// and undefined behaviour; libFuzzer's -timeout reports hangs.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/camera.h"
#include "engine/core/error.h"
#include "engine/core/mesh.h"
#include "engine/io/mesh_io.h"

namespace headscan::fuzz {

/// Aborts with a message when a reader broke its own guarantee; libFuzzer
/// records the input that did it.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: guarantee broken: %s\n", what);
    std::abort();
  }
}

/// What readMesh promises for a mesh it returns (mesh_io.h): faces, finite
/// vertices, indices in range, attributes empty or one per vertex.
inline void requireValidMesh(const TriangleMesh& m) {
  require(!m.faces.empty(), "a returned mesh has no faces");
  for (const Vec3f& v : m.vertices)
    require(v.allFinite(), "a returned mesh has a non-finite vertex");
  const auto n = static_cast<long long>(m.vertices.size());
  for (const Vec3i& f : m.faces)
    for (int k = 0; k < 3; ++k)
      require(f[k] >= 0 && f[k] < n, "a returned face index is out of range");
  require(m.normals.empty() || m.normals.size() == m.vertices.size(), "normals length");
  require(m.colors.empty() || m.colors.size() == m.vertices.size(), "colours length");
  require(m.quality.empty() || m.quality.size() == m.vertices.size(), "quality length");
}

/// What readPointCloud promises: at least one point, all finite, attributes
/// empty or one per point.
inline void requireValidCloud(const PointCloud& c) {
  require(!c.points.empty(), "a returned cloud is empty");
  for (const Vec3f& v : c.points)
    require(v.allFinite(), "a returned cloud has a non-finite point");
  require(c.normals.empty() || c.normals.size() == c.points.size(), "cloud normals length");
  require(c.colors.empty() || c.colors.size() == c.points.size(), "cloud colours length");
}

/// A pose a reader hands out: finite, with a rotation part that is one.
inline void requireValidPose(const Pose& p) {
  require(p.matrix().allFinite(), "a returned pose is not finite");
  const Eigen::Matrix3d r = p.linear();
  require((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6,
          "a returned pose's rotation is not orthonormal");
  require(r.determinant() > 0, "a returned pose's rotation is a reflection");
}

/// Splits the input at each record-separator byte (0x1e). Harnesses that
/// build several files (a session directory) take one part per file, so a
/// mutation changes one file at a time and a seed is one readable text.
/// One mesh reader of engine/io/formats.h on `data`: any bytes give a valid
/// mesh or an InputError. The readers' precondition is a non-empty file
/// (readFileBytes never hands them an empty one; readMesh says "empty file").
template <typename Reader>
int fuzzMeshReader(const std::uint8_t* data, std::size_t size, const char* name, Reader read) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    MeshReadReport report;
    requireValidMesh(read(name, bytes, &report));
  } catch (const InputError&) {
  }
  return 0;
}

inline std::vector<std::string_view> splitParts(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string_view> parts;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (true) {
    const std::size_t p = all.find('\x1e', start);
    if (p == std::string_view::npos) {
      parts.push_back(all.substr(start));
      return parts;
    }
    parts.push_back(all.substr(start, p - start));
    start = p + 1;
  }
}

/// The directory for the files of readers that only take a path:
/// $HEADSCAN_FUZZ_SCRATCH (run_fuzzers.sh sets one per harness and removes
/// it afterwards), else one of this process in memory-backed /dev/shm, so no
/// input costs disk I/O. libFuzzer runs one input at a time per process, so
/// one directory suffices.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d;
    if (const char* env = std::getenv("HEADSCAN_FUZZ_SCRATCH"); env && *env) {
      d = env;
    } else {
      std::filesystem::path base = "/dev/shm";
      std::error_code ec;
      if (!std::filesystem::is_directory(base, ec)) base = std::filesystem::temp_directory_path();
      d = base / ("headscan-fuzz-" + std::to_string(::getpid()));
    }
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `bytes` to `file`, creating its parent directories.
inline void writeFile(const std::filesystem::path& file, std::string_view bytes) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  require(out.good(), "cannot write a scratch file");
}

/// Removes `file` when present (a missing part means a missing file).
inline void removeFile(const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::remove(file, ec);
}

}  // namespace headscan::fuzz
