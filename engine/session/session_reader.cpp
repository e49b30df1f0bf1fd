// Session::open for headscan's own format (docs/session-format.md, "Reading").
// What a killed writer leaves (a cut-off last line, a missing or cut-off
// frame file) becomes a warning and is skipped; what a writer never makes
// (a newer format version, malformed JSON, a wrong-typed field, a file
// where a directory belongs) is an InputError naming the file and field.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "engine/core/error.h"
#include "engine/io/png16.h"
#include "engine/session/session_internal.h"

namespace headscan {

using namespace session_detail;

namespace {

bool pathExists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(std::filesystem::symlink_status(p, ec)) ||
         std::filesystem::exists(std::filesystem::status(p, ec));
}

/// Reads a CSV file of ours: its first line must be `header`; returns the
/// data lines. A missing file gives no lines and a warning.
std::vector<TextLine> readCsv(const std::filesystem::path& file, const std::string& header,
                              const std::string& content, std::vector<std::string>& warnings) {
  std::vector<TextLine> lines = splitLines(content);
  if (lines.empty()) {
    warnings.push_back(file.string() + ": is empty (no header line); read as no records");
    return {};
  }
  if (lines.front().text != header) {
    if (!lines.front().terminated && std::string_view(header).starts_with(lines.front().text)) {
      warnings.push_back(file.string() + ": header line is cut off; read as no records");
      return {};
    }
    throw InputError(file, "first line must be '" + header + "', found '" +
                               std::string(lines.front().text.substr(0, 80)) + "'");
  }
  lines.erase(lines.begin());
  return lines;
}

template <typename Sample>
void sortByTime(std::vector<Sample>& samples, const std::filesystem::path& file,
                std::vector<std::string>& warnings) {
  const auto earlier = [](const Sample& a, const Sample& b) { return a.t < b.t; };
  if (!std::is_sorted(samples.begin(), samples.end(), earlier)) {
    warnings.push_back(file.string() + ": timestamps are not in order; samples sorted by time");
    std::stable_sort(samples.begin(), samples.end(), earlier);
  }
}

/// The optional file or the whole CSV content; a missing file gives nullopt
/// and a warning when `warnIfMissing`.
std::optional<std::string> readOptional(const std::filesystem::path& file, bool warnIfMissing,
                                        std::vector<std::string>& warnings) {
  if (!pathExists(file)) {
    if (warnIfMissing) warnings.push_back(file.string() + ": missing; read as no records");
    return std::nullopt;
  }
  return readWholeFile(file);
}

std::optional<TrackingState> trackingStateFromString(std::string_view s) {
  if (s == "good") return TrackingState::Good;
  if (s == "lost") return TrackingState::Lost;
  if (s == "recovered") return TrackingState::Recovered;
  if (s == "rejected") return TrackingState::Rejected;
  return std::nullopt;
}

}  // namespace

Session Session::open(const std::filesystem::path& dir) {
  std::error_code ec;
  const auto status = std::filesystem::status(dir, ec);
  if (!std::filesystem::exists(status)) throw InputError(dir, "does not exist");
  if (!std::filesystem::is_directory(status))
    throw InputError(dir, "is a file, expected a session directory");
  if (::access(dir.c_str(), R_OK | X_OK) != 0)
    throw InputError(dir, "cannot be read (permissions?)");
  Session s;
  if (pathExists(dir / "manifest.json")) {
    s = SessionReaderAccess::openHeadscan(dir);
  } else if (pathExists(dir / "depth.txt")) {
    s = SessionReaderAccess::openTum(dir);
  } else if (pathExists(dir / "frames.csv")) {
    // The writer creates the CSV files first and the manifest last, so no
    // frame can have been recorded here.
    throw InputError(dir,
                     "has frames.csv but no manifest.json: its writer stopped while creating "
                     "the session, before recording anything");
  } else {
    throw InputError(dir,
                     "is not a session: it has neither manifest.json (headscan session) nor "
                     "depth.txt (TUM RGB-D sequence)");
  }
  SessionReaderAccess::readOptionalEstimates(s);
  return s;
}

