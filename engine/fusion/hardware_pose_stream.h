#pragma once
// The causal hardware pose, fed one sample at a time (a live scan).
//
// This is the one implementation of HardwarePoseMode::Causal: the batch
// HardwarePoseEstimator in that mode feeds its samples to a stream and
// keeps what it computed. A live scan keeps one stream and adds each
// sample as it arrives, instead of rebuilding the estimator on every sample
// so far for each frame (O(samples) a frame: 5 to 9 ms by the end of a
// loop). The stream holds the running state (the complementary filter, the
// accelerometer offset's running mean, the slip scale, the heading blend's
// forward filter, the integrated position); a query recomputes only the
// few samples whose value a later sample can still change: the IMU samples
// past the last encoder sample and the encoder samples past the last IMU
// sample, which are interpolated against the last sample there is. Until
// the start-up calibrations are settled (the robot has moved, the
// standstill's gyro samples and the compass's first 0.3 s are in) each new
// sample restarts the state from the stored samples, which is short.
//
// So after any sequence of addImu / addOdometry calls, poseAt(t) equals
// HardwarePoseEstimator(manifest, imu so far, odometry so far, options in
// mode Causal).poseAt(t) to the last bit, whatever the order in which the
// two streams' samples were added (tests/engine/fusion/
// hardware_pose_stream_test.cpp checks it).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/fusion/hardware_pose.h"

namespace headscan::fusion {

namespace detail {
struct ErrorModel;
struct CausalSigmaTrack;
}  // namespace detail

class HardwarePoseStream {
 public:
  /// `options.mode` is ignored: the stream is causal.
  /// @throws InputError when the manifest's robot fields are malformed.
  explicit HardwarePoseStream(const SessionManifest& manifest,
                              const HardwarePoseOptions& options = {});

  /// One IMU sample (board clock). @throws InputError ("imu stream") when
  /// its time is before the previous sample's.
  void addImu(const ImuSample& sample);
  /// One encoder sample (board clock). @throws InputError ("odometry
  /// stream") when its time is before the previous sample's.
  void addOdometry(const OdometrySample& sample);
  /// Both streams at once (their times must not decrease; not checked):
  /// one start instead of one per sample.
  void assign(std::vector<ImuSample> imu, std::vector<OdometrySample> odometry);

  /// The causal pose at depth-clock time `t_frame` from the samples so far;
  /// nothing when no pose is available (see HardwarePoseEstimator::poseAt).
  /// Not safe to call from two threads at once on one stream: it appends
  /// its provisional tail to the running state and drops it again.
  std::optional<Pose> poseAt(double t_frame) const;
  /// 1-sigma per world axis of poseAt(t_frame)'s error, causal: the
  /// estimator's absolute error model fed with what the running
  /// calibrations know at that time (the tilt after the driving so far, the
  /// slip scale's error integrated over the travel and the wheels' heading
  /// change so far); nothing when poseAt gives nothing. Equals the batch
  /// estimator's sigmaAt in Causal mode on the samples so far.
  std::optional<PoseSigma> sigmaAt(double t_frame) const;
  /// The motion between two depth-clock times and its 1-sigma (the
  /// estimator's motion error model with the running scale's sigma), as
  /// HardwarePoseEstimator::motionBetween in Causal mode on the samples so
  /// far; nothing when either pose is unavailable.
  std::optional<HardwareMotion> motionBetween(double t0_frame, double t1_frame) const;
  /// The pose at `t_frame` with its absolute sigma and, when `t_prev_frame`
  /// is given, the motion's sigma since then: what a live scan gives
  /// KinectFusion::processFrame each frame, from one pass over the
  /// provisional tail instead of three.
  struct FrameHardware {
    std::optional<Pose> pose;
    std::optional<PoseSigma> sigma;         // absolute (sigmaAt)
    std::optional<PoseSigma> motion_sigma;  // since t_prev_frame (motionBetween)
  };
  FrameHardware frameAt(double t_frame, std::optional<double> t_prev_frame) const;

  std::size_t imuCount() const { return imu_.size(); }
  std::size_t odometryCount() const { return odo_.size(); }
  /// True when the calibrated running state is in use (odometry, at least
  /// two IMU samples, use_imu); otherwise poseAt builds the estimator's
  /// uncalibrated form on the samples so far, as the estimator does.
  bool running() const { return running_; }
  /// True once the start-up calibrations are settled (no more restarts).
  bool settled() const { return settled_; }

