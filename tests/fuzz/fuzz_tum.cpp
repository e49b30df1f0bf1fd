// libFuzzer harness: Session::open on a TUM RGB-D sequence directory whose
// lists come from the input (parts split at 0x1e, see fuzz_support.h):
//   0 depth.txt ("timestamp filename")  1 groundtruth.txt ("t tx ty tz qx qy qz qw")
// A missing part is a missing file. depth/1.png and depth/2.png are valid
// 640 x 480 (fr3) depth PNGs written once, so a listed frame can be present;
// any other listed name is a missing frame, which the reader must report.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/core/error.h"
#include "engine/io/png16.h"
#include "engine/session/session.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const std::filesystem::path& sequenceDir() {
  static const std::filesystem::path dir = [] {
    const auto d = headscan::fuzz::scratchDir() / "rgbd_dataset_freiburg3_fuzz";
    std::filesystem::create_directories(d / "depth");
    headscan::Gray16Image img;
    img.width = 640;
    img.height = 480;
    img.pixels.assign(640 * 480, 0);
    for (std::size_t i = 0; i < img.pixels.size(); i += 7)
      img.pixels[i] = static_cast<std::uint16_t>(5000 + i % 3000);
    headscan::writePng16(d / "depth" / "1.png", img, false);
    headscan::writePng16(d / "depth" / "2.png", img, false);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace headscan;
  const auto& dir = sequenceDir();
  const auto parts = fuzz::splitParts(data, size);
  const char* files[] = {"depth.txt", "groundtruth.txt"};
  for (std::size_t i = 0; i < 2; ++i) {
    if (i < parts.size())
      fuzz::writeFile(dir / files[i], parts[i]);
    else
      fuzz::removeFile(dir / files[i]);
  }
  try {
    const Session s = Session::open(dir);
    fuzz::require(s.isTum(), "a directory with depth.txt and no manifest was not read as TUM");
    // Each listed frame is one line of depth.txt: present, missing or skipped.
    const std::size_t lines =
        parts.empty() ? 0 : 1 + std::count(parts[0].begin(), parts[0].end(), '\n');
    fuzz::require(
        static_cast<std::size_t>(s.frameCount()) + s.missingListedFrames().size() <= lines,
        "more frames than depth.txt has lines");
    for (int i = 0; i < s.frameCount(); ++i) {
      const FrameRecord& f = s.frame(i);
      fuzz::require(std::isfinite(f.t) && f.index == i, "a TUM frame record is out of range");
      if (const auto p = s.groundTruthPose(i)) fuzz::requireValidPose(*p);
    }
    for (const std::string& missing : s.missingListedFrames())
      fuzz::require(!missing.empty(), "an empty name is reported as a missing frame");
    fuzz::require(s.missingListedFrames().empty() || !s.warnings().empty(),
                  "missing listed frames were not reported in a warning");
  } catch (const InputError&) {
  }
  return 0;
}
