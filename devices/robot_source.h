#pragma once
// The robot with its composite sensor as a recorder sees it: the Arduino board
// over USB serial, its emulation on a pseudo-terminal, or the simulator. Each
// streams IMU and odometry samples on the board's clock, takes drive commands,
// and reports the stretches of a stream it lost (a corrupted or dropped
// message, a stall, an unplug) as gaps instead of inventing samples.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/session/session.h"

namespace headscan {

/// A stretch of a stream with no samples because something went wrong.
struct StreamGap {
  std::string stream;  // "imu" or "odometry"
  double t_start = 0;  // seconds, board clock: the last good sample before the gap
  double t_end = 0;    // the first good sample after it (t_start when not yet resumed)
  std::string reason;  // "crc", "sequence", "stall", "disconnect", ...
};

/// What arrived since the previous poll.
struct RobotSamples {
  std::vector<ImuSample> imu;
  std::vector<OdometrySample> odometry;
  std::vector<StreamGap> gaps;
};

class RobotSource {
 public:
  virtual ~RobotSource() = default;
  /// One line for people: "Arduino Mega on /dev/ttyACM0, protocol 1, firmware 1.0".
  virtual std::string describe() const = 0;
  /// The manifest's `robot` object (wheel radius, track, ticks per turn, the
  /// circle, sensor height, T_base_camera), as fusion::RobotRig reads it.
  virtual nlohmann::json robotJson() const = 0;
  /// The manifest's `sensor` object (IMU rates, ranges).
  virtual nlohmann::json sensorJson() const = 0;
  /// Starts streaming and drives the wheels at these speeds (rpm).
  /// @throws InputError when the board refuses or does not answer.
  virtual void start(double left_rpm, double right_rpm) = 0;
  /// Stops the wheels and the streams (an orderly stop).
  virtual void stop() = 0;
  /// Halts the motors at once; never throws.
  virtual void emergencyStop() noexcept = 0;
  /// Everything received since the last call, without blocking. The board
  /// clock is the one ImuSample::t and OdometrySample::t are on.
  virtual RobotSamples poll() = 0;
  /// Board time now (seconds), as the host estimates it; a recorder uses it
  /// to measure the offset between the depth clock and the board clock.
  virtual double boardTimeNow() const = 0;
};

}  // namespace headscan