Session SessionReaderAccess::openHeadscan(const std::filesystem::path& dir) {
  Session s;
  s.dir_ = dir;
  s.manifest_ = readManifestFile(dir / "manifest.json");
  const CameraIntrinsics& in = s.manifest_.intrinsics;
  auto& warnings = s.warnings_;

  const auto depthDir = dir / "depth";
  std::error_code ec;
  if (pathExists(depthDir) && !std::filesystem::is_directory(depthDir, ec))
    throw InputError(depthDir, "is a file, expected the directory of depth PNGs");

  // frames.csv: index,timestamp_s,file
  const auto framesFile = dir / "frames.csv";
  if (auto content = readOptional(framesFile, true, warnings)) {
    const auto lines = readCsv(framesFile, "index,timestamp_s,file", *content, warnings);
    WarningCollector warn(warnings, framesFile.string(), 10);
    std::set<int> seen;
    for (const TextLine& line : lines) {
      if (line.text.empty()) continue;
      if (!line.terminated) {
        warn.add(line.number, "last line is cut off (the writer stopped mid-line), skipped");
        continue;
      }
      const auto f = splitFields(line.text, ',');
      std::int64_t index = -1;
      double t = 0;
      if (f.size() != 3) {
        warn.add(line.number, "expected 3 fields (index,timestamp_s,file), found " +
                                  std::to_string(f.size()) + ", skipped");
        continue;
      }
      if (!parseInt64(f[0], index) || index < 0 || index > 100'000'000) {
        warn.add(line.number, "index '" + std::string(f[0]) + "' is not a frame index, skipped");
        continue;
      }
      if (!parseDouble(f[1], t)) {
        warn.add(line.number,
                 "timestamp '" + std::string(f[1]) + "' is not a finite number, skipped");
        continue;
      }
      if (!isSafeRelativePath(f[2])) {
        warn.add(line.number,
                 "file '" + std::string(f[2]) + "' is not a path inside the session, skipped");
        continue;
      }
      if (!seen.insert(static_cast<int>(index)).second) {
        warn.add(line.number, "frame " + std::to_string(index) + " listed twice, kept the first");
        continue;
      }
      const std::string file(f[2]);
      if (const std::string why = checkPngFile(dir / file, in.width, in.height); !why.empty()) {
        warn.add(line.number,
                 "frame " + std::to_string(index) + " (" + file + ") " + why + ", skipped");
        continue;
      }
      s.frames_.push_back({static_cast<int>(index), t, file});
    }
  }

  // imu.csv: t,gx,gy,gz,ax,ay,az,mx,my,mz
  const auto imuFile = dir / "imu.csv";
  if (auto content = readOptional(imuFile, true, warnings)) {
    const auto lines = readCsv(imuFile, "t,gx,gy,gz,ax,ay,az,mx,my,mz", *content, warnings);
    WarningCollector warn(warnings, imuFile.string());
    for (const TextLine& line : lines) {
      if (line.text.empty()) continue;
      if (!line.terminated) {
        warn.add(line.number, "last line is cut off (the writer stopped mid-line), skipped");
        continue;
      }
      const auto f = splitFields(line.text, ',');
      if (f.size() != 10) {
        warn.add(line.number,
                 "expected 10 fields, found " + std::to_string(f.size()) + ", skipped");
        continue;
      }
      double v[10];
      bool ok = true;
      for (int k = 0; k < 10 && ok; ++k)
        ok = parseDouble(f[k], v[k]);
      if (!ok) {
        warn.add(line.number, "a field is not a finite number, skipped");
        continue;
      }
      ImuSample sample;
      sample.t = v[0];
      sample.gyro = {v[1], v[2], v[3]};
      sample.accel = {v[4], v[5], v[6]};
      sample.mag = {v[7], v[8], v[9]};
      s.imu_.push_back(sample);
    }
    sortByTime(s.imu_, imuFile, warnings);
  }

  // odometry.csv: t,left_ticks,right_ticks
  const auto odoFile = dir / "odometry.csv";
  if (auto content = readOptional(odoFile, true, warnings)) {
    const auto lines = readCsv(odoFile, "t,left_ticks,right_ticks", *content, warnings);
    WarningCollector warn(warnings, odoFile.string());
    for (const TextLine& line : lines) {
      if (line.text.empty()) continue;
      if (!line.terminated) {
        warn.add(line.number, "last line is cut off (the writer stopped mid-line), skipped");
        continue;
      }
      const auto f = splitFields(line.text, ',');
      OdometrySample sample;
      if (f.size() != 3 || !parseDouble(f[0], sample.t) || !parseInt64(f[1], sample.left_ticks) ||
          !parseInt64(f[2], sample.right_ticks)) {
        warn.add(line.number,
                 "expected 't,left_ticks,right_ticks' (number, integer, integer), skipped");
        continue;
      }
      s.odometry_.push_back(sample);
    }
    sortByTime(s.odometry_, odoFile, warnings);
  }

  // gaps.csv: stream,t_start_s,t_end_s,reason. Optional (sessions without a
  // lost stretch, and those written before gaps were recorded, have none).
  const auto gapsFile = dir / "gaps.csv";
  if (auto content = readOptional(gapsFile, false, warnings)) {
    const auto lines = readCsv(gapsFile, "stream,t_start_s,t_end_s,reason", *content, warnings);
    WarningCollector warn(warnings, gapsFile.string());
    // A gap may be reported while open and again once its stream resumed:
    // keep one record per (stream, start), with the latest end.
    std::map<std::pair<std::string, double>, std::size_t> byStart;
    for (const TextLine& line : lines) {
      if (line.text.empty()) continue;
      if (!line.terminated) {
        warn.add(line.number, "last line is cut off (the writer stopped mid-line), skipped");
        continue;
      }
      const auto f = splitFields(line.text, ',');
      GapRecord g;
      if (f.size() < 4 || !isGapStreamName(f[0]) || !parseDouble(f[1], g.t_start) ||
          !parseDouble(f[2], g.t_end) || g.t_end < g.t_start) {
        warn.add(line.number,
                 "expected 'stream,t_start_s,t_end_s,reason' with a stream name and "
                 "t_start_s <= t_end_s, skipped");
        continue;
      }
      g.stream = std::string(f[0]);
      const std::size_t reasonStart = static_cast<std::size_t>(f[3].data() - line.text.data());
      g.reason = std::string(line.text.substr(reasonStart));
      const auto key = std::make_pair(g.stream, g.t_start);
      if (const auto it = byStart.find(key); it != byStart.end()) {
        GapRecord& earlier = s.gaps_[it->second];
        if (g.t_end > earlier.t_end) earlier = g;
        continue;
      }
      byStart.emplace(key, s.gaps_.size());
      s.gaps_.push_back(g);
    }
    std::stable_sort(s.gaps_.begin(), s.gaps_.end(),
                     [](const GapRecord& a, const GapRecord& b) { return a.t_start < b.t_start; });
  }

  s.groundTruth_ = readIndexedPoses(dir / "groundtruth" / "poses.txt", warnings);

  if (!s.manifest_.complete) {
    warnings.push_back((dir / "manifest.json").string() +
                       ": session was not closed normally (complete: false; the writer stopped "
                       "or was killed); read " +
                       std::to_string(s.frames_.size()) + " complete frames");
  }
  return s;
}

