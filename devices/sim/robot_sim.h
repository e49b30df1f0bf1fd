#pragma once
// The scanning robot of the paper, simulated: a two-wheel differential drive
// carrying a tripod with the camera and the composite sensor, circling the
// subject with its wheels held at 13 and 16 rpm by a PID speed loop.
//
// Physics runs at physics_rate_hz: each wheel is a first-order motor
// (time constant motor_tau_s) driven by the PID command plus white torque
// noise; the floor speed of a wheel is its rim speed times (1 - slip), slip
// a mean plus a first-order Gauss-Markov fluctuation per wheel; encoders
// count whole pulses of the wheel's own rotation (so slip is invisible to
// odometry, as on the real robot). The PID loop runs at control_rate_hz on
// the speed measured from encoder pulses, like the robot's Arduino.
// The floor is slightly uneven (a sum of two gentle waves), which pitches
// and rolls the robot and moves the camera up and down.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/core/camera.h"
#include "engine/robot/differential_drive.h"
#include "engine/session/session.h"

namespace headscan::sim {

struct FloorParams {
  double amplitude_m = 0.002;  // height of each wave (peak), metres
  double wavelength_m = 0.9;   // of the first wave; the second is 0.61 of it, rotated
  /// Height of the floor at (x, y) and its gradient.
  double height(double x, double y) const;
  Eigen::Vector2d gradient(double x, double y) const;
};

struct RobotParams {
  WheelGeometry wheels;    // radius, track, encoder pulses (engine/robot)
  double left_rpm = 13.0;  // inner wheel (the circle's centre is on the left)
  double right_rpm = 16.0;
  double physics_rate_hz = 1000.0;
  double control_rate_hz = 50.0;  // PID period 20 ms: ~9 pulses per period at 16 rpm
  double kp = 0.6;                // PID gains on wheel speed error (command in rad/s units)
  double ki = 4.0;
  double kd = 0.0;
  double motor_tau_s = 0.08;                    // first-order motor response
  double motor_noise_radps = 0.05;              // std of wheel speed disturbance per sqrt(s)
  double slip_mean = 0.01;                      // fraction of rim speed lost on the floor
  double slip_sigma = 0.004;                    // per-wheel slip fluctuation (std)
  double slip_corr_s = 0.5;                     // its correlation time
  double circle_radius_m = 1.0;                 // design radius (sets the start position)
  double start_angle_rad = 1.5707963267948966;  // starts at (0, R): facing the face (+y)
  FloorParams floor;

  nlohmann::json toJson() const;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The robot's state at one physics step.
struct RobotState {
  double t = 0;
  PlanarPose pose;        // true pose on the floor plane
  double left_angle = 0;  // wheel rotation, radians (what the encoder sees)
  double right_angle = 0;
  double left_radps = 0;  // wheel angular speed
  double right_radps = 0;
};

class RobotTrajectory {
 public:
  const RobotParams& params() const { return params_; }
  double duration() const { return states_.empty() ? 0.0 : states_.back().t; }
  const std::vector<RobotState>& states() const { return states_; }
  /// Encoder samples at the control rate (cumulative pulses).
  const std::vector<OdometrySample>& odometry() const { return odometry_; }

  /// The base pose T_world_base at time t (interpolated between physics
  /// steps), with the floor's height, pitch and roll. t is clamped to the run.
  Pose basePose(double t) const;
  PlanarPose planarPose(double t) const;

 private:
  friend RobotTrajectory simulateRobot(const RobotParams&, double, std::uint64_t);
  RobotParams params_;
  std::vector<RobotState> states_;
  std::vector<OdometrySample> odometry_;
};

/// Drives the robot for `duration_s` seconds from its start position.
/// Deterministic for a seed. @throws InputError when the parameters are invalid.
RobotTrajectory simulateRobot(const RobotParams& params, double duration_s, std::uint64_t seed);

/// The camera rig: where the tripod holds the camera relative to the base,
/// set so that at the start pose (on a flat floor) the camera, at
/// `sensor_height_m`, looks at `target`.
Pose cameraMount(const RobotParams& params, double sensor_height_m, const Eigen::Vector3d& target);

}  // namespace headscan::sim
