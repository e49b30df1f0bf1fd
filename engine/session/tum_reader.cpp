// A TUM RGB-D sequence directory presented as a session (Sturm et al., "A
// Benchmark for the Evaluation of RGB-D SLAM Systems", IROS 2012; file
// formats: https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats).
//
// depth.txt lists "timestamp filename" per frame; only frames whose PNG is
// present become session frames, the others are reported. groundtruth.txt
// holds "timestamp tx ty tz qx qy qz qw" (camera to world, metres); each
// frame gets the ground-truth pose nearest in time when it is within
// kTumMaxTimeDifferenceS, as the benchmark's associate.py does.

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/session/session_internal.h"

namespace headscan {

using namespace session_detail;

namespace {

struct TimedPose {
  double t;
  Pose pose;
};

std::vector<TimedPose> readTumTrajectory(const std::filesystem::path& file,
                                         std::vector<std::string>& warnings) {
  std::vector<TimedPose> poses;
  const std::string content = readWholeFile(file);
  WarningCollector warn(warnings, file.string());
  for (const TextLine& line : splitLines(content)) {
    if (line.text.empty() || line.text.front() == '#') continue;
    const auto fields = splitBlanks(line.text);
    if (fields.empty()) continue;
    TimedPose p{0, Pose::Identity()};
    std::string why;
    if (!parseDouble(fields[0], p.t)) {
      warn.add(line.number, "timestamp '" + std::string(fields[0]) + "' is not a number, skipped");
      continue;
    }
    if (!parsePoseTum(fields, 1, p.pose, why)) {
      // A cut-off last line of a file being copied is the usual cause.
      warn.add(line.number, why + ", skipped");
      continue;
    }
    poses.push_back(p);
  }
  std::stable_sort(poses.begin(), poses.end(),
                   [](const TimedPose& a, const TimedPose& b) { return a.t < b.t; });
  return poses;
}

/// Index of the pose nearest in time to `t`, or -1 when none is within maxDiff.
long nearestPose(const std::vector<TimedPose>& poses, double t, double maxDiff) {
  if (poses.empty()) return -1;
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const TimedPose& p, double time) { return p.t < time; });
  long best = -1;
  double bestDiff = maxDiff;
  for (auto c : {it, it == poses.begin() ? it : std::prev(it)}) {
    if (c == poses.end()) continue;
    const double d = std::abs(c->t - t);
    if (d <= bestDiff) {
      bestDiff = d;
      best = static_cast<long>(c - poses.begin());
    }
  }
  return best;
}

}  // namespace

Session SessionReaderAccess::openTum(const std::filesystem::path& dir) {
  Session s;
  s.dir_ = dir;
  s.tum_ = true;
  auto& warnings = s.warnings_;
  SessionManifest& m = s.manifest_;
  m.device = "tum-rgbd";
  m.intrinsics = CameraIntrinsics::tumFreiburg3();
  m.depth_units_per_metre = kTumDepthUnitsPerMetre;
  m.frame_rate_hz = 30.0;
  m.complete = true;  // a published sequence, not a recording in progress
  m.scene = {{"source", "TUM RGB-D"}, {"sequence", dir.filename().string()}};

  const std::string name = dir.filename().string();
  if (name.find("freiburg1") != std::string::npos || name.find("freiburg2") != std::string::npos ||
      name.find("fr1") != std::string::npos || name.find("fr2") != std::string::npos) {
    warnings.push_back(dir.string() +
                       ": looks like a freiburg1/2 sequence; the freiburg3 "
                       "intrinsics are assumed, which differ");
  }

  const auto depthList = dir / "depth.txt";
  const std::string content = readWholeFile(depthList);
  int listed = 0;
  {
    WarningCollector warn(warnings, depthList.string(), 10);
    for (const TextLine& line : splitLines(content)) {
      if (line.text.empty() || line.text.front() == '#') continue;
      const auto fields = splitBlanks(line.text);
      if (fields.empty()) continue;
      double t = 0;
      if (fields.size() != 2 || !parseDouble(fields[0], t)) {
        warn.add(line.number, "expected 'timestamp filename', skipped");
        continue;
      }
      ++listed;
      const std::string file(fields[1]);
      if (!isSafeRelativePath(file)) {
        warn.add(line.number, "file '" + file + "' is not a path inside the sequence, skipped");
        continue;
      }
      std::error_code ec;
      if (!std::filesystem::exists(dir / file, ec)) {
        s.missingListed_.push_back(file);
        continue;
      }
      if (const std::string why = checkPngFile(dir / file, m.intrinsics.width, m.intrinsics.height);
          !why.empty()) {
        warn.add(line.number, file + " " + why + ", skipped");
        continue;
      }
      const int index = static_cast<int>(s.frames_.size());
      s.frames_.push_back({index, t, file});
    }
  }
  if (!s.missingListed_.empty()) {
    warnings.push_back(depthList.string() + ": " + std::to_string(s.missingListed_.size()) +
                       " of " + std::to_string(listed) + " listed frames are not present (first " +
                       s.missingListed_.front() + ", last " + s.missingListed_.back() +
                       "); the session has the " + std::to_string(s.frames_.size()) + " that are");
  }

  const auto gtFile = dir / "groundtruth.txt";
  std::error_code ec;
  if (std::filesystem::exists(gtFile, ec)) {
    const auto trajectory = readTumTrajectory(gtFile, warnings);
    int unmatched = 0;
    for (const FrameRecord& f : s.frames_) {
      const long k = nearestPose(trajectory, f.t, kTumMaxTimeDifferenceS);
      if (k < 0) {
        ++unmatched;
        continue;
      }
      s.groundTruth_.emplace(f.index, trajectory[static_cast<std::size_t>(k)].pose);
    }
    if (unmatched > 0) {
      warnings.push_back(gtFile.string() + ": " + std::to_string(unmatched) + " of " +
                         std::to_string(s.frames_.size()) +
                         " frames have no ground-truth pose within " +
                         formatDouble(kTumMaxTimeDifferenceS) + " s");
    }
  }
  return s;
}

}  // namespace headscan
