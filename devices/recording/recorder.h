#pragma once
// Records a scan from live devices as a session, as it goes (docs/recording.md).
//
// Two threads: the caller's pulls frames from the DepthSource and samples
// from the RobotSource and hands frames to a bounded queue; a writer thread
// makes each frame durable (SessionWriter::addFrame: PNG fsync'd, renamed,
// frames.csv line fdatasync'd) and only then counts it acknowledged. So a
// 30 Hz camera is never blocked by a slow fsync (addFrame takes 36-48 ms on
// the loaded build machine); samples and gaps are buffered by SessionWriter
// and on disk within a second.
//
// Queue policy: at most `queue_frames` frames wait for the writer; a frame
// that arrives when the queue is full is dropped before it is acknowledged
// (never one already queued, so what is on disk stays in order), counted in
// RecorderStatus::dropped and recorded as a "depth" gap (reason
// "writer queue full") between the frames kept on either side.
//
// Clocks: frames carry the camera's timestamps, samples the board's. The
// offset (depth clock minus board clock, manifest.clock_offset_s) is
// measured against the host's steady clock: host minus depth is the minimum
// over frames of (arrival time - frame timestamp), which converges on the
// camera's fixed transport latency (the minimum removes the variable part);
// host minus board is read by bracketing RobotSource::boardTimeNow() between
// two host reads, keeping the read with the narrowest bracket. The method and
// its figures are in manifest.stages.record.clock_sync.

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "devices/depth_source.h"
#include "devices/robot_source.h"
#include "engine/core/progress.h"

namespace headscan::recording {

struct RecorderOptions {
  int max_frames = 0;      // frames taken from the camera (kept or dropped); 0: no limit
  double max_seconds = 0;  // seconds from the start; 0: no limit
  double left_rpm = 13.0;  // wheel speeds sent to the robot (the paper's 13 and 16 rpm)
  double right_rpm = 16.0;
  int queue_frames = 60;  // frames waiting for the writer: 2 s at 30 Hz, ~26 MB at 512 x 424
  std::string device = "unknown";  // manifest.device: "openni2", "kinect2", "sim-kinect2"
  std::string camera_description;  // for stages.record ("openni2 freenect://0", ...)
  nlohmann::json scene = nlohmann::json::object();  // manifest.scene (the simulator's)
  /// How often the clock offset is re-measured and, when it moved, the
  /// manifest rewritten (atomically, from the writer thread).
  double clock_update_interval_s = 1.0;

  /// @throws InputError naming the option that is out of range.
  void validate() const;
};

/// A snapshot of a recording, for progress displays and the result.
struct RecorderStatus {
  int captured = 0;      // frames that came from the camera
  int acknowledged = 0;  // frames durable on disk (their frames.csv line synced)
  int dropped = 0;       // frames dropped because the writer queue was full
  int queued = 0;        // frames waiting for the writer now
  std::size_t imu_samples = 0;
  std::size_t odometry_samples = 0;
  std::size_t gaps = 0;
  double elapsed_s = 0;     // since the start
  double frames_per_s = 0;  // acknowledged frames per second over the last second or so
  std::optional<double> clock_offset_s;  // depth minus board, once measured
};

struct RecordingResult {
  std::filesystem::path session;
  RecorderStatus status;
  /// "frame limit", "time limit", "end of stream", "stopped", "interrupted",
  /// or "camera error" / "writer error" (see `error`).
  std::string stop_reason;
  std::string error;        // the camera's or the disk's message when one failed
  std::string robot_error;  // the robot's message when it failed (recording went on without it)
  bool complete = false;    // the session was closed normally (manifest complete: true)
};

class Recorder {
 public:
  /// `robot` may be null (no board: no IMU or odometry, clock offset 0).
  /// Both sources must outlive the recorder. Nothing is opened yet.
  /// @throws InputError for invalid options.
  Recorder(DepthSource& camera, RobotSource* robot, std::filesystem::path dir,
           RecorderOptions options = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Creates the session (dir must not exist or be empty), starts the robot
  /// and records until a limit, the end of the stream, stop(), a cancel
  /// request of `progress`, or an error of the camera or the disk. In every
  /// case what was acknowledged stays, the robot is stopped and the session
  /// closed (complete) before it returns; a camera or disk failure is in
  /// RecordingResult::error, not thrown.
  /// `on_status` is called from this thread about every `status_interval_s`.
  /// @throws InputError when the session cannot be created or the robot
  /// refuses to start (nothing recorded then).
  RecordingResult run(const Progress& progress = Progress(),
                      const std::function<void(const RecorderStatus&)>& on_status = {},
                      double status_interval_s = 0.5);

  /// Asks run() to stop after the frame in hand (any thread).
  void stop() { stopRequested_.store(true); }
  RecorderStatus status() const;

 private:
  struct Impl;
  DepthSource& camera_;
  RobotSource* robot_;
  std::filesystem::path dir_;
  RecorderOptions options_;
  std::atomic<bool> stopRequested_{false};
  std::unique_ptr<Impl> impl_;
};

}  // namespace headscan::recording
