// libFuzzer harness: the session manifest as Session::open reads it
// (readManifestFile: the file's bytes, JSON parsing, SessionManifest::fromJson).
// A manifest that is accepted must write back (toJson) to JSON that reads
// back to the same manifest: the writer and the reader agree on every field.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/session/session.h"
#include "engine/session/session_internal.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace headscan;
  static const std::filesystem::path file = fuzz::scratchDir() / "manifest.json";
  fuzz::writeFile(file, {reinterpret_cast<const char*>(data), size});
  SessionManifest m;
  try {
    m = session_detail::readManifestFile(file);
  } catch (const InputError&) {
    return 0;
  }
  const nlohmann::json written = m.toJson();
  // dump() then parse(): the text the writer puts on disk, not just the tree.
  const SessionManifest back =
      SessionManifest::fromJson(nlohmann::json::parse(written.dump(2)), "fuzz/roundtrip");
  fuzz::require(back.toJson() == written, "manifest changed on a write-read round trip");
  return 0;
}
