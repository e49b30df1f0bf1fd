// libFuzzer harness: the PCD reader. PCL's PCDReader reads only from a path,
// so each input is written to a file in /dev/shm and read as readPointCloud
// reads it: our header check first, then PCL, then the field conversion.
// PCL itself is not instrumented: ASan sees its heap use (allocations,
// memcpy) but not every read it makes, so our own checks must stop bad
// headers before PCL sees them.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace headscan;
  if (size == 0) return 0;  // readFileBytes refuses empty files before readPcd
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  static const std::filesystem::path file = fuzz::scratchDir() / "fuzz.pcd";
  fuzz::writeFile(file, bytes);
  try {
    MeshReadReport report;
    fuzz::requireValidCloud(io_detail::readPcd(file, bytes, &report));
  } catch (const InputError&) {
  }
  return 0;
}
