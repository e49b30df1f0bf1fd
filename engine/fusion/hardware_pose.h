#pragma once
// The hardware pose of Zhang et al. (sec. 3.2): camera orientation from the
// composite sensor (gyroscope, accelerometer tilt, compass heading) by a
// complementary filter with gyro-bias estimation (Mahony, Hamel & Pflimlin
// 2008, "Nonlinear complementary filters on the special orthogonal group"),
// position from wheel odometry along the IMU's heading, both time-aligned to
// each depth frame by interpolation.
//
// What a real robot knows is used to calibrate the sensors from the scan
// itself (docs/fusion.md, "Hardware pose", gives the figures):
//  - the gyro bias from a standstill before the robot drives, when the
//    session has one (the encoders do not move);
//  - the accelerometer's 0 g offset from the known mount on a flat floor: the
//    true gravity direction in the camera frame is R_mount^T z up to the
//    floor's waves, and over a loop a floor tilt turns with the heading while
//    the offset stays in the sensor frame, so the mean residual is the offset;
//  - the wheel-slip scale from the loop: the odometry's heading change
//    (wheel difference / track) against the IMU's (gyro and compass), both
//    shortened alike by a slip both wheels share;
//  - the compass's hard-iron offset, from the manifest when recorded there,
//    else the centre of the circle the horizontal field draws over the loop.
// The position integrates the scaled wheel distance along the base's full
// 3-D forward axis (so the floor's slope gives the height) and carries the
// tripod by the IMU's tilt (the lever arm of a 1.2 m tripod on a 1 degree
// slope is 2 cm).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/camera.h"
#include "engine/fusion/pose_blend.h"
#include "engine/robot/differential_drive.h"
#include "engine/session/session.h"

namespace headscan::fusion {

namespace detail {
struct ErrorModel;        // hardware_pose_detail.h
struct CausalSigmaTrack;  // hardware_pose_detail.h
}  // namespace detail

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
  /// `accel_bias` (m/s^2, sensor frame) is taken off the accelerometer.
  void update(const ImuSample& s, double dt,
              const Eigen::Vector3d& accel_bias = Eigen::Vector3d::Zero());
  const Eigen::Matrix3d& orientation() const { return R_; }
  const Eigen::Vector3d& gyroBias() const { return bias_; }
  void setGyroBias(const Eigen::Vector3d& b) { bias_ = b; }

 private:
  Eigen::Matrix3d R_;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  OrientationFilterParams params_;
  Eigen::Vector3d mag_ref_h_;  // horizontal unit direction of the field, world
  Eigen::Vector3d hard_iron_;
  bool have_mag_ref_;
};

enum class HardwarePoseMode {
  /// The first version, kept for comparison: raw accelerometer, odometry
  /// dead reckoning (heading from the wheels), flat-floor lever arm.
  Legacy,
  /// Causal: the pose at time t uses only samples up to t (a live scan); the
  /// calibrations are running estimates with priors. Computed by
  /// HardwarePoseStream, which a live scan feeds sample by sample.
  Causal,
  /// Two passes (for `reconstruct`): the calibrations from the whole
  /// session first, then the poses.
  Offline,
};
std::string toString(HardwarePoseMode mode);
/// "legacy", "causal", "offline". @throws InputError naming the value.
HardwarePoseMode hardwarePoseModeFromString(const std::string& name);

