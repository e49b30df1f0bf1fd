#include "devices/recording/recorder.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <limits>
#include <thread>

#include "engine/core/error.h"
#include "engine/session/session.h"

namespace headscan::recording {

namespace {

using Clock = std::chrono::steady_clock;

double hostNow() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

constexpr const char* kClockMethod =
    "host steady clock as reference: host-minus-depth = min over frames of (arrival - frame "
    "timestamp), which keeps the camera's fixed transport latency; host-minus-board = host "
    "time at the middle of a bracketed boardTimeNow() read, narrowest bracket kept; offset = "
    "host-minus-board - host-minus-depth";

constexpr const char* kQueuePolicy =
    "bounded queue between camera and writer; a frame arriving when it is full is dropped "
    "before it is acknowledged, never one already queued; each run of drops is a 'depth' gap";

}  // namespace

void RecorderOptions::validate() const {
  if (max_frames < 0) throw InputError(std::string("--frames"), "must not be negative");
  if (!(max_seconds >= 0) || !std::isfinite(max_seconds))
    throw InputError(std::string("--seconds"), "must be a non-negative number of seconds");
  for (const double rpm : {left_rpm, right_rpm}) {
    if (!std::isfinite(rpm) || std::abs(rpm) > 200)
      throw InputError(std::string("--rpm"), "wheel speeds must be finite and within +-200 rpm");
  }
  if (queue_frames < 1 || queue_frames > 10000)
    throw InputError(std::string("queue_frames"), "must be in 1 .. 10000");
  if (!(clock_update_interval_s > 0))
    throw InputError(std::string("clock_update_interval_s"), "must be positive");
}

struct Recorder::Impl {
  std::unique_ptr<SessionWriter> writer;
  SessionManifest baseManifest;

  // The queue between the capture loop and the writer thread.
  std::mutex queueMutex;
  std::condition_variable queueCv;
  std::deque<DepthFrame> queue;
  bool queueClosed = false;
  std::atomic<bool> writerFailed{false};
  std::string writerError;  // under queueMutex

  mutable std::mutex statusMutex;
  RecorderStatus status;
  double startHost = 0;
  double rateHost = 0;
  int rateAck = 0;

  // Clock measurements (under clockMutex).
  std::mutex clockMutex;
  double hostMinusDepth = std::numeric_limits<double>::infinity();
  int depthFrames = 0;
  double hostMinusBoard = 0;
  double bestBracket = std::numeric_limits<double>::infinity();
  double boardMin = std::numeric_limits<double>::infinity();
  double boardMax = -std::numeric_limits<double>::infinity();
  int boardReads = 0;
  bool clockChanged = false;
  bool haveRobot = false;

  nlohmann::json stageBase;  // the parts of stages.record known at the start
  std::string stopReason, error, robotError;

  std::optional<double> offsetLocked() const {
    if (!haveRobot) return 0.0;
    if (!std::isfinite(hostMinusDepth) || boardReads == 0) return std::nullopt;
    return hostMinusBoard - hostMinusDepth;
  }

  nlohmann::json clockJson() {
    std::lock_guard lock(clockMutex);
    nlohmann::json j;
    if (!haveRobot) {
      j["method"] = "no robot: IMU and odometry absent, offset 0";
      return j;
    }
    j["method"] = kClockMethod;
    j["depth_frames_used"] = depthFrames;
    if (std::isfinite(hostMinusDepth)) j["host_minus_depth_s"] = hostMinusDepth;
    j["board_reads"] = boardReads;
    if (boardReads > 0) {
      j["host_minus_board_s"] = hostMinusBoard;
      j["best_bracket_s"] = bestBracket;
      // How far the board clock moved against the host's during the scan.
      j["board_drift_s"] = boardMax - boardMin;
    }
    if (const auto o = offsetLocked()) j["clock_offset_s"] = *o;
    return j;
  }

