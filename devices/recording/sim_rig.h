#pragma once
// The simulator as live devices, for `headscan record --camera sim --robot
// sim` and for testing the recorder: one simulated scan (devices/sim) seen
// through a DepthSource that delivers its 30 Hz frames in real time, and a
// RobotSource that releases the IMU and encoder samples as the run's clock
// passes them, on a board clock of its own, with injectable dropouts.
//
// Both run on one clock that starts when the robot starts or the first frame
// is asked for. Like a live camera, the simulated one does not queue frames:
// when the consumer (or the renderer, on a loaded machine) falls behind, the
// frames whose tick passed are skipped.

#include <chrono>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "devices/depth_source.h"
#include "devices/robot_source.h"
#include "devices/sim/simulator.h"

namespace headscan::recording {

/// A stretch of the simulated run in which a stream's samples are lost.
struct SimDropout {
  std::string stream;    // "imu" or "odometry"
  double t_start_s = 0;  // run time (the camera's clock), seconds
  double t_end_s = 0;
  std::string reason = "injected";
};

struct SimRigOptions {
  /// The scan; `frames` is ignored (every 30 Hz tick is available) and
  /// `duration_s`, when unset, is one loop plus the overlap.
  sim::SimulationOptions simulation;
  /// The board's clock runs this far ahead of the camera's (seconds): the
  /// true clock_offset_s (depth minus board) is minus this.
  double board_clock_ahead_s = 1000.25;
  std::vector<SimDropout> dropouts;
};

class SimRig {
 public:
  /// Loads the subject and prepares the run. @throws InputError for bad options.
  explicit SimRig(const SimRigOptions& options, const Progress& progress = Progress());
  ~SimRig();
  SimRig(const SimRig&) = delete;
  SimRig& operator=(const SimRig&) = delete;

  /// The camera and the robot; each refers to this rig, which must outlive them.
  std::unique_ptr<DepthSource> camera();
  std::unique_ptr<RobotSource> robot();

  const sim::ScanSimulation& simulation() const { return *sim_; }
  /// The manifest's `scene` object (where the subject is, so fusion places its volume).
  nlohmann::json sceneJson() const;
  /// The true depth-clock-minus-board-clock offset, for tests of its measurement.
  double trueClockOffset() const { return -options_.board_clock_ahead_s; }

  /// Seconds of the run so far (starts the clock at the first call).
  double runTime();
  /// Seconds of the run without starting the clock (0 before it started).
  double runTimeIfStarted() const;
  const SimRigOptions& options() const { return options_; }

 private:
  SimRigOptions options_;
  std::unique_ptr<sim::ScanSimulation> sim_;
  mutable std::mutex clockMutex_;
  std::optional<std::chrono::steady_clock::time_point> start_;
};

}  // namespace headscan::recording
