#pragma once
// Internal to engine/fusion: the steps of the calibrated hardware pose that
// the offline build (HardwarePoseEstimator) and the causal one
// (HardwarePoseStream, which the estimator's Causal mode also runs) share,
// so that each formula exists once. Not a public API.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "engine/fusion/hardware_pose.h"
#include "engine/session/session.h"

namespace headscan::fusion::detail {

/// A number at manifest path a.b.c, or the fallback when absent or not a finite number.
inline double manifestNumber(const nlohmann::json& j, std::initializer_list<const char*> path,
                             double fallback) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return fallback;
    p = &(*p)[k];
  }
  if (!p->is_number()) return fallback;
  const double v = p->get<double>();
  return std::isfinite(v) ? v : fallback;
}

inline Eigen::Vector3d vec3(const nlohmann::json& j, const Eigen::Vector3d& fallback) {
  if (!j.is_array() || j.size() != 3) return fallback;
  for (const auto& x : j)
    if (!x.is_number()) return fallback;
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

/// Heading of the base's forward axis projected on the floor plane.
inline double headingOf(const Eigen::Matrix3d& R_world_base) {
  return std::atan2(R_world_base(1, 0), R_world_base(0, 0));
}

inline double unwrapNear(double reference, double angle) {
  return reference + std::remainder(angle - reference, 2 * M_PI);
}

/// Index of the first encoder sample after the standstill at the start (no
/// pulse on either wheel); odo.size() when the robot has not moved. Needs
/// at least one sample.
inline std::size_t firstMovingSample(const std::vector<OdometrySample>& odo) {
  std::size_t moving = 1;
  while (moving < odo.size() && odo[moving].left_ticks == odo[0].left_ticks &&
         odo[moving].right_ticks == odo[0].right_ticks)
    ++moving;
  return moving;
}

/// The gyro bias from the standstill that ends at `t_still_end` (the last
/// still encoder sample), when it lasts `min_standstill_s` and holds ten IMU
/// samples; else zero, and `standstill_s` is left 0.
inline Eigen::Vector3d standstillGyroBias(const std::vector<ImuSample>& imu, double t_start,
                                          double t_still_end, double min_standstill_s,
                                          double* standstill_s) {
  if (t_still_end - t_start >= min_standstill_s) {
    // The wheels may have started turning any time after the last still
    // sample; leave a margin of one IMU period.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (const ImuSample& s : imu)
      if (s.t >= t_start && s.t < t_still_end - 0.02) {
        sum += s.gyro;
        ++n;
      }
    if (n >= 10) {
      *standstill_s = t_still_end - t_start;
      return sum / n;
    }
  }
  return Eigen::Vector3d::Zero();
}

/// Seconds of driving that weigh as much as the accelerometer offset's
/// prior (sigma_b, m/s^2): the floor's own tilt is correlated over a wave
/// (assumed floor: 1 degree RMS slope, 3 s correlation). Infinite without a
/// prior.
inline double accelPriorSeconds(double sigma_b, double g) {
  const double floor_slope = 0.0175, floor_corr_s = 3.0;
  return sigma_b > 0 ? std::pow(floor_slope * g / sigma_b, 2) * 2 * floor_corr_s
                     : std::numeric_limits<double>::infinity();
}

/// The tilt's 1-sigma after `driven_s` seconds of offset estimation.
inline double tiltSigma(double sigma_b, double T0, double driven_s, double g) {
  return std::max(0.0017, sigma_b * std::sqrt(T0 / (T0 + driven_s)) / g);
}

/// The IMU heading's 1-sigma for a tilt known to `tilt_sigma` (the
/// compass leaks the vertical field through a tilt error).
inline double headingSigma(double tilt_sigma) {
  return std::hypot(2.6 * tilt_sigma, 0.002);
}

/// Slip scale (IMU heading change / odometry heading change, a slip both
/// wheels share shortens both alike) with the prior 1 +- 1/sqrt(prior_info),
/// each end's heading known to `sigma_heading`: the scale, clamped to
/// [0.8, 1.2], and its 1-sigma.
inline std::pair<double, double> slipScale(double d_odo, double d_imu, double sigma_heading,
                                           double prior_info) {
  const double sigma_psi = std::sqrt(2.0) * sigma_heading;
  const double info = d_odo * d_odo / (sigma_psi * sigma_psi);
  const double s = (prior_info + d_odo * d_imu / (sigma_psi * sigma_psi)) / (prior_info + info);
  return {std::clamp(s, 0.8, 1.2), 1.0 / std::sqrt(prior_info + info)};
}

/// The compass's calibration as the manifest records it: the hard iron
/// (true when given) and the local field in the world (zero when not given).
inline bool manifestCompass(const nlohmann::json& sensor, Eigen::Vector3d* hard_iron,
                            Eigen::Vector3d* field_world) {
  bool have = false;
  if (sensor.contains("imu") && sensor["imu"].contains("mag")) {
    const auto& mag = sensor["imu"]["mag"];
    if (mag.contains("hard_iron_ut")) {
      *hard_iron = vec3(mag["hard_iron_ut"], *hard_iron);
      have = true;
    }
    if (mag.contains("field_world_ut")) *field_world = vec3(mag["field_world_ut"], *field_world);
  }
  return have;
}

/// One step of the first-order filter that pulls the wheels' heading
/// towards the IMU's: from `previous` towards `value` over `dt` seconds,
/// with the time constant `tau_s` stretched by the IMU heading's variance
/// (`sigma_heading` against its settled 0.005 rad).
inline double headingBlendGain(double dt, double tau_s, double sigma_heading) {
  const double tau = tau_s * std::pow(sigma_heading / 0.005, 2);
  return std::min(1.0, dt / tau);
}
inline double headingBlendStep(double previous, double value, double dt, double tau_s,
                               double sigma_heading) {
  const double a = headingBlendGain(dt, tau_s, sigma_heading);
  return previous + a * (value - previous);
}

/// The first index i < n with t_of(i) >= t (n when there is none), by
/// bisection: `t_of` must be non-decreasing over [0, n).
template <class Time>
std::size_t firstAtOrAfter(std::size_t n, const Time& t_of, double t) {
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (t_of(mid) < t)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

/// The floor distance travelled at time `t`, linear between encoder
/// samples (each with `t` and `distance`, times non-decreasing), held at
/// the first and last. @pre `samples` is not empty.
template <class Samples>
double distanceAlong(const Samples& samples, double t) {
  const std::size_t hi = firstAtOrAfter(
      samples.size(), [&](std::size_t i) { return samples[i].t; }, t);
  if (hi == 0) return samples.front().distance;
  if (hi == samples.size()) return samples.back().distance;
  const auto& a = samples[hi - 1];
  const auto& b = samples[hi];
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return a.distance + f * (b.distance - a.distance);
}

/// The heading correction at time `t`, linear between the first `n`
/// encoder samples' corrections (times `t_of(j)`, values `c_of(j)`), the
/// first one before them and the last one after.
template <class Time, class Value>
double headingCorrectionAt(double t, std::size_t n, const Time& t_of, const Value& c_of) {
  const std::size_t lo = firstAtOrAfter(n, t_of, t);
  const std::size_t j = std::min(n - 1, lo == 0 ? std::size_t(0) : lo - 1);
  double c = c_of(j);
  if (j + 1 < n && t > t_of(j)) {
    const double a = std::min(1.0, (t - t_of(j)) / std::max(1e-9, t_of(j + 1) - t_of(j)));
    c = c_of(j) + a * (c_of(j + 1) - c_of(j));
  }
  return c;
}

/// `q` turned by `angle` about the world's vertical.
inline Eigen::Quaterniond turnedAboutVertical(double angle, const Eigen::Quaterniond& q) {
  return (Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())) * q).normalized();
}

