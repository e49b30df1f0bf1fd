#pragma once
// A scanning session on disk (spec: docs/session-format.md). One directory:
//
//   manifest.json          format version, device, intrinsics, depth scale,
//                          robot and sensor parameters, each stage's parameters
//   frames.csv             index,timestamp_s,file   (one line per complete frame)
//   depth/000000.png ...   16-bit PNG depth, units per `depth_units_per_metre`
//   imu.csv                t,gx,gy,gz,ax,ay,az,mx,my,mz  (rad/s, m/s^2, uT)
//   odometry.csv           t,left_ticks,right_ticks
//   gaps.csv               stream,t_start_s,t_end_s,reason (optional: stretches lost)
//   groundtruth/poses.txt  frame-indexed T_world_camera (optional)
//   groundtruth/subject.ply, groundtruth/visible.ply (simulator, optional)
//   estimated/poses.txt    written by `reconstruct` (optional)
//   estimated/tracking.csv per-frame tracking status (optional)
//
// Writing is append-as-you-go and crash-safe: a frame's PNG is written to a
// temporary name and renamed, and only then is its line appended to
// frames.csv and flushed; the manifest is replaced atomically. A reader
// opening a session whose writer was killed gets every complete frame and a
// warning, never an error.
//
// `Session::open` also presents a TUM RGB-D sequence directory (depth.txt,
// groundtruth.txt) as a session: depth at 5000 units per metre, ground truth
// associated to each depth frame by nearest timestamp.

#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/camera.h"

namespace headscan {

/// The format version this build writes and the newest it reads. A manifest
/// of a newer version is refused (InputError naming both versions); older
/// versions are read as they were specified (docs/session-format.md).
inline constexpr int kSessionFormatVersion = 1;
/// TUM RGB-D depth PNGs store 5000 units per metre.
inline constexpr double kTumDepthUnitsPerMetre = 5000.0;
/// Largest |t_depth - t_groundtruth| (seconds) for which a TUM frame gets the
/// nearest ground-truth pose; associate.py's default max_difference.
inline constexpr double kTumMaxTimeDifferenceS = 0.02;
/// The writer writes buffered IMU/odometry/ground-truth lines at least this
/// often (and on flush()/close()).
inline constexpr double kSessionFlushIntervalS = 1.0;

struct ImuSample {
  double t = 0;  // seconds, sensor-board clock (session clock = t + clock_offset_s)
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // rad/s, camera frame
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // m/s^2 (specific force), camera frame
  Eigen::Vector3d mag = Eigen::Vector3d::Zero();    // microtesla, camera frame
};

struct OdometrySample {
  double t = 0;                 // seconds, sensor-board clock, as ImuSample::t
  std::int64_t left_ticks = 0;  // cumulative encoder counts
  std::int64_t right_ticks = 0;
};

/// A stretch of a stream with no samples because something went wrong (a
/// corrupted or dropped message, a stall, an unplug, a full recorder queue).
/// Times are on the stream's own clock: the board clock for "imu" and
/// "odometry" (as ImuSample::t), the session clock for "depth".
struct GapRecord {
  std::string stream;  // "imu", "odometry", "depth", ...: letters, digits, '_' or '-'
  double t_start = 0;  // last good sample before the gap
  double t_end = 0;    // first good sample after it (t_start when it never resumed)
  std::string reason;  // "crc", "sequence", "stall", "disconnect", "queue-full", ...
};

struct FrameRecord {
  /// The `index` column of frames.csv; pose and tracking files are keyed by
  /// it. Equal to the frame's position unless the reader skipped a frame.
  int index = 0;
  double t = 0;      // seconds, session clock
  std::string file;  // relative to the session directory
};

struct SessionManifest {
  int format_version = kSessionFormatVersion;
  std::string device = "unknown";  // e.g. "sim-kinect2", "kinect2", "tum-rgbd"
  std::string serial;
  CameraIntrinsics intrinsics;
  double depth_units_per_metre = 1000.0;
  double frame_rate_hz = 30.0;
  double clock_offset_s = 0.0;                       // depth clock minus IMU clock, as measured
  nlohmann::json robot = nlohmann::json::object();   // wheel radius, track, rpm, ticks/rev ...
  nlohmann::json sensor = nlohmann::json::object();  // IMU rates, noise parameters ...
  nlohmann::json scene = nlohmann::json::object();   // simulator: scene and subject
  nlohmann::json stages = nlohmann::json::object();  // "reconstruct": {...}, "select": {...}
  bool complete = false;                             // set when the writer closed normally

