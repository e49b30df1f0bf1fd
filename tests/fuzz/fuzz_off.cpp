// libFuzzer harness: the OFF reader on bytes in memory (the same function
// readMesh calls once the file is read).

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return headscan::fuzz::fuzzMeshReader(data, size, "fuzz.off", headscan::io_detail::readOff);
}