/// T_world_camera at `t` from the attitude there and the base positions at
/// the encoder samples round it (t0, p0; t1, p1): the tripod turned by the
/// IMU's attitude, R_world_base = R_world_camera R_mount^T.
inline Pose cameraPoseFromBase(const RobotRig& rig, const Eigen::Quaterniond& q, double t0,
                               const Eigen::Vector3d& p0, double t1, const Eigen::Vector3d& p1,
                               double t) {
  const double a = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
  const Eigen::Matrix3d R = q.toRotationMatrix();
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = p0 + a * (p1 - p0) +
                    R * rig.T_base_camera.linear().transpose() * rig.T_base_camera.translation();
  return T;
}

/// The attitude at `t` between the first `n` samples (times `t_of(i)`,
/// rotations `q_of(i)`), by slerp; the first or last one outside them.
template <class Time, class Rotation>
Eigen::Quaterniond interpolateAttitude(std::size_t n, const Time& t_of, const Rotation& q_of,
                                       double t) {
  const std::size_t lo = firstAtOrAfter(n, t_of, t);
  if (lo == 0) return q_of(0);
  if (lo == n) return q_of(n - 1);
  const double t0 = t_of(lo - 1), t1 = t_of(lo);
  const double a = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return q_of(lo - 1).slerp(a, q_of(lo)).normalized();
}

