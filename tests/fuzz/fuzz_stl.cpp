// libFuzzer harness: the STL reader on bytes in memory (the same function
// readMesh calls once the file is read).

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
  try {
    MeshReadReport report;
    fuzz::requireValidMesh(io_detail::readStl("fuzz.stl", bytes, &report));
  } catch (const InputError&) {
  }
  return 0;
}
