#include "engine/fusion/hardware_pose_stream.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/fusion/hardware_pose_detail.h"

namespace headscan::fusion {
namespace {

// Index of the first time >= t in the first n entries of sorted `times`.
std::size_t firstAtOrAfter(const std::vector<double>& times, std::size_t n, double t) {
  return std::size_t(std::lower_bound(times.begin(), times.begin() + std::ptrdiff_t(n), t) -
                     times.begin());
}

}  // namespace

HardwarePoseStream::HardwarePoseStream(const SessionManifest& manifest,
                                       const HardwarePoseOptions& options)
    : manifest_(manifest), options_(options) {
  options_.mode = HardwarePoseMode::Causal;
  robot_ = manifest.robot.is_object() && !manifest.robot.empty();
  if (robot_) {
    rig_ = RobotRig::fromJson(manifest.robot, "manifest.json robot");
    model_ = std::make_shared<detail::ErrorModel>(detail::errorModel(manifest, rig_, options_));
  }
  track_ = std::make_shared<detail::CausalSigmaTrack>();
}

void HardwarePoseStream::addImu(const ImuSample& sample) {
  if (!imu_.empty() && !(sample.t >= imu_.back().t))
    throw InputError(std::string("imu stream"), "sample times must not decrease (sample " +
                                                    std::to_string(imu_.size() + 1) + ")");
  imu_.push_back(sample);
  if (!settled_) return restart();
  stepImu(imu_.size() - 1);
  advance();
}

void HardwarePoseStream::addOdometry(const OdometrySample& sample) {
  if (!odo_.empty() && !(sample.t >= odo_.back().t))
    throw InputError(std::string("odometry stream"), "sample times must not decrease (sample " +
                                                         std::to_string(odo_.size() + 1) + ")");
  odo_.push_back(sample);
  if (!settled_) return restart();
  appendOdometryTerms(odo_.size() - 1);
  advance();
}

void HardwarePoseStream::assign(std::vector<ImuSample> imu, std::vector<OdometrySample> odometry) {
  imu_ = std::move(imu);
  odo_ = std::move(odometry);
  restart();
}

void HardwarePoseStream::restart() {
  const HardwarePoseOptions& o = options_;
  const std::size_t no = odo_.size(), ni = imu_.size();
  settled_ = false;
  running_ = robot_ && o.use_odometry && o.use_imu && no >= 2 && ni >= 2;
  res_sum_ = bias_ = Eigen::Vector3d::Zero();
  res_t_ = 0;
  imu_t_.clear();
  raw_.clear();
  odo_t_.clear();
  dist_.clear();
  psi_odo_.clear();
  psi_imu_.clear();
  psi_w_.clear();
  lp_.clear();
  wheel_w_.clear();
  corr_.clear();
  att_.clear();
  base_.clear();
  s_run_ = scale_ = 1.0;
  scale_sigma_ = travelled_ = 0;
  along_sigma_ = wheel_heading_sigma_ = 0;
  track_->clear();
  if (!running_) return;
  // One allocation each (a loop is 13,000 IMU samples: growing by doubling
  // and the page faults cost more than the filter).
  imu_t_.reserve(ni);
  raw_.reserve(ni);
  att_.reserve(ni);
  for (auto* v : {&odo_t_, &dist_, &psi_odo_, &psi_imu_, &psi_w_, &lp_, &wheel_w_, &corr_})
    v->reserve(no);
  base_.reserve(no);
  track_->reserve(no);

  Rm_ = rig_.T_base_camera.linear();
  // Up in the camera frame on a flat floor: the mount's, whatever the heading.
  up_c_ = Rm_.transpose() * Eigen::Vector3d::UnitZ();
  const nlohmann::json& sen = manifest_.sensor;
  g_ = detail::manifestNumber(sen, {"imu", "accel", "gravity_mps2"}, 9.80665);
  mpt_ = rig_.wheels.metresPerTick();
  const std::size_t moving = detail::firstMovingSample(odo_);
  j0_ = moving - 1;
  t_still_end_ = odo_[moving - 1].t;
  standstill_s_ = 0;
  gyro_bias0_ =
      detail::standstillGyroBias(imu_, odo_[0].t, t_still_end_, o.min_standstill_s, &standstill_s_);
  // The accelerometer offset: the running mean of the residual against
  // gravity on the flat floor over what has been driven, shrunk towards the
  // prior by the floor's own tilt.
  sigma_b_ = detail::manifestNumber(sen, {"imu", "accel", "bias_sigma_mg"}, o.accel_bias_prior_mg) *
             9.80665e-3;
  T0_ = detail::accelPriorSeconds(sigma_b_, g_);
  track_->sigma_b = sigma_b_;
  track_->T0 = T0_;
  track_->g = g_;
  track_->t_still_end = t_still_end_;
  // The compass: the manifest's calibration (a causal estimate has no loop
  // to fit the hard iron on); the field from the first 0.3 s when not given.
  hard_iron_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d field_world = Eigen::Vector3d::Zero();
  hard_iron_source_ = detail::manifestCompass(sen, &hard_iron_, &field_world) ? "manifest" : "none";
  // Start orientation: the rig's, level until the offset is known.
  const Eigen::Matrix3d R0 = cameraPoseOfBase(rig_, rig_.startPose()).linear();
  Eigen::Vector3d m0 = Eigen::Vector3d::Zero();
  int n0 = 0;
  for (const ImuSample& s : imu_) {
    if (s.t > imu_.front().t + 0.3) break;
    m0 += s.mag;
    ++n0;
  }
  m0 /= n0;
  if (field_world.norm() < 1e-9) field_world = R0 * (m0 - hard_iron_);
  filter_.emplace(R0, o.filter, field_world, hard_iron_);
  filter_->setGyroBias(gyro_bias0_);
  prior_info_ = 1.0 / (o.odometry_scale_prior * o.odometry_scale_prior);
  corrections_ = o.heading_odometry_tau_s > 0 && no > 2;
  // From here on nothing above can change: the robot has moved (the
  // standstill is over), its gyro samples and the compass's 0.3 s are in,
  // and the heading correction is on (or never will be).
  settled_ = moving < no && imu_.back().t >= t_still_end_ - 0.02 &&
             imu_.back().t > imu_.front().t + 0.3 &&
             (corrections_ || !(o.heading_odometry_tau_s > 0));

  for (std::size_t i = 0; i < ni; ++i)
    stepImu(i);
  for (std::size_t j = 0; j < no; ++j)
    appendOdometryTerms(j);
  const PlanarPose start = rig_.startPose();
  p_ = Eigen::Vector3d(start.x, start.y, 0.0);
  base_.push_back({odo_[0].t, p_, 0.0});
  track_->push(odo_[0].t, 0.0, 0.0, 0.0, 0.0, 1.0);
  advance();
}

void HardwarePoseStream::appendOdometryTerms(std::size_t j) {
  // Wheel travel since the first sample and the odometry's heading change.
  odo_t_.push_back(odo_[j].t);
  const double dl = static_cast<double>(odo_[j].left_ticks - odo_[0].left_ticks) * mpt_;
  const double dr = static_cast<double>(odo_[j].right_ticks - odo_[0].right_ticks) * mpt_;
  dist_.push_back(0.5 * (dl + dr));
  psi_odo_.push_back((dr - dl) / rig_.wheels.track_m);
}

void HardwarePoseStream::stepImu(std::size_t i) {
  if (std::isfinite(T0_)) {
    const double w = i == 0 || imu_[i].t <= t_still_end_ ? 0.0 : imu_[i].t - imu_[i - 1].t;
    res_sum_ += w * (imu_[i].accel - g_ * up_c_);
    res_t_ += w;
    bias_ = res_sum_ / (res_t_ + T0_);
  }
  filter_->update(imu_[i], i == 0 ? 0.0 : imu_[i].t - imu_[i - 1].t, bias_);
  imu_t_.push_back(imu_[i].t);
  raw_.push_back(Eigen::Quaterniond(filter_->orientation()));
}

Eigen::Quaterniond HardwarePoseStream::rawAttitudeAt(double t) const {
  return detail::interpolateAttitude(
      raw_.size(), [&](std::size_t i) { return imu_t_[i]; }, [&](std::size_t i) { return raw_[i]; },
      t);
}

Eigen::Quaterniond HardwarePoseStream::attitudeAt(double t) const {
  return detail::interpolateAttitude(
      att_.size(), [&](std::size_t i) { return imu_t_[i]; }, [&](std::size_t i) { return att_[i]; },
      t);
}

double HardwarePoseStream::headingSigmaAt(double t) const {
  // The IMU heading at time t is as good as the tilt known by then (the
  // offset's running estimate), so early headings weigh less.
  const double driven = std::max(0.0, t - t_still_end_);
  return std::max(0.005, detail::headingSigma(detail::tiltSigma(sigma_b_, T0_, driven, g_)));
}

void HardwarePoseStream::stepHeading(std::size_t j) const {
  // Heading of the base by the IMU at the encoder sample, unwrapped; the
  // wheels' (scaled) heading; their difference low-passed (forward only:
  // causal) gives the correction that turns the attitudes about the vertical.
  const Eigen::Matrix3d Rb = rawAttitudeAt(odo_t_[j]).toRotationMatrix() * Rm_.transpose();
  const double psi =
      j == 0 ? detail::headingOf(Rb) : detail::unwrapNear(psi_imu_[j - 1], detail::headingOf(Rb));
  psi_imu_.push_back(psi);
  if (j == 0) {
    psi_w_.push_back(psi);
    lp_.push_back(psi_imu_[0] - psi_w_[0]);
    wheel_w_.push_back(1.0);
  } else {
    if (j > j0_)
      s_run_ = detail::slipScale(psi_odo_[j] - psi_odo_[j0_], psi_imu_[j] - psi_imu_[j0_],
                                 headingSigmaAt(odo_t_[j]), prior_info_)
                   .first;
    psi_w_.push_back(psi_w_[j - 1] + s_run_ * (psi_odo_[j] - psi_odo_[j - 1]));
    const double dt = std::fabs(odo_t_[j] - odo_t_[j - 1]), sh = headingSigmaAt(odo_t_[j]);
    lp_.push_back(detail::headingBlendStep(lp_[j - 1], psi_imu_[j] - psi_w_[j], dt,
                                           options_.heading_odometry_tau_s, sh));
    wheel_w_.push_back(corrections_
                           ? wheel_w_[j - 1] * (1 - detail::headingBlendGain(
                                                        dt, options_.heading_odometry_tau_s, sh))
                           : 1.0);
  }
  corr_.push_back(psi_w_[j] + lp_[j] - psi_imu_[j]);
}

void HardwarePoseStream::stepCorrection(std::size_t i) const {
  if (!corrections_) {
    att_.push_back(raw_[i]);
    return;
  }
  const double c = detail::headingCorrectionAt(
      imu_t_[i], corr_.size(), [&](std::size_t j) { return odo_t_[j]; },
      [&](std::size_t j) { return corr_[j]; });
  att_.push_back(detail::turnedAboutVertical(c, raw_[i]));
}

void HardwarePoseStream::stepPosition(std::size_t j) const {
  // The scaled wheel distance along the base's forward axis (which carries
  // the floor's slope), at the middle of the encoder step.
  if (j > j0_) {
    const auto [s, sig] =
        detail::slipScale(psi_odo_[j] - psi_odo_[j0_], psi_imu_[j] - psi_imu_[j0_],
                          headingSigmaAt(odo_t_[j]), prior_info_);
    scale_ = s;
    scale_sigma_ = sig;
  }
  const double ds = scale_ * (dist_[j] - dist_[j - 1]);
  const Eigen::Matrix3d Rb =
      attitudeAt(0.5 * (odo_t_[j - 1] + odo_t_[j])).toRotationMatrix() * Rm_.transpose();
  p_ += ds * Rb.col(0);
  travelled_ += std::fabs(ds);
  base_.push_back({odo_t_[j], p_, travelled_});
  along_sigma_ += scale_sigma_ * std::fabs(ds);
  wheel_heading_sigma_ += scale_sigma_ * std::fabs(psi_odo_[j] - psi_odo_[j - 1]);
  track_->push(odo_t_[j], along_sigma_, wheel_heading_sigma_, travelled_, scale_sigma_,
               wheel_w_[j]);
}

void HardwarePoseStream::advance() {
  const std::size_t no = odo_t_.size(), ni = raw_.size();
  // A heading is settled once an IMU sample at or after its encoder time
  // is in (until then the last attitude stands in for it).
  while (psi_imu_.size() < no && imu_t_.back() >= odo_t_[psi_imu_.size()])
    stepHeading(psi_imu_.size());
  // A corrected attitude is settled once an encoder sample at or after it
  // is in and that sample's heading is settled.
  while (att_.size() < ni) {
    if (corrections_) {
      const std::size_t k = firstAtOrAfter(odo_t_, no, imu_t_[att_.size()]);
      if (k >= no || psi_imu_.size() <= k) break;
    }
    stepCorrection(att_.size());
  }
  // A position step is settled once its scale and the corrected attitudes
  // round its middle are.
  while (base_.size() < no) {
    const std::size_t j = base_.size();
    if (psi_imu_.size() <= j) break;
    const std::size_t k = firstAtOrAfter(imu_t_, ni, 0.5 * (odo_t_[j - 1] + odo_t_[j]));
    if (k >= ni || att_.size() <= k) break;
    stepPosition(j);
  }
}

void HardwarePoseStream::materialise() const {
  kept_psi_ = psi_imu_.size();
  kept_att_ = att_.size();
  kept_base_ = base_.size();
  kept_s_run_ = s_run_;
  kept_scale_ = scale_;
  kept_scale_sigma_ = scale_sigma_;
  kept_travelled_ = travelled_;
  kept_along_sigma_ = along_sigma_;
  kept_wheel_heading_sigma_ = wheel_heading_sigma_;
  kept_p_ = p_;
  for (std::size_t j = kept_psi_; j < odo_t_.size(); ++j)
    stepHeading(j);
  for (std::size_t i = kept_att_; i < raw_.size(); ++i)
    stepCorrection(i);
  for (std::size_t j = kept_base_; j < odo_t_.size(); ++j)
    stepPosition(j);
}

void HardwarePoseStream::drop() const {
  psi_imu_.resize(kept_psi_);
  psi_w_.resize(kept_psi_);
  lp_.resize(kept_psi_);
  wheel_w_.resize(kept_psi_);
  corr_.resize(kept_psi_);
  att_.resize(kept_att_, Eigen::Quaterniond::Identity());
  base_.resize(kept_base_, Base{0, Eigen::Vector3d::Zero(), 0});
  track_->resize(kept_base_);
  s_run_ = kept_s_run_;
  scale_ = kept_scale_;
  scale_sigma_ = kept_scale_sigma_;
  travelled_ = kept_travelled_;
  along_sigma_ = kept_along_sigma_;
  wheel_heading_sigma_ = kept_wheel_heading_sigma_;
  p_ = kept_p_;
}

std::optional<Pose> HardwarePoseStream::poseAt(double t_frame) const {
  if (!running_) {
    // No odometry or robot (no pose), or too few IMU samples (the
    // estimator's uncalibrated dead reckoning): the estimator itself, which
    // then does not come back here.
    const HardwarePoseEstimator batch(manifest_, imu_, odo_, options_);
    return batch.poseAt(t_frame);
  }
  materialise();
  const std::optional<Pose> out = poseAtMaterialised(t_frame);
  drop();
  return out;
}

std::optional<Pose> HardwarePoseStream::poseAtMaterialised(double t_frame) const {
  const double t = t_frame - manifest_.clock_offset_s;
  if (t < base_.front().t - 0.05 || t > base_.back().t + 0.05) return std::nullopt;
  auto it = std::lower_bound(base_.begin(), base_.end(), t,
                             [](const Base& s, double x) { return s.t < x; });
  const Base* s0 = it == base_.begin() ? &*it : &*(it - 1);
  const Base* s1 = it == base_.end() ? &base_.back() : &*it;
  return detail::cameraPoseFromBase(rig_, attitudeAt(t), s0->t, s0->position, s1->t, s1->position,
                                    t);
}

double HardwarePoseStream::distanceAtMaterialised(double t) const {
  return detail::distanceAlong(base_, t);
}

PoseSigma HardwarePoseStream::sigmaAtMaterialised(double t_frame) const {
  const double t = t_frame - manifest_.clock_offset_s;
  return detail::absoluteSigma(*model_, detail::causalCalibrationSigma(*track_, t),
                               distanceAtMaterialised(t));
}

std::optional<HardwareMotion> HardwarePoseStream::motionMaterialised(double t0_frame,
                                                                     double t1_frame) const {
  const auto p0 = poseAtMaterialised(t0_frame);
  const auto p1 = poseAtMaterialised(t1_frame);
  if (!p0 || !p1) return std::nullopt;
  const double t0 = t0_frame - manifest_.clock_offset_s, t1 = t1_frame - manifest_.clock_offset_s;
  HardwareMotion m;
  m.delta = p0->inverse() * *p1;
  const double d = std::fabs(distanceAtMaterialised(t1) - distanceAtMaterialised(t0));
  // The scale's error that steered this step: the running one at its end.
  const double scale_sigma = track_->scale[track_->sampleAt(std::max(t0, t1))];
  const auto [tilt, yaw] =
      detail::causalMotionTerms(*track_, *model_, std::min(t0, t1), std::max(t0, t1), d);
  m.sigma = detail::motionSigma(*model_, std::fabs(t1_frame - t0_frame), d, false, scale_sigma, *p0,
                                rig_.T_base_camera.linear(), tilt, yaw);
  return m;
}

std::optional<PoseSigma> HardwarePoseStream::sigmaAt(double t_frame) const {
  return frameAt(t_frame, std::nullopt).sigma;
}

std::optional<HardwareMotion> HardwarePoseStream::motionBetween(double t0_frame,
                                                                double t1_frame) const {
  if (!running_)
    return HardwarePoseEstimator(manifest_, imu_, odo_, options_).motionBetween(t0_frame, t1_frame);
  materialise();
  auto m = motionMaterialised(t0_frame, t1_frame);
  drop();
  return m;
}

HardwarePoseStream::FrameHardware HardwarePoseStream::frameAt(
    double t_frame, std::optional<double> t_prev_frame) const {
  FrameHardware f;
  if (!running_) {
    const HardwarePoseEstimator batch(manifest_, imu_, odo_, options_);
    f.pose = batch.poseAt(t_frame);
    f.sigma = batch.sigmaAt(t_frame);
    if (t_prev_frame)
      if (auto m = batch.motionBetween(*t_prev_frame, t_frame)) f.motion_sigma = m->sigma;
    return f;
  }
  materialise();
  f.pose = poseAtMaterialised(t_frame);
  if (f.pose) {
    f.sigma = sigmaAtMaterialised(t_frame);
    if (t_prev_frame)
      if (auto m = motionMaterialised(*t_prev_frame, t_frame)) f.motion_sigma = m->sigma;
  }
  drop();
  return f;
}

HardwarePoseStream::State HardwarePoseStream::takeState() {
  State s;
  if (running_) {
    materialise();
    s.calibration.standstill_s = standstill_s_;
    s.calibration.gyro_bias_radps = gyro_bias0_;
    s.calibration.accel_bias_mps2 = bias_;
    s.calibration.odometry_scale = scale_;
    s.calibration.hard_iron_ut = hard_iron_;
    s.calibration.hard_iron_source = hard_iron_source_;
    s.calibration.turns = std::fabs(psi_odo_.back()) / (2 * M_PI);
    s.driven_s = res_t_;
    s.scale_sigma = scale_sigma_;
    s.sigma_track = std::move(track_);
    track_ = std::make_shared<detail::CausalSigmaTrack>();
    s.attitude_t = std::move(imu_t_);
    s.attitude = std::move(att_);
    s.base_t.reserve(base_.size());
    s.base_position.reserve(base_.size());
    s.base_distance.reserve(base_.size());
    for (const Base& b : base_) {
      s.base_t.push_back(b.t);
      s.base_position.push_back(b.position);
      s.base_distance.push_back(b.distance);
    }
  }
  imu_.clear();
  odo_.clear();
  restart();
  return s;
}

}  // namespace headscan::fusion