  /// `final`: after the capture and writer threads ended (stop reason and errors known).
  nlohmann::json stageRecord(bool final) {
    nlohmann::json r = stageBase;
    const RecorderStatus s = snapshot();
    r["frames_captured"] = s.captured;
    r["frames_acknowledged"] = s.acknowledged;
    r["frames_dropped"] = s.dropped;
    r["imu_samples"] = s.imu_samples;
    r["odometry_samples"] = s.odometry_samples;
    r["gaps"] = s.gaps;
    r["duration_s"] = s.elapsed_s;
    r["clock_sync"] = clockJson();
    if (final) {
      r["stop_reason"] = stopReason;
      if (!error.empty()) r["error"] = error;
      if (!robotError.empty()) r["robot_error"] = robotError;
    }
    return r;
  }

  RecorderStatus snapshot() const {
    std::lock_guard lock(statusMutex);
    RecorderStatus s = status;
    s.elapsed_s = startHost > 0 ? hostNow() - startHost : 0.0;
    return s;
  }

  /// Rewrites the manifest with the current clock offset and stage record
  /// (writer thread, or the caller after the writer thread ended).
  void writeManifest(bool final) {
    SessionManifest m = writer->manifest();
    {
      std::lock_guard lock(clockMutex);
      if (const auto o = offsetLocked()) m.clock_offset_s = *o;
      clockChanged = false;
    }
    m.stages["record"] = stageRecord(final);
    writer->updateManifest(m);
  }

