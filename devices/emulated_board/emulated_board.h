#pragma once
// The robot's Arduino board emulated on a pseudo-terminal (openpty), so the
// host driver (devices/arduino) is exercised through a real serial device
// node. It speaks the board protocol of docs/hardware.md in real time: the
// wheels and the encoders come from the simulator's robot (devices/sim
// robot_sim.h, its PID loop and slip), the gyroscope, accelerometer and
// compass from its IMU model (imu_sim.h), quantised to the counts of the
// GY-80's chips; it keeps the firmware's heartbeat watchdog; and it injects
// faults on command: corrupted bytes, dropped frames, a stalled stream, an
// unplug and replug (a new pty behind the same symlink), another protocol
// version. Everything it generated is kept, so a test can compare what the
// host received with what was sent.
//
// Motion is simulated ahead for `run_s` seconds per pair of wheel speeds;
// a Start at the same speeds after a halt continues that run where it
// stopped, other speeds begin a new run from the start pose (ticks stay
// cumulative). When halted (emergency stop, watchdog, end of the run) the
// streams go on with the robot standing still: zero rate, gravity and the
// Earth field at the pose where it stopped, without noise.
// Speeds the simulator cannot drive (equal ones, a straight line, or
// outside (0, 200] rpm) are answered with Ack "bad payload", where the real
// firmware would drive them.

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "devices/sim/imu_sim.h"
#include "devices/sim/robot_sim.h"
#include "engine/session/session.h"

namespace headscan::emulated {

struct EmulatedBoardOptions {
  /// A symlink the board keeps pointing at its current pty ("" = none); the
  /// host opens this path, and finds the board again after a replug.
  std::string link_path;
  int protocol_version = 1;  // what the Hello announces (another value: a foreign board)
  std::string board_id = "EMU-0001";
  double watchdog_s = 0.25;  // motors halt when no valid frame arrived from the host for this long
  double run_s = 60.0;       // seconds of motion simulated ahead per pair of speeds
  std::uint64_t seed = 1;
  bool reset_on_reconnect = false;  // a replug reboots the board (clock, counters, ticks restart)
  sim::RobotParams robot;           // wheel geometry, PID, slip; the speeds come from Start
  sim::ImuParams imu;
  double sensor_height_m = 1.0;
  /// Rotation from the board's axes to the camera frame (as the host's SerialRobotOptions).
  Eigen::Matrix3d R_camera_board = Eigen::Matrix3d::Identity();
};

/// One time the motors stopped.
struct MotorHalt {
  std::chrono::steady_clock::time_point at;         // when the emulator halted them
  std::chrono::steady_clock::time_point last_host;  // the last valid frame from the host before it
  std::string reason;  // "watchdog", "emergency-stop", "stop", "end-of-run"
};

/// A sample as generated, in SI units as the host decodes it (raw counts times
/// the scales of the Hello), on the board clock; `delivered` is false when a
/// fault dropped or corrupted its frame.
struct SentImu {
  ImuSample sample;
  bool delivered = true;
};
struct SentOdometry {
  OdometrySample sample;
  bool delivered = true;
};

class EmulatedBoard {
 public:
  /// Opens the pty, points the symlink at it and starts the board's thread.
  /// @throws InputError when the options are invalid or no pty can be opened.
  explicit EmulatedBoard(const EmulatedBoardOptions& options = {});
  ~EmulatedBoard();
  EmulatedBoard(const EmulatedBoard&) = delete;
  EmulatedBoard& operator=(const EmulatedBoard&) = delete;

  /// The path a host opens: the symlink when there is one, else the pty's slave.
  std::string devicePath() const;
  /// The current pty's slave (/dev/pts/N); changes at each replug.
  std::string slavePath() const;

  // ---- faults (take effect from the board's next frames) ----
  /// Flips one random byte in each of the next `frames` frames sent.
  void corruptFrames(int frames);
  /// Drops the next `frames` IMU or odometry frames (their sequence numbers are used up).
  void dropFrames(int frames);
  /// Sends nothing for `seconds` (samples generated meanwhile are lost).
  void stall(double seconds);
  /// Unplugs (closes the pty, removes the symlink) for `seconds`, then plugs
  /// a new pty in behind the same symlink.
  void disconnect(double seconds);
  /// What the next Hello announces.
  void setProtocolVersion(int version);

  // ---- what happened ----
  bool motorsRunning() const;
  std::vector<MotorHalt> halts() const;
  std::vector<SentImu> sentImu() const;
  std::vector<SentOdometry> sentOdometry() const;
  int connections() const;  // ptys opened so far (1 + replugs)
  /// Frames received from the host, by type (index = message type byte).
  std::uint64_t received(std::uint8_t type) const;
  std::uint64_t rxErrors() const;  // corrupted frames received from the host

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace headscan::emulated
