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
inline double headingBlendStep(double previous, double value, double dt, double tau_s,
                               double sigma_heading) {
  const double tau = tau_s * std::pow(sigma_heading / 0.005, 2);
  const double a = std::min(1.0, dt / tau);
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

}  // namespace headscan::fusion::detail
