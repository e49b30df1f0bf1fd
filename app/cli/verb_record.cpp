// headscan record: scan from the depth camera and the robot into a session,
// written as it goes (devices/recording/recorder.h). The camera is OpenNI2,
// the Kinect v2 (libfreenect2) or the simulator; the robot is the Arduino
// board on a serial port, the simulator, or none. This file maps options,
// opens the devices and draws the counters.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/cli/verb.h"
#include "devices/cameras/cameras.h"
#include "devices/recording/recorder.h"
#include "devices/recording/robots.h"
#include "devices/recording/sim_rig.h"
#include "engine/core/error.h"

namespace headscan::cli {

namespace {

// Only the console's cancel flag (Ctrl-C): the counters are drawn by the verb.
class CancelOnly final : public ProgressSink {
 public:
  explicit CancelOnly(Console& console) : console_(console) {}
  void report(double, std::string_view) override {}
  bool cancelled() const override { return console_.cancelled(); }

 private:
  Console& console_;
};

class RecordVerb : public Verb {
 public:
  std::string name() const override { return "record"; }
  std::string summary() const override {
    return "Record a scan from the depth camera and the robot into a session, durable as it goes";
  }
  void configure(CLI::App& command) override {
    command.add_option("--camera", camera_, "openni2 (Kinect v1, Xtion, Orbbec), kinect2 or sim")
        ->required();
    command.add_option("--camera-id", cameraId_,
                       "Which camera: OpenNI2 URI or Kinect v2 serial (default: the first; "
                       "`headscan devices` lists them)");
    command
        .add_option("--robot", robot_,
                    "The robot's board: a serial device (/dev/ttyACM0), sim, or none")
        ->required();
    command.add_option("--out", out_, "Session directory to create (must not exist or be empty)")
        ->required();
    command.add_option("--frames", frames_,
                       "Stop after N frames from the camera (default: no limit)");
    command.add_option("--seconds", seconds_, "Stop after S seconds (default: no limit)");
    command.add_option("--rpm", rpm_, "Wheel speeds left,right in rpm (the paper: 13,16)")
        ->default_val("13,16");
    command
        .add_option("--queue", queue_, "Frames that may wait for the disk before one is dropped")
        ->default_val(60);
    command.add_option("--seed", seed_, "Simulator: random seed")->default_val(1);
    command.add_option("--scene", scene_, "Simulator: table or seated")->default_val("table");
  }

  int run(Console& console) override {
    recording::RecorderOptions o;
    parseRpm(o);
    if (frames_ < 0) throw InputError(std::string("--frames"), "must not be negative");
    if (!(seconds_ >= 0) || !std::isfinite(seconds_))
      throw InputError(std::string("--seconds"), "must be a non-negative number of seconds");
    o.max_frames = frames_;
    o.max_seconds = seconds_;
    if (queue_ < 1 || queue_ > 10000)
      throw InputError(std::string("--queue"), "must be 1 to 10000 frames");
    o.queue_frames = queue_;
    if (camera_ != "sim" && camera_ != "openni2" && camera_ != "kinect2")
      throw InputError(std::string("--camera"),
                       "unknown camera '" + camera_ + "' (openni2, kinect2 or sim)");
    if (robot_.empty())
      throw InputError(std::string("--robot"), "is empty (a device, sim or none)");
    if (robot_ != "sim" && robot_ != "none" && robot_.front() != '/')
      throw InputError(std::string("--robot"), "'" + robot_ +
                                                   "' is not a device path (/dev/ttyACM0), sim "
                                                   "or none");
    o.validate();
    // Refuse a used directory before opening any device.
    std::error_code ec;
    if (std::filesystem::exists(out_, ec) &&
        (!std::filesystem::is_directory(out_, ec) || !std::filesystem::is_empty(out_, ec)))
      throw InputError(out_, "exists and is not an empty directory; a new session needs one");

    // The board first: it answers (or not) in a second or two, preparing
    // the simulator takes longer.
    std::unique_ptr<RobotSource> robot;
    if (robot_ != "sim" && robot_ != "none") robot = recording::openRobotBoard(robot_);

    std::unique_ptr<recording::SimRig> rig;
    if (camera_ == "sim" || robot_ == "sim") {
      recording::SimRigOptions ro;
      ro.simulation.scene = sim::sceneKindFromString(scene_);
      ro.simulation.seed = seed_;
      ro.simulation.robot.left_rpm = o.left_rpm;
      ro.simulation.robot.right_rpm = o.right_rpm;
      // A time limit needs only that much of the loop; a frame limit may need
      // the whole loop, since a loaded machine renders fewer than 30 a second.
      if (seconds_ > 0) ro.simulation.duration_s = std::min(seconds_ + 2.0, 600.0);
      console.info("preparing the simulated scan ...");
      rig = std::make_unique<recording::SimRig>(ro);
    }

    std::unique_ptr<DepthSource> camera;
    if (camera_ == "sim") {
      camera = rig->camera();
      o.device = "sim-kinect2";
      o.camera_description = "simulated Kinect v2 (devices/sim), frames on their 30 Hz ticks";
      o.scene = rig->sceneJson();
    } else {
      cameras::CameraOptions co;
      co.device = cameraId_;
      camera = cameras::openCamera(camera_, co);
      o.device = camera_;
      o.camera_description = camera_ + (cameraId_.empty() ? "" : " " + cameraId_);
    }
    if (robot_ == "sim") robot = rig->robot();

    console.info("recording from " + o.camera_description + " (serial " + camera->serial() +
                 ") with " + (robot ? robot->describe() : std::string("no robot")) + " into " +
                 out_.string() + "; Ctrl-C stops and closes the session");
    recording::Recorder recorder(*camera, robot.get(), out_, o);
    CancelOnly cancel(console);
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    bool lineOpen = false;
    const auto show = [&](const recording::RecorderStatus& s) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "record: %d acknowledged, %d dropped, %d queued, %.1f frames/s, %zu IMU "
                    "samples, %zu gaps, %.1f s",
                    s.acknowledged, s.dropped, s.queued, s.frames_per_s, s.imu_samples, s.gaps,
                    s.elapsed_s);
      if (tty) {
        std::cerr << '\r' << line << "   " << std::flush;
        lineOpen = true;
      } else {
        console.info(line);  // one line a second in logs (and for tests reading the counters)
      }
    };
    const recording::RecordingResult r = recorder.run(Progress(&cancel), show, tty ? 0.25 : 1.0);
    // The final counters always, also for a scan shorter than one report
    // interval (20 frames take 0.7 s): they are what the session holds.
    show(r.status);
    if (lineOpen) std::cerr << '\n';

