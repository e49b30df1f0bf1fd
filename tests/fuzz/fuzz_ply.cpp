// libFuzzer harness: the PLY reader (ASCII, binary of both byte orders,
// lists, tristrips) on bytes in memory, as a mesh, as a point cloud and
// through the header-only point-cloud test that isPointCloudFile uses.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace headscan;
  // The readers' precondition (formats.h): readFileBytes never hands them an
  // empty file; readMesh says "empty file" itself.
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path file = "fuzz.ply";
  try {
    MeshReadReport report;
    const TriangleMesh m = io_detail::readPly(file, bytes, &report);
    fuzz::requireValidMesh(m);
  } catch (const InputError&) {
  }
  try {
    fuzz::requireValidCloud(io_detail::readPlyPointCloud(file, bytes, nullptr));
  } catch (const InputError&) {
  }
  try {
    (void)io_detail::plyIsPointCloud(file, bytes.substr(0, 64 * 1024));
  } catch (const InputError&) {
  }
  return 0;
}