/// The error model's constants (see HardwareMotion): the manifest's
/// datasheet figures where recorded (the simulator writes them; a live
/// recorder writes its sensors'), else the figures of the paper's parts
/// (docs/simulator.md).
struct ErrorModel {
  double gyro_arw_rad_per_sqrt_s = 0;
  double gyro_bias_residual_radps = 0;  // what the compass leaves of the bias between corrections
  double attitude_floor_rad = 0;        // the filter's accelerometer-noise floor
  double speed_sigma_rel = 0;           // slip fluctuation of the mean of the two wheels
  double tick_sigma_m = 0;              // encoder quantisation
  double lever_m = 0;                   // base origin to camera (the tripod)
  double circle_radius_m = 1;
  double track_m = 0.3;  // between the wheels
};

inline ErrorModel errorModel(const SessionManifest& manifest, const RobotRig& rig,
                             const HardwarePoseOptions& options) {
  const nlohmann::json& sen = manifest.sensor;
  const double kDeg = M_PI / 180.0;
  ErrorModel e;
  e.gyro_arw_rad_per_sqrt_s =
      manifestNumber(sen, {"imu", "gyro", "noise_density_dps_per_sqrt_hz"}, 0.03) * kDeg;
  e.gyro_bias_residual_radps = 0.02 * kDeg;
  const double imu_rate = manifestNumber(sen, {"imu", "rate_hz"}, 100.0);
  const double g = manifestNumber(sen, {"imu", "accel", "gravity_mps2"}, 9.80665);
  const double accel_noise = manifestNumber(sen, {"imu", "accel", "noise_mg"}, 3.0) * 9.80665e-3;
  e.attitude_floor_rad =
      accel_noise / g * std::sqrt(std::max(options.filter.kp_accel, 1e-3) / (2 * imu_rate));
  // Slip fluctuation per wheel (relative); the mean of two wheels.
  e.speed_sigma_rel = manifestNumber(manifest.robot, {"slip", "sigma"}, 0.004) / std::sqrt(2.0);
  e.tick_sigma_m = rig.wheels.metresPerTick() / std::sqrt(12.0);
  e.lever_m = rig.T_base_camera.translation().norm();
  e.circle_radius_m = rig.circle_radius_m;
  e.track_m = rig.wheels.track_m;
  return e;
}

/// How well the calibrations are known at one time: the tilt's and the
/// heading's 1-sigma (radians) and the slip scale's.
struct CalibrationSigma {
  double tilt_rad = 0;
  double heading_rad = 0;
  double scale = 0;
  /// The height's error from the tilt over the travel (metres); negative:
  /// the tilt over at most one metre (a tilt known from the start).
  double tilt_height_m = -1;
};

/// 1-sigma per world axis of the absolute pose after `distance_m` of
/// travel since the start (HardwarePoseEstimator::sigmaAt).
inline PoseSigma absoluteSigma(const ErrorModel& e, const CalibrationSigma& c, double distance_m) {
  const double d = distance_m;
  PoseSigma s;
  s.rotation_rad = Eigen::Vector3d(c.tilt_rad, c.tilt_rad, c.heading_rad);
  // Along the path: the scale's error and the slip's random walk (0.5 s
  // correlation, about 2.5 cm of travel); across: the heading's error over
  // the distance (bounded by the compass, so at most the circle's diameter);
  // both: the tripod carried by the tilt's error; up: the floor's unknown
  // height at the start and its slope's error.
  const double along2 =
      std::pow(c.scale * d, 2) + e.speed_sigma_rel * e.speed_sigma_rel * d * 0.025;
  const double cross2 = std::pow(c.heading_rad * std::min(d, 2 * e.circle_radius_m), 2);
  const double lever2 = std::pow(e.lever_m * c.tilt_rad, 2) + 2 * e.tick_sigma_m * e.tick_sigma_m;
  const double h = std::sqrt(0.5 * (along2 + cross2) + lever2);
  const double up = c.tilt_height_m >= 0 ? c.tilt_height_m : c.tilt_rad * std::min(d, 1.0);
  s.translation_m = Eigen::Vector3d(h, h, std::hypot(0.003, up));
  return s;
}