    nlohmann::json j = {{"session", std::filesystem::absolute(r.session).string()},
                        {"camera", o.camera_description},
                        {"serial", camera->serial()},
                        {"robot", robot_},
                        {"frames_captured", r.status.captured},
                        {"frames_acknowledged", r.status.acknowledged},
                        {"frames_dropped", r.status.dropped},
                        {"imu_samples", r.status.imu_samples},
                        {"odometry_samples", r.status.odometry_samples},
                        {"gaps", r.status.gaps},
                        {"duration_s", r.status.elapsed_s},
                        {"stop_reason", r.stop_reason},
                        {"complete", r.complete}};
    if (r.status.clock_offset_s) j["clock_offset_s"] = *r.status.clock_offset_s;
    if (!r.error.empty()) j["error"] = r.error;
    if (!r.robot_error.empty()) j["robot_error"] = r.robot_error;
    console.result(j);
    console.text("recorded " + std::to_string(r.status.acknowledged) + " frames (" +
                 std::to_string(r.status.dropped) + " dropped), " +
                 std::to_string(r.status.imu_samples) + " IMU samples, " +
                 std::to_string(r.status.gaps) + " gaps in " + fixed(r.status.elapsed_s, 1) +
                 " s into " + r.session.string() + " (" + r.stop_reason + ")");
    if (!r.robot_error.empty()) console.warn("the robot failed during the scan: " + r.robot_error);
    if (!r.error.empty()) {
      std::cerr << "headscan record: error: " << r.error << "; the session keeps "
                << r.status.acknowledged << " acknowledged frames ("
                << (r.complete ? "closed" : "not closed") << ")" << std::endl;
      return 1;
    }
    return r.stop_reason == "interrupted" ? 130 : 0;
  }

 private:
  void parseRpm(recording::RecorderOptions& o) const {
    std::istringstream in(rpm_);
    double l = 0, r = 0;
    char comma = 0;
    in >> l >> comma >> r;
    if (!in || comma != ',' || !std::isfinite(l) || !std::isfinite(r) || !in.eof())
      throw InputError(std::string("--rpm"),
                       "expected two wheel speeds like 13,16 (rpm), got '" + rpm_ + "'");
    o.left_rpm = l;
    o.right_rpm = r;
  }

  std::string camera_;
  std::string cameraId_;
  std::string robot_;
  std::filesystem::path out_;
  int frames_ = 0;
  double seconds_ = 0;
  std::string rpm_ = "13,16";
  int queue_ = 60;
  std::uint64_t seed_ = 1;
  std::string scene_ = "table";
};

}  // namespace

HEADSCAN_REGISTER_VERB(RecordVerb);

}  // namespace headscan::cli