  nlohmann::json toJson() const;
  /// @throws InputError naming `source` and the field that is wrong.
  static SessionManifest fromJson(const nlohmann::json& j, const std::string& source);
};

enum class TrackingState { Good, Lost, Recovered, Rejected };

struct TrackingRecord {
  int frame = 0;
  TrackingState state = TrackingState::Good;
  double icp_residual_m = 0;
  double inlier_ratio = 0;
  std::string reason;  // for lost or rejected frames
};

/// A session opened for reading (a directory we wrote, or a TUM sequence).
/// Frames are addressed by position i in [0, frameCount()).
class Session {
 public:
  /// Reads the manifest, the frame index (checking each listed PNG's header,
  /// size and end, without decoding it), the IMU and odometry samples and the
  /// optional pose and tracking files.
  /// @throws InputError when `dir` is not a session (no manifest.json nor
  /// depth.txt, a file instead of a directory, unreadable), or its manifest
  /// is of a newer format version, malformed JSON, has a missing or
  /// wrong-typed field or invalid intrinsics, or a CSV file has the wrong
  /// header. A half-written last frame, a cut-off CSV line, a missing or
  /// cut-off frame file is a warning (see warnings()) and is skipped.
  static Session open(const std::filesystem::path& dir);

  const std::filesystem::path& directory() const { return dir_; }
  const SessionManifest& manifest() const { return manifest_; }
  bool isTum() const { return tum_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  int frameCount() const { return static_cast<int>(frames_.size()); }
  const FrameRecord& frame(int i) const { return frames_.at(i); }
  /// @throws InputError naming the frame's file when it cannot be decoded or
  /// its size differs from the intrinsics.
  DepthImage loadDepth(int i) const;

  const std::vector<ImuSample>& imu() const { return imu_; }
  const std::vector<OdometrySample>& odometry() const { return odometry_; }
  /// gaps.csv, in time order; a gap reported twice (first open, then with its
  /// end) appears once, with the later end. Empty for sessions without the file.
  const std::vector<GapRecord>& gaps() const { return gaps_; }

  bool hasGroundTruth() const { return !groundTruth_.empty(); }
  /// Ground-truth T_world_camera for frame i (TUM: nearest-time association).
  std::optional<Pose> groundTruthPose(int i) const;
  /// Pose written by `reconstruct` (estimated/poses.txt) for frame i.
  std::optional<Pose> estimatedPose(int i) const;
  /// Ground-truth and estimated poses keyed by FrameRecord::index.
  const std::map<int, Pose>& groundTruthPoses() const { return groundTruth_; }
  const std::map<int, Pose>& estimatedPoses() const { return estimated_; }
  /// Last frame's timestamp minus the first's (0 with fewer than two frames).
  double durationS() const {
    return frames_.size() < 2 ? 0.0 : frames_.back().t - frames_.front().t;
  }
  const std::vector<TrackingRecord>& tracking() const { return tracking_; }

  /// TUM only: frames listed in depth.txt whose PNG is not in the directory.
  const std::vector<std::string>& missingListedFrames() const { return missingListed_; }

  std::filesystem::path groundTruthSubjectMesh() const {
    return dir_ / "groundtruth" / "subject.ply";
  }
  std::filesystem::path groundTruthVisibleMesh() const {
    return dir_ / "groundtruth" / "visible.ply";
  }

 private:
  std::filesystem::path dir_;
  SessionManifest manifest_;
  bool tum_ = false;
  std::vector<FrameRecord> frames_;
  std::vector<ImuSample> imu_;
  std::vector<OdometrySample> odometry_;
  std::vector<GapRecord> gaps_;
  std::map<int, Pose> groundTruth_;
  std::map<int, Pose> estimated_;
  std::vector<TrackingRecord> tracking_;
  std::vector<std::string> warnings_;
  std::vector<std::string> missingListed_;

  friend class SessionReaderAccess;
};

/// Records a session as it goes. Every call that returns has made its data
/// durable enough that a reader after a crash finds it (frames: PNG renamed
/// into place, index line written and flushed; samples: flushed at least
/// every `flush_interval_s` and on `flush()`/`close()`).
class SessionWriter {
 public:
  /// Creates `dir` (it must not exist, or be empty) and writes the manifest.
  /// @throws InputError when the directory cannot be created or is not empty.
  SessionWriter(const std::filesystem::path& dir, SessionManifest manifest);
  ~SessionWriter();  // closes if still open (does not throw)
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  /// Writes the frame; returns its index. The frame is acknowledged (will be
  /// found by a reader after a crash, even a power cut) once this returns:
  /// PNG written to a temporary file, fsync'd, renamed, directory fsync'd,
  /// then its frames.csv line appended and fdatasync'd.
  /// @throws InputError when the image's size or depth units differ from the
  /// manifest's, `t` is not finite, or the disk refuses the write.
  int addFrame(double t, const DepthImage& depth);
  /// Buffered; on disk within kSessionFlushIntervalS. @throws InputError for
  /// non-finite values or when an earlier background write failed.
  void addImu(const ImuSample& sample);
  void addOdometry(const OdometrySample& sample);
  /// Buffered like the samples (gaps.csv, created at the first gap).
  /// @throws InputError for non-finite times, t_end < t_start, or a stream
  /// name that is empty or not letters, digits, '_' and '-'.
  void addGap(const GapRecord& gap);
  /// `frame` is the index addFrame returned. Buffered like the samples.
  void addGroundTruthPose(int frame, const Pose& T_world_camera);