void SessionReaderAccess::readOptionalEstimates(Session& s) {
  s.estimated_ = readIndexedPoses(s.dir_ / "estimated" / "poses.txt", s.warnings_);
  const auto file = s.dir_ / "estimated" / "tracking.csv";
  const auto content = readOptional(file, false, s.warnings_);
  if (!content) return;
  const auto lines =
      readCsv(file, "frame,state,icp_residual_m,inlier_ratio,reason", *content, s.warnings_);
  WarningCollector warn(s.warnings_, file.string());
  for (const TextLine& line : lines) {
    if (line.text.empty()) continue;
    if (!line.terminated) {
      warn.add(line.number, "last line is cut off, skipped");
      continue;
    }
    // The reason is the last column and may itself hold commas.
    auto f = splitFields(line.text, ',');
    if (f.size() < 5) {
      warn.add(line.number, "expected 5 fields, found " + std::to_string(f.size()) + ", skipped");
      continue;
    }
    TrackingRecord r;
    std::int64_t frame = -1;
    const auto state = trackingStateFromString(f[1]);
    if (!parseInt64(f[0], frame) || frame < 0 || !state || !parseDouble(f[2], r.icp_residual_m) ||
        !parseDouble(f[3], r.inlier_ratio)) {
      warn.add(line.number,
               "expected 'frame,state,icp_residual_m,inlier_ratio,reason' with state "
               "good|lost|recovered|rejected, skipped");
      continue;
    }
    r.frame = static_cast<int>(frame);
    r.state = *state;
    const std::size_t reasonStart = static_cast<std::size_t>(f[4].data() - line.text.data());
    r.reason = std::string(line.text.substr(reasonStart));
    s.tracking_.push_back(r);
  }
}

DepthImage Session::loadDepth(int i) const {
  const FrameRecord& f = frames_.at(static_cast<std::size_t>(i));
  const auto file = dir_ / f.file;
  Gray16Image image = readPng16(file);
  const CameraIntrinsics& in = manifest_.intrinsics;
  if (image.width != in.width || image.height != in.height)
    throw InputError(file, "depth image is " + std::to_string(image.width) + " x " +
                               std::to_string(image.height) + ", the session's intrinsics say " +
                               std::to_string(in.width) + " x " + std::to_string(in.height));
  if (image.pixels.size() != static_cast<std::size_t>(in.width) * in.height)
    throw InputError(file, "depth image has the wrong number of pixels");
  DepthImage d;
  d.intrinsics = in;
  d.units_per_metre = manifest_.depth_units_per_metre;
  d.data = std::move(image.pixels);
  return d;
}

std::optional<Pose> Session::groundTruthPose(int i) const {
  if (i < 0 || i >= frameCount()) return std::nullopt;
  const auto it = groundTruth_.find(frames_[static_cast<std::size_t>(i)].index);
  if (it == groundTruth_.end()) return std::nullopt;
  return it->second;
}

std::optional<Pose> Session::estimatedPose(int i) const {
  if (i < 0 || i >= frameCount()) return std::nullopt;
  const auto it = estimated_.find(frames_[static_cast<std::size_t>(i)].index);
  if (it == estimated_.end()) return std::nullopt;
  return it->second;
}

}  // namespace headscan
