// What later stages write back into a session: estimated poses, per-frame
// tracking status, and each stage's parameters in the manifest. Each file
// is replaced whole and atomically, so a reader sees the old or the new one.

#include <cmath>

#include "engine/core/error.h"
#include "engine/session/session_internal.h"

namespace headscan {

namespace {

std::filesystem::path estimatedDir(const std::filesystem::path& sessionDir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(sessionDir, ec))
    throw InputError(sessionDir, "is not a directory, expected a session directory");
  const auto dir = sessionDir / "estimated";
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw InputError(dir, "is a file, expected a directory");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create: " + ec.message());
  return dir;
}

}  // namespace

void writeEstimatedPoses(const std::filesystem::path& sessionDir,
                         const std::map<int, Pose>& poses) {
  const auto dir = estimatedDir(sessionDir);
  std::string text = "# frame tx ty tz qx qy qz qw (T_world_camera, metres)\n";
  for (const auto& [frame, pose] : poses) {
    if (frame < 0)
      throw InputError(dir / "poses.txt", "frame index " + std::to_string(frame) + " is negative");
    if (!pose.matrix().allFinite())
      throw InputError(dir / "poses.txt",
                       "pose of frame " + std::to_string(frame) + " is not finite");
    text += std::to_string(frame) + " " + session_detail::formatPoseTum(pose) + "\n";
  }
  writeFileAtomically(dir / "poses.txt", text);
}

void writeTrackingRecords(const std::filesystem::path& sessionDir,
                          const std::vector<TrackingRecord>& records) {
  const auto dir = estimatedDir(sessionDir);
  std::string text = "frame,state,icp_residual_m,inlier_ratio,reason\n";
  for (const TrackingRecord& r : records) {
    if (r.frame < 0)
      throw InputError(dir / "tracking.csv",
                       "frame index " + std::to_string(r.frame) + " is negative");
    if (!std::isfinite(r.icp_residual_m) || !std::isfinite(r.inlier_ratio))
      throw InputError(dir / "tracking.csv",
                       "record of frame " + std::to_string(r.frame) + " has a non-finite value");
    // One record per line: a newline in the reason would split it.
    std::string reason = r.reason;
    for (char& c : reason) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    text += std::to_string(r.frame) + "," + toString(r.state) + "," +
            session_detail::formatDouble(r.icp_residual_m) + "," +
            session_detail::formatDouble(r.inlier_ratio) + "," + reason + "\n";
  }
  writeFileAtomically(dir / "tracking.csv", text);
}

void writeStageRecord(const std::filesystem::path& sessionDir, const std::string& stage,
                      const nlohmann::json& record) {
  const auto file = sessionDir / "manifest.json";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(sessionDir,
                     "has no manifest.json; stage records are kept only in headscan "
                     "sessions");
  if (stage.empty()) throw InputError(file, "stage name is empty");
  SessionManifest m = session_detail::readManifestFile(file);
  m.stages[stage] = record;
  session_detail::writeManifestFile(file, m);
}

}  // namespace headscan