  /// Replaces the manifest atomically (e.g. to add stage parameters).
  /// format_version and complete are the writer's to set.
  /// @throws InputError when the manifest is invalid, or changes image size
  /// or depth units after frames were recorded.
  void updateManifest(const SessionManifest& manifest);
  const SessionManifest& manifest() const;
  /// Forces buffered samples to disk (fsync).
  void flush();
  /// Marks the session complete and closes the files. Idempotent; any other
  /// call after close() throws std::logic_error.
  void close();

  const std::filesystem::path& directory() const;
  int frameCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes `estimated/poses.txt` (one pose per FrameRecord::index) into a
/// session, replacing it atomically. @throws InputError when the directory
/// is not writable or a pose is not finite.
void writeEstimatedPoses(const std::filesystem::path& sessionDir, const std::map<int, Pose>& poses);
/// Writes `estimated/tracking.csv`, replacing it atomically.
void writeTrackingRecords(const std::filesystem::path& sessionDir,
                          const std::vector<TrackingRecord>& records);
/// Stores a stage's parameters (and results summary) under
/// manifest.stages[stage], replacing the manifest atomically. Not while a
/// SessionWriter has the session open (its next manifest write would drop it).
/// @throws InputError when the directory has no valid manifest.json (TUM
/// sequences have none).
void writeStageRecord(const std::filesystem::path& sessionDir, const std::string& stage,
                      const nlohmann::json& record);

/// Writes `text` to `file` atomically: temporary file in the same folder,
/// fsync, rename. @throws InputError when it cannot.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

std::string toString(TrackingState state);

}  // namespace headscan