/// 1-sigma per world axis of the motion over `dt` seconds and `distance_m`
/// of travel from the camera pose `T0` (HardwarePoseEstimator::motionBetween):
/// gyro angle random walk and residual bias, the filter's correction noise
/// at both ends (decorrelated after about 1 / kp), encoder quantisation,
/// slip fluctuation and scale error, the tilt over the tripod's lever arm.
/// `planar`: the legacy dead reckoning (flat-floor lever arm, raw scale).
/// `extra_tilt_rad`, `extra_yaw_rad`: what a causal estimate adds over the
/// interval (causalMotionTerms), in quadrature; 0 offline.
inline PoseSigma motionSigma(const ErrorModel& e, double dt, double distance_m, bool planar,
                             double scale_sigma, const Pose& T0, const Eigen::Matrix3d& R_mount,
                             double extra_tilt_rad = 0, double extra_yaw_rad = 0) {
  const double d = distance_m;
  PoseSigma s;
  // The legacy pose also carries its uncorrected tilt offset unchanged,
  // which cancels in a motion.
  const double gyro2 = e.gyro_arw_rad_per_sqrt_s * e.gyro_arw_rad_per_sqrt_s * dt +
                       std::pow(e.gyro_bias_residual_radps * dt, 2);
  const double ends = 2 * (1 - std::exp(-dt));
  const double tilt2 =
      gyro2 + ends * e.attitude_floor_rad * e.attitude_floor_rad + extra_tilt_rad * extra_tilt_rad;
  const double yaw2 =
      gyro2 + ends * std::pow(2.5 * e.attitude_floor_rad, 2) + extra_yaw_rad * extra_yaw_rad;
  s.rotation_rad = Eigen::Vector3d(std::sqrt(tilt2), std::sqrt(tilt2), std::sqrt(yaw2));
  // Translation in the base's (along, across, up) axes at the first pose.
  const double tick2 = 2 * e.tick_sigma_m * e.tick_sigma_m;
  const double scale_err = planar ? 0.01 + scale_sigma : scale_sigma;
  const double along2 = std::pow((e.speed_sigma_rel + scale_err) * d, 2) + tick2;
  const double across2 = yaw2 * d * d / 4 + tick2;
  const double up2 = tilt2 * d * d / 4 + (planar ? std::pow(0.04 * d, 2) : 0.0);
  // The tripod: the camera moves with the base's rotation error over the lever.
  const double lever2 =
      e.lever_m * e.lever_m * tilt2 + (planar ? std::pow(0.04 * e.lever_m * d, 2) : 0.0);
  const Eigen::Matrix3d Rb = T0.linear() * R_mount.transpose();
  Eigen::Vector3d f = Rb.col(0);
  f.z() = 0;
  f = f.norm() > 1e-9 ? Eigen::Vector3d(f.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d l = Eigen::Vector3d::UnitZ().cross(f);
  const Eigen::Matrix3d C = along2 * f * f.transpose() + across2 * l * l.transpose() +
                            up2 * Eigen::Vector3d::UnitZ() * Eigen::Vector3d::UnitZ().transpose() +
                            lever2 * Eigen::Matrix3d::Identity();
  s.translation_m = C.diagonal().cwiseSqrt();
  return s;
}

/// What the causal calibrations know at each encoder sample, for the
/// causal sigmas (HardwarePoseStream keeps it; the batch estimator in Causal
/// mode takes it over with the stream's state).
struct CausalSigmaTrack {
  double sigma_b = 0;  // accelerometer offset prior, m/s^2
  double T0 = 0;       // accelPriorSeconds of it
  double g = 9.80665;
  double t_still_end = 0;  // the last still encoder sample (board clock)
  std::vector<double> t;   // encoder sample times
  /// The slip scale's 1-sigma integrated over the travel and over the
  /// wheels' heading change so far: the running scale steered every step
  /// with the error it had then, and a position or heading integrated from
  /// those steps keeps that error (metres, radians).
  std::vector<double> along_m, heading_rad;
  std::vector<double> distance_m;  // floor distance travelled (scaled)
  std::vector<double> scale;       // the running slip scale's 1-sigma there
  /// How much of the heading is still the wheels' (the product of the
  /// heading blend's 1 - gain so far; 1 without the blend).
  std::vector<double> wheel_weight;
  std::size_t size() const { return t.size(); }
  void push(double t_j, double along, double heading, double distance, double scale_sigma,
            double wheels) {
    t.push_back(t_j);
    along_m.push_back(along);
    heading_rad.push_back(heading);
    distance_m.push_back(distance);
    scale.push_back(scale_sigma);
    wheel_weight.push_back(wheels);
  }
  void resize(std::size_t n) {
    for (auto* v : {&t, &along_m, &heading_rad, &distance_m, &scale, &wheel_weight})
      v->resize(n);
  }
  void reserve(std::size_t n) {
    for (auto* v : {&t, &along_m, &heading_rad, &distance_m, &scale, &wheel_weight})
      v->reserve(n);
  }
  void clear() { resize(0); }
  /// The last sample at or before `t_board` (the first one before them all).
  std::size_t sampleAt(double t_board) const {
    const std::size_t k = firstAtOrAfter(
        t.size(), [&](std::size_t j) { return t[j]; }, t_board);
    return std::min(t.size() - 1, k == 0 ? std::size_t(0) : k - 1);
  }
};

/// The causal calibrations' 1-sigma at board time `t` (from the encoder
/// samples of `track` up to t): the tilt as the running accelerometer
/// offset knew it after the driving so far, the heading from the compass
/// through that tilt and from the wheels through the slip scale's error
/// so far, the scale as the along-path error over the distance.
inline CalibrationSigma causalCalibrationSigma(const CausalSigmaTrack& track, double t) {
  CalibrationSigma c;
  const double driven = std::max(0.0, t - track.t_still_end);
  c.tilt_rad = tiltSigma(track.sigma_b, track.T0, driven, track.g);
  const std::size_t j = track.sampleAt(t);
  // The heading is the wheels' pulled towards the compass's by the blend
  // (whose time constant grows with the compass's variance, so in the first
  // loop it stays mostly the wheels'): each error weighed by its share.
  const double w = track.wheel_weight[j];
  c.heading_rad =
      std::hypot(w * std::max(track.heading_rad[j], 0.002), (1 - w) * headingSigma(c.tilt_rad));
  c.scale = track.distance_m[j] > 1e-9 ? track.along_m[j] / track.distance_m[j] : 0.0;
  // The height integrates the travel along the estimated forward axis, so
  // the running offset's pitch error leaves a height error that stays: for
  // a running mean of the floor's tilt process (the prior's own model) its
  // integral over the path grows as sqrt(2) * tilt sigma * distance.
  c.tilt_height_m = std::sqrt(2.0) * c.tilt_rad * track.distance_m[j];
  return c;
}

/// What a causal estimate adds to the motion's rotation error between
/// board times t0 < t1 over `distance_m` (motionSigma's extra terms): the
/// running accelerometer offset moves the tilt by about its own error
/// times dt / (T0 + driven) over the interval, and at a frame's time scale
/// the causal heading follows the wheels (their quantisation and slip
/// fluctuation over the track). Returns {tilt, yaw} 1-sigma, radians.
inline std::pair<double, double> causalMotionTerms(const CausalSigmaTrack& track,
                                                   const ErrorModel& e, double t0, double t1,
                                                   double distance_m) {
  const double driven = std::max(0.0, t1 - track.t_still_end);
  const double tilt = tiltSigma(track.sigma_b, track.T0, driven, track.g) * std::fabs(t1 - t0) /
                      (track.T0 + driven);
  const double yaw = std::sqrt(2 * e.tick_sigma_m * e.tick_sigma_m +
                               std::pow(2 * e.speed_sigma_rel * distance_m, 2)) /
                     e.track_m;
  return {std::isfinite(tilt) ? tilt : 0.0, yaw};
}

}  // namespace headscan::fusion::detail
