// libFuzzer harness: Session::open on a headscan session directory whose
// files come from the input, one part per file (parts split at 0x1e, see
// fuzz_support.h; a missing part is a missing file):
//   0 manifest.json  1 frames.csv  2 imu.csv  3 odometry.csv
//   4 groundtruth/poses.txt  5 estimated/poses.txt  6 estimated/tracking.csv
//   7 depth/000001.png (raw bytes: the PNG check and libpng decoding)
// depth/000000.png is a valid 4 x 3 depth PNG written once, so a frames.csv
// line can name a whole frame. Every frame the session lists is then loaded
// (loadDepth), and what the reader returns is checked against its promises.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/core/error.h"
#include "engine/io/png16.h"
#include "engine/session/session.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const std::array<const char*, 8> kFiles = {"manifest.json",
                                           "frames.csv",
                                           "imu.csv",
                                           "odometry.csv",
                                           "groundtruth/poses.txt",
                                           "estimated/poses.txt",
                                           "estimated/tracking.csv",
                                           "depth/000001.png"};

const std::filesystem::path& sessionDir() {
  static const std::filesystem::path dir = [] {
    const auto d = headscan::fuzz::scratchDir() / "session";
    std::filesystem::create_directories(d / "depth");
    headscan::Gray16Image img;
    img.width = 4;
    img.height = 3;
    img.pixels = {0, 500, 1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500, 5000, 65535};
    headscan::writePng16(d / "depth" / "000000.png", img, false);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace headscan;
  const auto& dir = sessionDir();
  const auto parts = fuzz::splitParts(data, size);
  for (std::size_t i = 0; i < kFiles.size(); ++i) {
    if (i < parts.size())
      fuzz::writeFile(dir / kFiles[i], parts[i]);
    else
      fuzz::removeFile(dir / kFiles[i]);
  }
  try {
    const Session s = Session::open(dir);
    const SessionManifest& m = s.manifest();
    fuzz::require(m.intrinsics.validate().empty(), "accepted manifest has invalid intrinsics");
    for (int i = 0; i < s.frameCount(); ++i) {
      const FrameRecord& f = s.frame(i);
      fuzz::require(std::isfinite(f.t) && f.index >= 0, "a frame record is out of range");
      fuzz::require(
          !f.file.empty() && f.file.front() != '/' && f.file.find("..") == std::string::npos,
          "a frame file is outside the session");
      if (const auto p = s.groundTruthPose(i)) fuzz::requireValidPose(*p);
      if (const auto p = s.estimatedPose(i)) fuzz::requireValidPose(*p);
      try {
        const DepthImage d = s.loadDepth(i);
        fuzz::require(d.data.size() == static_cast<std::size_t>(m.intrinsics.width) *
                                           static_cast<std::size_t>(m.intrinsics.height),
                      "a loaded depth image has the wrong size");
      } catch (const InputError&) {
      }
    }
    for (std::size_t i = 1; i < s.imu().size(); ++i)
      fuzz::require(s.imu()[i - 1].t <= s.imu()[i].t, "IMU samples are not in time order");
    for (std::size_t i = 1; i < s.odometry().size(); ++i)
      fuzz::require(s.odometry()[i - 1].t <= s.odometry()[i].t,
                    "odometry samples are not in time order");
    for (const auto& [index, pose] : s.groundTruthPoses())
      fuzz::requireValidPose(pose);
    for (const auto& [index, pose] : s.estimatedPoses())
      fuzz::requireValidPose(pose);
    for (const TrackingRecord& r : s.tracking())
      fuzz::require(
          r.frame >= 0 && std::isfinite(r.icp_residual_m) && std::isfinite(r.inlier_ratio),
          "a tracking record is out of range");
  } catch (const InputError&) {
  }
  return 0;
}
