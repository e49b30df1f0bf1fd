#pragma once
// The composite sensor of the paper (an Arduino board with a gyroscope, an
// accelerometer and a compass) fixed to the camera, simulated from the
// robot's true motion. Samples carry their own timestamps at rate_hz (the
// IMU's clock, starting at t0_s, not aligned with the camera's frames).
//
// Models (docs/simulator.md gives each number and its source):
//  - gyroscope (L3G4200D class): white rate noise (noise density, deg/s/sqrt(Hz)),
//    a turn-on bias left after a static calibration, and a bias random walk;
//  - accelerometer (ADXL345 class): specific force = R^T (a - g) with white
//    noise and a constant 0 g offset;
//  - magnetometer (HMC5883L class): the local Earth field in the camera frame
//    plus a hard-iron offset and white noise.
// Per-sample white noise is density * sqrt(rate) (the angle random walk
// convention: integrating it gives density * sqrt(t) of angle).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "devices/sim/robot_sim.h"
#include "engine/session/session.h"

namespace headscan::sim {

struct ImuParams {
  double rate_hz = 100.0;  // the L3G4200D's lowest output data rate; >= 100 Hz
  double t0_s = 0.0037;    // first sample time: the IMU clock is not the camera's

  double gyro_noise_density_dps = 0.03;  // deg/s/sqrt(Hz), L3G4200D datasheet (typ.)
  double gyro_bias_sigma_dps = 0.1;      // residual turn-on bias after calibration, per axis
  double gyro_bias_rw_dps = 0.002;       // bias random walk, deg/s per sqrt(s) (assumed)
  std::optional<Eigen::Vector3d> gyro_bias_dps;  // a fixed bias instead of a random one (tests)

  double accel_noise_mg = 3.0;        // rms per sample at 100 Hz: ~0.75 LSB of 3.9 mg, ADXL345
  double accel_bias_sigma_mg = 40.0;  // 0 g offset, per axis (ADXL345 datasheet order)
  double gravity_mps2 = 9.80665;

  double mag_noise_ut = 0.2;                          // HMC5883L noise floor ~2 mGauss
  Eigen::Vector3d mag_hard_iron_ut{12.0, -7.0, 4.0};  // the board's own field, sensor frame
  // Local Earth field in the world frame (x east, y north, z up), microtesla:
  // about 53 uT total at ~69 deg inclination (Ottawa, where the paper was written).
  Eigen::Vector3d mag_field_world_ut{0.0, 19.0, -49.5};

  /// Every noise and bias zero: the sensor gives the true motion.
  static ImuParams ideal();
  nlohmann::json toJson() const;
  std::string validate() const;
};

struct ImuRun {
  std::vector<ImuSample> samples;
  Eigen::Vector3d gyro_bias0_radps = Eigen::Vector3d::Zero();  // drawn turn-on bias (truth)
};

/// Samples the sensor on the camera over [t0_s, trajectory duration]:
/// camera pose = base pose (trajectory) * mount. Deterministic for a seed.
/// @throws InputError when the parameters are invalid.
ImuRun simulateImu(const ImuParams& params, const RobotTrajectory& trajectory, const Pose& mount,
                   std::uint64_t seed);

}  // namespace headscan::sim