  /// Everything HardwarePoseEstimator keeps in Causal mode, for all samples
  /// so far (empty unless running()).
  struct State {
    std::vector<double> attitude_t;              // IMU sample times
    std::vector<Eigen::Quaterniond> attitude;    // R_world_camera, heading-corrected
    std::vector<double> base_t;                  // encoder sample times
    std::vector<Eigen::Vector3d> base_position;  // base origin, world
    std::vector<double> base_distance;           // floor distance travelled (scaled)
    HardwareCalibration calibration;
    double driven_s = 0;     // seconds of driving the accelerometer offset was learnt over
    double scale_sigma = 0;  // 1-sigma of the last slip scale (0 before the robot moved)
    /// The running calibrations' sigmas at each encoder sample (the causal sigmas).
    std::shared_ptr<const detail::CausalSigmaTrack> sigma_track;
  };
  /// The State, moved out: the stream is left empty (no samples), as after
  /// construction. What the batch estimator takes.
  State takeState();

 private:
  struct Base {
    double t;
    Eigen::Vector3d position;
    double distance;
  };
  void restart();
  void appendOdometryTerms(std::size_t j);
  void advance();
  // One step of each stage, for settled and provisional values alike.
  void stepImu(std::size_t i);
  void stepHeading(std::size_t j) const;
  void stepCorrection(std::size_t i) const;
  void stepPosition(std::size_t j) const;
  // Provisional values appended / dropped round a query.
  void materialise() const;
  void drop() const;
  Eigen::Quaterniond rawAttitudeAt(double t) const;
  Eigen::Quaterniond attitudeAt(double t) const;
  double headingSigmaAt(double t) const;
  // Between materialise() and drop().
  std::optional<Pose> poseAtMaterialised(double t) const;
  double distanceAtMaterialised(double t) const;
  PoseSigma sigmaAtMaterialised(double t) const;
  std::optional<HardwareMotion> motionMaterialised(double t0_frame, double t1_frame) const;

  SessionManifest manifest_;
  HardwarePoseOptions options_;
  bool robot_ = false;  // the manifest has a robot (else no pose, as the estimator)
  RobotRig rig_;
  std::vector<ImuSample> imu_;
  std::vector<OdometrySample> odo_;

  // The start-up calibration (restart()).
  bool running_ = false, settled_ = false, corrections_ = false;
  double g_ = 9.80665, mpt_ = 0, sigma_b_ = 0, T0_ = 0, t_still_end_ = 0, prior_info_ = 0;
  double standstill_s_ = 0;
  std::size_t j0_ = 0;
  Eigen::Matrix3d Rm_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d up_c_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d gyro_bias0_ = Eigen::Vector3d::Zero(), hard_iron_ = Eigen::Vector3d::Zero();
  std::string hard_iron_source_ = "none";
  std::optional<OrientationFilter> filter_;
  // Settled for every sample in.
  Eigen::Vector3d res_sum_ = Eigen::Vector3d::Zero(), bias_ = Eigen::Vector3d::Zero();
  double res_t_ = 0;
  std::vector<double> imu_t_;
  std::vector<Eigen::Quaterniond> raw_;  // filter attitudes
  std::vector<double> odo_t_, dist_, psi_odo_;
  // Settled prefixes; materialise() appends the provisional rest.
  mutable std::vector<double> psi_imu_, psi_w_, lp_, wheel_w_, corr_;
  mutable std::vector<Eigen::Quaterniond> att_;  // heading-corrected attitudes
  mutable std::vector<Base> base_;
  mutable double s_run_ = 1.0, scale_ = 1.0, scale_sigma_ = 0, travelled_ = 0;
  mutable double along_sigma_ = 0, wheel_heading_sigma_ = 0;
  mutable Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  // The causal sigmas' inputs, one entry per position step (as base_).
  std::shared_ptr<detail::ErrorModel> model_;
  mutable std::shared_ptr<detail::CausalSigmaTrack> track_;
  // The settled sizes and running values while a provisional tail is in.
  mutable std::size_t kept_psi_ = 0, kept_att_ = 0, kept_base_ = 0;
  mutable double kept_s_run_ = 1.0, kept_scale_ = 1.0, kept_scale_sigma_ = 0, kept_travelled_ = 0;
  mutable double kept_along_sigma_ = 0, kept_wheel_heading_sigma_ = 0;
  mutable Eigen::Vector3d kept_p_ = Eigen::Vector3d::Zero();
};

}  // namespace headscan::fusion