  void writerLoop(double manifestInterval) {
    double lastManifest = hostNow();
    for (;;) {
      std::optional<DepthFrame> frame;
      {
        std::unique_lock lock(queueMutex);
        queueCv.wait_for(lock, std::chrono::milliseconds(200),
                         [this] { return !queue.empty() || queueClosed; });
        if (!queue.empty()) {
          frame = std::move(queue.front());
          queue.pop_front();
        } else if (queueClosed) {
          return;
        }
      }
      try {
        if (frame) {
          const int index = writer->addFrame(frame->t, frame->depth);
          if (frame->ground_truth) writer->addGroundTruthPose(index, *frame->ground_truth);
          std::lock_guard lock(statusMutex);
          ++status.acknowledged;
          status.queued = std::max(0, status.queued - 1);
        }
        const double now = hostNow();
        bool changed = false;
        {
          std::lock_guard lock(clockMutex);
          changed = clockChanged;
        }
        if (changed && now - lastManifest >= manifestInterval) {
          writeManifest(false);
          lastManifest = now;
        }
      } catch (const std::exception& e) {
        // The disk refused: nothing more can be acknowledged. What is queued
        // was never acknowledged; it counts as dropped.
        std::lock_guard lock(queueMutex);
        writerError = e.what();
        writerFailed.store(true);
        std::lock_guard s(statusMutex);
        status.dropped += static_cast<int>(queue.size());
        status.queued = 0;
        queue.clear();
        return;
      }
    }
  }
};

Recorder::Recorder(DepthSource& camera, RobotSource* robot, std::filesystem::path dir,
                   RecorderOptions options)
    : camera_(camera),
      robot_(robot),
      dir_(std::move(dir)),
      options_(std::move(options)),
      impl_(std::make_unique<Impl>()) {
  options_.validate();
}

Recorder::~Recorder() = default;

RecorderStatus Recorder::status() const {
  return impl_->snapshot();
}

RecordingResult Recorder::run(const Progress& progress,
                              const std::function<void(const RecorderStatus&)>& on_status,
                              double status_interval_s) {
  Impl& s = *impl_;
  RecordingResult result;
  result.session = dir_;

  SessionManifest m;
  m.device = options_.device;
  m.serial = camera_.serial();
  m.intrinsics = camera_.intrinsics();
  m.depth_units_per_metre = camera_.unitsPerMetre();
  m.frame_rate_hz = camera_.frameRate();
  m.clock_offset_s = 0.0;
  m.scene = options_.scene.is_object() ? options_.scene : nlohmann::json::object();
  s.haveRobot = robot_ != nullptr;
  if (robot_) {
    m.robot = robot_->robotJson();
    m.sensor = robot_->sensorJson();
    if (!m.robot.is_object()) m.robot = nlohmann::json::object();
    if (!m.sensor.is_object()) m.sensor = nlohmann::json::object();
  }
  s.stageBase = {
      {"camera",
       {{"device", options_.device},
        {"description", options_.camera_description},
        {"serial", m.serial},
        {"frame_rate_hz", m.frame_rate_hz},
        {"depth_units_per_metre", m.depth_units_per_metre}}},
      {"robot", robot_ ? robot_->describe() : std::string("none")},
      {"wheel_rpm", {options_.left_rpm, options_.right_rpm}},
      {"queue_frames", options_.queue_frames},
      {"queue_policy", kQueuePolicy},
  };
  m.stages["record"] = s.stageBase;
  s.writer = std::make_unique<SessionWriter>(dir_, m);

  const auto measureBoard = [&] {
    if (!robot_) return;
    for (int k = 0; k < 3; ++k) {
      const double h0 = hostNow();
      const double b = robot_->boardTimeNow();
      const double h1 = hostNow();
      const double hostMinusBoard = 0.5 * (h0 + h1) - b;
      std::lock_guard lock(s.clockMutex);
      ++s.boardReads;
      s.boardMin = std::min(s.boardMin, hostMinusBoard);
      s.boardMax = std::max(s.boardMax, hostMinusBoard);
      if (h1 - h0 < s.bestBracket) {
        s.bestBracket = h1 - h0;
        s.hostMinusBoard = hostMinusBoard;
        s.clockChanged = true;
      }
    }
  };

  // Samples and gaps go to the writer's buffers (on disk within a second).
  const auto pollRobot = [&] {
    if (!robot_) return;
    RobotSamples r;
    try {
      r = robot_->poll();
    } catch (const std::exception& e) {
      // The board failed: recording goes on with the camera alone.
      s.robotError = e.what();
      robot_->emergencyStop();
      robot_ = nullptr;
      return;
    }
    for (const ImuSample& x : r.imu)
      s.writer->addImu(x);
    for (const OdometrySample& x : r.odometry)
      s.writer->addOdometry(x);
    for (const StreamGap& g : r.gaps)
      s.writer->addGap({g.stream, g.t_start, g.t_end, g.reason});
    std::lock_guard lock(s.statusMutex);
    s.status.imu_samples += r.imu.size();
    s.status.odometry_samples += r.odometry.size();
    s.status.gaps += r.gaps.size();
  };

  if (robot_) {
    try {
      robot_->start(options_.left_rpm, options_.right_rpm);
    } catch (...) {
      robot_->emergencyStop();
      s.stopReason = "robot did not start";
      s.writer->close();
      throw;
    }
  }
  {
    std::lock_guard lock(s.statusMutex);  // status() may be read from another thread
    s.startHost = hostNow();
    s.rateHost = s.startHost;
  }
  measureBoard();
  std::thread writerThread([&s, this] { s.writerLoop(options_.clock_update_interval_s); });

  double lastStatus = hostNow(), lastBoard = lastStatus;
  std::optional<double> lastQueuedT;  // timestamp of the last frame handed to the writer
  std::optional<double> dropRunStart;
  int dropRun = 0;
  for (;;) {
    const double now = hostNow();
    const RecorderStatus st = s.snapshot();
    if (stopRequested_.load()) {
      s.stopReason = "stopped";
      break;
    }
    if (progress.cancelled()) {
      s.stopReason = "interrupted";
      break;
    }
    if (s.writerFailed.load()) {
      s.stopReason = "writer error";
      break;
    }
    if (options_.max_frames > 0 && st.captured >= options_.max_frames) {
      s.stopReason = "frame limit";
      break;
    }
    if (options_.max_seconds > 0 && now - s.startHost >= options_.max_seconds) {
      s.stopReason = "time limit";
      break;
    }
    std::optional<DepthFrame> frame;
    try {
      frame = camera_.next();
    } catch (const std::exception& e) {
      s.stopReason = "camera error";
      s.error = e.what();
      break;
    }
    if (!frame) {
      s.stopReason = "end of stream";
      break;
    }
    const double arrival = hostNow();
    {
      std::lock_guard lock(s.clockMutex);
      ++s.depthFrames;
      if (arrival - frame->t < s.hostMinusDepth) {
        s.hostMinusDepth = arrival - frame->t;
        s.clockChanged = true;
      }
    }
    const double t = frame->t;
    bool kept = false;
    {
      std::lock_guard lock(s.queueMutex);
      if (static_cast<int>(s.queue.size()) < options_.queue_frames) {
        s.queue.push_back(std::move(*frame));
        kept = true;
      }
    }
    {
      std::lock_guard lock(s.statusMutex);
      ++s.status.captured;
      if (kept)
        ++s.status.queued;
      else
        ++s.status.dropped;
    }
    if (kept) {
      s.queueCv.notify_one();
      if (dropRun > 0) {
        s.writer->addGap({"depth", dropRunStart.value_or(t), t,
                          "writer queue full: " + std::to_string(dropRun) + " frames dropped"});
        std::lock_guard lock(s.statusMutex);
        ++s.status.gaps;
      }
      dropRun = 0;
      lastQueuedT = t;
    } else {
      if (dropRun == 0) dropRunStart = lastQueuedT.value_or(t);
      ++dropRun;
    }
    pollRobot();

    if (arrival - lastBoard >= options_.clock_update_interval_s) {
      measureBoard();
      lastBoard = arrival;
    }
    if (arrival - lastStatus >= status_interval_s) {
      RecorderStatus now_status = s.snapshot();
      {
        std::lock_guard lock(s.statusMutex);
        if (arrival - s.rateHost >= 1.0) {
          s.status.frames_per_s = (now_status.acknowledged - s.rateAck) / (arrival - s.rateHost);
          s.rateHost = arrival;
          s.rateAck = now_status.acknowledged;
        }
        std::lock_guard c(s.clockMutex);
        s.status.clock_offset_s = s.offsetLocked();
      }
      now_status = s.snapshot();
      if (options_.max_frames > 0)
        progress.report(static_cast<double>(now_status.captured) / options_.max_frames,
                        "recording");
      else if (options_.max_seconds > 0)
        progress.report(now_status.elapsed_s / options_.max_seconds, "recording");
      if (on_status) on_status(now_status);
      lastStatus = arrival;
    }
  }

  // Orderly stop: wheels first, then the last samples, then the queue.
  if (robot_) {
    try {
      robot_->stop();
    } catch (const std::exception& e) {
      s.robotError = e.what();
      robot_->emergencyStop();
    }
    pollRobot();
  }
  if (dropRun > 0) {
    s.writer->addGap(
        {"depth", dropRunStart.value_or(0.0), dropRunStart.value_or(0.0),
         "writer queue full: " + std::to_string(dropRun) + " frames dropped at the end"});
    std::lock_guard lock(s.statusMutex);
    ++s.status.gaps;
  }
  {
    std::lock_guard lock(s.queueMutex);
    s.queueClosed = true;
  }
  s.queueCv.notify_all();
  writerThread.join();
  if (s.writerFailed.load()) {
    s.stopReason = "writer error";
    std::lock_guard lock(s.queueMutex);
    s.error = s.writerError;
  }
  {
    std::lock_guard lock(s.statusMutex);
    std::lock_guard c(s.clockMutex);
    s.status.clock_offset_s = s.offsetLocked();
  }
  try {
    s.writeManifest(true);
    s.writer->close();
    result.complete = true;
  } catch (const std::exception& e) {
    // Acknowledged frames are on disk; the session opens with a warning.
    if (s.error.empty()) s.error = e.what();
    if (s.stopReason.empty() || s.stopReason == "frame limit") s.stopReason = "writer error";
  }
  result.status = s.snapshot();
  result.stop_reason = s.stopReason;
  result.error = s.error;
  result.robot_error = s.robotError;
  return result;
}

}  // namespace headscan::recording
