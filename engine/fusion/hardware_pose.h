#pragma once
// The hardware pose of Zhang et al. (sec. 3.2): camera orientation from the
// composite sensor (gyroscope, accelerometer tilt, compass heading) by a
// complementary filter with gyro-bias estimation (Mahony, Hamel & Pflimlin
// 2008, "Nonlinear complementary filters on the special orthogonal group"),
// position from wheel odometry (dead reckoning along the robot's path,
// engine/robot), both time-aligned to each depth frame by interpolation.

#include <optional>
#include <string>
#include <vector>

#include "engine/core/camera.h"
#include "engine/robot/differential_drive.h"
#include "engine/session/session.h"

namespace headscan::fusion {

/// The robot and its sensor mount, as the session manifest's `robot` object
/// gives them (the simulator and a live recorder write the same fields):
/// wheel_radius_m, track_m, ticks_per_rev; circle_radius_m and start_angle_rad
/// (the start on a circle round the world origin, heading along the tangent,
/// centre on the left); sensor_height_m; T_base_camera (4 x 4 rows).
struct RobotRig {
  WheelGeometry wheels;
  double circle_radius_m = 1.0;
  double start_angle_rad = -M_PI / 2;
  double sensor_height_m = 1.0;
  Pose T_base_camera = Pose::Identity();

  PlanarPose startPose() const;
  /// @throws InputError naming `source` and the missing or malformed field.
  static RobotRig fromJson(const nlohmann::json& robot, const std::string& source);
};

struct OrientationFilterParams {
  double kp_accel = 1.0;  // rad/s per unit error: tilt correction from gravity
  double kp_mag = 1.0;    // heading correction from the compass
  double ki_bias = 0.1;   // gyro bias estimation
  bool use_mag = true;
};

/// Mahony's explicit complementary filter on SO(3); the state is
/// R_world_sensor (the camera frame carries the sensor) and the gyro bias.
class OrientationFilter {
 public:
  OrientationFilter(const Eigen::Matrix3d& R0, const OrientationFilterParams& params,
                    const Eigen::Vector3d& mag_field_world, const Eigen::Vector3d& hard_iron);
  /// Integrates one sample over `dt` seconds (dt <= 0: corrections only).
  void update(const ImuSample& s, double dt);
  const Eigen::Matrix3d& orientation() const { return R_; }
  const Eigen::Vector3d& gyroBias() const { return bias_; }

 private:
  Eigen::Matrix3d R_;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  OrientationFilterParams params_;
  Eigen::Vector3d mag_ref_h_;  // horizontal unit direction of the field, world
  Eigen::Vector3d hard_iron_;
  bool have_mag_ref_;
};

struct HardwarePoseOptions {
  bool use_imu = true;       // orientation from the IMU filter (else odometry heading + mount)
  bool use_odometry = true;  // without odometry there is no hardware pose
  OrientationFilterParams filter;
};

/// Hardware T_world_camera for any time of the session, from its IMU and
/// odometry samples (times on the IMU clock; frame times are shifted by the
/// manifest's clock_offset_s = depth clock minus IMU clock).
class HardwarePoseEstimator {
 public:
  /// @throws InputError when the manifest's robot fields are malformed.
  HardwarePoseEstimator(const SessionManifest& manifest, const std::vector<ImuSample>& imu,
                        const std::vector<OdometrySample>& odometry,
                        const HardwarePoseOptions& options = {});

  /// False when the session has no odometry (a TUM sequence, a hand-held scan).
  bool available() const { return available_; }
  /// The pose at depth-clock time `t_frame`, interpolated between samples;
  /// nothing when unavailable or `t_frame` is outside the recorded samples.
  std::optional<Pose> poseAt(double t_frame) const;

 private:
  struct Sample {
    double t;
    PlanarPose base;
  };
  struct Attitude {
    double t;
    Eigen::Quaterniond q;
  };
  RobotRig rig_;
  double clock_offset_s_ = 0;
  bool available_ = false;
  bool use_imu_ = false;
  std::vector<Sample> base_;
  std::vector<Attitude> attitude_;
};

/// The camera pose of a base pose on a flat floor.
Pose cameraPoseOfBase(const RobotRig& rig, const PlanarPose& base);

}  // namespace headscan::fusion