/// The up direction (unit, camera frame) the camera measured at a frame
/// time (depth clock, seconds).
struct CameraUpSample {
  double t = 0;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

struct HardwarePoseOptions {
  bool use_imu = true;       // orientation from the IMU filter (else odometry heading + mount)
  bool use_odometry = true;  // without odometry there is no hardware pose
  HardwarePoseMode mode = HardwarePoseMode::Offline;
  OrientationFilterParams filter;
  /// Shortest standstill (no encoder pulse) at the start that calibrates the gyro bias.
  double min_standstill_s = 0.5;
  /// Prior sigma of the accelerometer offset per axis when the manifest does
  /// not give one (sensor.imu.accel.bias_sigma_mg), milli-g.
  double accel_bias_prior_mg = 40.0;
  /// Prior sigma of the wheel-distance scale (1 - slip): a few percent.
  double odometry_scale_prior = 0.02;
  /// Heading: the odometry's (scaled) heading corrected towards the IMU's
  /// with this time constant, seconds (0: the IMU's alone). The compass's
  /// error turns with the heading (a tilt error leaks the vertical field),
  /// the wheels' is a slow random walk: each fills the other's gap.
  double heading_odometry_tau_s = 100.0;
  /// The up direction in the camera frame as the camera itself measured it
  /// at some frame times (the level support's normal, measureCameraUp in
  /// support_plane.h). With at least `min_camera_up_samples` of them the
  /// offline accelerometer offset is the mean, over those times, of the
  /// accelerometer (averaged over `camera_up_window_s` round each) minus
  /// g times the measured up, instead of the residual against the mount's
  /// flat-floor up: a floor shaped like a bowl or a dome inside the circle
  /// leans the robot by the same angle all round the loop, which the
  /// flat-floor calibration takes for an offset (0.3 degree of camera pitch
  /// on the simulator's floor). Offline mode only.
  std::vector<CameraUpSample> camera_up;
  int min_camera_up_samples = 8;
  double camera_up_window_s = 0.5;
};

/// What the estimator calibrated from the session (all in the sensor or
/// robot frames, SI units).
struct HardwareCalibration {
  double standstill_s = 0;  // length of the standstill at the start (0: none)
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();  // at the start (standstill) or 0
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();  // final estimate
  double odometry_scale = 1.0;  // true floor distance / encoder distance (final)
  Eigen::Vector3d hard_iron_ut = Eigen::Vector3d::Zero();
  std::string hard_iron_source;  // "manifest", "loop" (circle fit) or "none"
  double turns = 0;              // loops the session covers (odometry heading / 2 pi)
  /// What the accelerometer offset was calibrated against: "flat floor"
  /// (the mount's up) or "camera up" (HardwarePoseOptions::camera_up).
  std::string accel_offset_source = "flat floor";
  int camera_up_samples = 0;  // the camera-up samples the offset used
  /// RMS over those samples of the angle between the offset-corrected
  /// accelerometer and the camera's up, radians (noise of both).
  double camera_up_residual_rad = 0;
};

/// Hardware motion between two frame times: `delta` = T_wc(t0)^-1 T_wc(t1)
/// (the second camera in the first camera's frame) and the 1-sigma of its
/// error per WORLD axis at the first camera: rotation (radians) and camera
/// centre position (metres). The error model (documented in docs/fusion.md)
/// is gyro angle random walk and residual bias over the interval, encoder
/// quantisation, slip fluctuation and scale uncertainty over the distance,
/// and the tilt error carried by the tripod's lever arm; its calibration
/// (error / sigma about 1) is measured by bench_hwpose.
struct HardwareMotion {
  Pose delta = Pose::Identity();
  PoseSigma sigma;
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
  /// 1-sigma of poseAt's error per world axis (drift since the start: the
  /// start pose itself is taken as exact, the session's world frame).
  std::optional<PoseSigma> sigmaAt(double t_frame) const;
  /// The motion between two depth-clock times and its uncertainty (for ICP's
  /// prior and for blending); nothing when either pose is unavailable.
  std::optional<HardwareMotion> motionBetween(double t0_frame, double t1_frame) const;

  const HardwareCalibration& calibration() const { return calibration_; }
  HardwarePoseMode mode() const { return mode_; }

 private:
  struct Sample {
    double t;
    PlanarPose base;           // legacy: the dead-reckoned planar pose
    Eigen::Vector3d position;  // base origin, world (calibrated modes)
    double distance;           // floor distance travelled since the start (scaled)
  };
  struct Attitude {
    double t;
    Eigen::Quaterniond q;  // R_world_camera
  };
  void buildLegacy(const SessionManifest& manifest, const std::vector<ImuSample>& imu,
                   const std::vector<OdometrySample>& odometry, const HardwarePoseOptions& o);
  void buildCalibrated(const SessionManifest& manifest, const std::vector<ImuSample>& imu,
                       const std::vector<OdometrySample>& odometry, const HardwarePoseOptions& o);
  // Causal mode: HardwarePoseStream (hardware_pose_stream.h) over the session.
  void buildCausal(const SessionManifest& manifest, const std::vector<ImuSample>& imu,
                   const std::vector<OdometrySample>& odometry, const HardwarePoseOptions& o);
  std::optional<Eigen::Quaterniond> attitudeAt(double t) const;
  double distanceAt(double t) const;

  RobotRig rig_;
  HardwarePoseMode mode_ = HardwarePoseMode::Offline;
  double clock_offset_s_ = 0;
  bool available_ = false;
  bool use_imu_ = false;
  bool planar_ = true;  // legacy: planar dead reckoning, flat-floor lever arm
  std::vector<Sample> base_;
  std::vector<Attitude> attitude_;
  HardwareCalibration calibration_;
  // Error model (see HardwareMotion), from the manifest's sensor fields or
  // datasheet defaults (detail::errorModel), and the calibrations' sigmas.
  std::shared_ptr<const detail::ErrorModel> model_;
  double tilt_sigma_rad_ = 0;
  double heading_sigma_rad_ = 0;
  double scale_sigma_ = 0;
  // Causal mode: the running calibrations' sigmas over time (the stream's).
  std::shared_ptr<const detail::CausalSigmaTrack> causal_sigma_;
};

/// The camera pose of a base pose on a flat floor.
Pose cameraPoseOfBase(const RobotRig& rig, const PlanarPose& base);

}  // namespace headscan::fusion
