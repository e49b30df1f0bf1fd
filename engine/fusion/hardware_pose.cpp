#include "engine/fusion/hardware_pose.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace headscan::fusion {
namespace {

double number(const nlohmann::json& j, const char* key, const std::string& source, double fallback,
              bool required) {
  if (!j.contains(key)) {
    if (required) throw InputError(source, std::string("robot field '") + key + "' is missing");
    return fallback;
  }
  if (!j[key].is_number() || !std::isfinite(j[key].get<double>()))
    throw InputError(source, std::string("robot field '") + key + "' must be a finite number");
  return j[key].get<double>();
}

Eigen::Vector3d vec3(const nlohmann::json& j, const Eigen::Vector3d& fallback) {
  if (!j.is_array() || j.size() != 3) return fallback;
  for (const auto& x : j)
    if (!x.is_number()) return fallback;
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

}  // namespace

PlanarPose RobotRig::startPose() const {
  PlanarPose p;
  p.x = circle_radius_m * std::cos(start_angle_rad);
  p.y = circle_radius_m * std::sin(start_angle_rad);
  p.heading = start_angle_rad + M_PI / 2;  // tangent, centre on the left
  return p;
}

RobotRig RobotRig::fromJson(const nlohmann::json& robot, const std::string& source) {
  if (!robot.is_object()) throw InputError(source, "robot must be a JSON object");
  RobotRig rig;
  rig.wheels = wheelGeometryFromJson(robot, source);
  rig.circle_radius_m = number(robot, "circle_radius_m", source, rig.circle_radius_m, true);
  rig.start_angle_rad = number(robot, "start_angle_rad", source, rig.start_angle_rad, false);
  rig.sensor_height_m = number(robot, "sensor_height_m", source, rig.sensor_height_m, false);
  if (!robot.contains("T_base_camera"))
    throw InputError(source, "robot field 'T_base_camera' is missing");
  const auto& T = robot["T_base_camera"];
  if (!T.is_array() || T.size() != 4)
    throw InputError(source, "robot field 'T_base_camera' must be 4 rows of 4 numbers");
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    if (!T[r].is_array() || T[r].size() != 4)
      throw InputError(source, "robot field 'T_base_camera' must be 4 rows of 4 numbers");
    for (int c = 0; c < 4; ++c) {
      if (!T[r][c].is_number())
        throw InputError(source, "robot field 'T_base_camera' must hold numbers");
      M(r, c) = T[r][c].get<double>();
    }
  }
  const Eigen::Matrix3d R = M.block<3, 3>(0, 0);
  if (!M.allFinite() || (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6)
    throw InputError(source, "robot field 'T_base_camera' is not a rigid transform");
  rig.T_base_camera.matrix() = M;
  return rig;
}

Pose cameraPoseOfBase(const RobotRig& rig, const PlanarPose& base) {
  Pose B = Pose::Identity();
  B.linear() = Eigen::AngleAxisd(base.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  B.translation() = Eigen::Vector3d(base.x, base.y, 0.0);
  return B * rig.T_base_camera;
}

OrientationFilter::OrientationFilter(const Eigen::Matrix3d& R0,
                                     const OrientationFilterParams& params,
                                     const Eigen::Vector3d& mag_field_world,
                                     const Eigen::Vector3d& hard_iron)
    : R_(R0), params_(params), hard_iron_(hard_iron) {
  Eigen::Vector3d h(mag_field_world.x(), mag_field_world.y(), 0.0);
  have_mag_ref_ = h.norm() > 1e-9;
  mag_ref_h_ = have_mag_ref_ ? Eigen::Vector3d(h.normalized()) : Eigen::Vector3d::UnitX();
}

void OrientationFilter::update(const ImuSample& s, double dt) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  // Tilt: the accelerometer measures the specific force, up (+z world) when still.
  const double an = s.accel.norm();
  if (an > 1e-6 && std::fabs(an - 9.81) < 2.0) {
    const Eigen::Vector3d v_meas = s.accel / an;
    const Eigen::Vector3d v_est = R_.transpose() * Eigen::Vector3d::UnitZ();
    e += params_.kp_accel * v_meas.cross(v_est);
  }
  // Heading: only the horizontal part of the field, so a wrong inclination
  // cannot tilt the estimate.
  if (params_.use_mag && have_mag_ref_) {
    Eigen::Vector3d m_w = R_ * (s.mag - hard_iron_);
    m_w.z() = 0;
    if (m_w.norm() > 1e-6) {
      const Eigen::Vector3d v_meas = R_.transpose() * m_w.normalized();
      const Eigen::Vector3d v_est = R_.transpose() * mag_ref_h_;
      e += params_.kp_mag * v_meas.cross(v_est);
    }
  }
  if (dt > 0) {
    bias_ -= params_.ki_bias * e * dt;
    R_ = R_ * expSo3((s.gyro - bias_ + e) * dt);
    // Re-orthonormalise (products of rotations drift).
    R_ = Eigen::Quaterniond(R_).normalized().toRotationMatrix();
  }
}

HardwarePoseEstimator::HardwarePoseEstimator(const SessionManifest& manifest,
                                             const std::vector<ImuSample>& imu,
                                             const std::vector<OdometrySample>& odometry,
                                             const HardwarePoseOptions& options)
    : clock_offset_s_(manifest.clock_offset_s) {
  if (!options.use_odometry || odometry.size() < 2 || !manifest.robot.is_object() ||
      manifest.robot.empty())
    return;
  rig_ = RobotRig::fromJson(manifest.robot, "manifest.json robot");
  available_ = true;

  // Dead reckoning, one planar pose per encoder sample.
  PlanarPose p = rig_.startPose();
  base_.reserve(odometry.size());
  base_.push_back({odometry[0].t, p});
  for (std::size_t i = 1; i < odometry.size(); ++i) {
    p = integrateTicks(rig_.wheels, p, odometry[i].left_ticks - odometry[i - 1].left_ticks,
                       odometry[i].right_ticks - odometry[i - 1].right_ticks);
    base_.push_back({odometry[i].t, p});
  }

  use_imu_ = options.use_imu && imu.size() >= 2;
  if (!use_imu_) return;
  // The compass: the local field and the board's hard-iron offset as the
  // session records them (simulator, or a calibration of the live board).
  Eigen::Vector3d hard_iron = Eigen::Vector3d::Zero();
  Eigen::Vector3d field_world = Eigen::Vector3d::Zero();
  // Start orientation: the rig's, level. (Tilting it by the first
  // accelerometer readings was measured worse: an accelerometer bias of the
  // ADXL345's size, about 35 mg, is a 2 degree tilt, more than the floor's.)
  const Eigen::Matrix3d R0 = cameraPoseOfBase(rig_, rig_.startPose()).linear();
  if (manifest.sensor.contains("imu") && manifest.sensor["imu"].contains("mag")) {
    const auto& mag = manifest.sensor["imu"]["mag"];
    if (mag.contains("hard_iron_ut")) hard_iron = vec3(mag["hard_iron_ut"], hard_iron);
    if (mag.contains("field_world_ut")) field_world = vec3(mag["field_world_ut"], field_world);
  }
  if (field_world.norm() < 1e-9) field_world = R0 * (imu[0].mag - hard_iron);
  OrientationFilter filter(R0, options.filter, field_world, hard_iron);
  attitude_.reserve(imu.size());
  for (std::size_t i = 0; i < imu.size(); ++i) {
    filter.update(imu[i], i == 0 ? 0.0 : imu[i].t - imu[i - 1].t);
    attitude_.push_back({imu[i].t, Eigen::Quaterniond(filter.orientation())});
  }
}

std::optional<Pose> HardwarePoseEstimator::poseAt(double t_frame) const {
  if (!available_) return std::nullopt;
  const double t = t_frame - clock_offset_s_;
  if (t < base_.front().t - 0.05 || t > base_.back().t + 0.05) return std::nullopt;
  auto it = std::lower_bound(base_.begin(), base_.end(), t,
                             [](const Sample& s, double x) { return s.t < x; });
  PlanarPose b;
  if (it == base_.begin()) {
    b = it->base;
  } else if (it == base_.end()) {
    b = base_.back().base;
  } else {
    const Sample& s1 = *it;
    const Sample& s0 = *(it - 1);
    const double a = s1.t > s0.t ? (t - s0.t) / (s1.t - s0.t) : 0.0;
    b.x = s0.base.x + a * (s1.base.x - s0.base.x);
    b.y = s0.base.y + a * (s1.base.y - s0.base.y);
    b.heading = s0.base.heading + a * (s1.base.heading - s0.base.heading);
  }
  Pose T = cameraPoseOfBase(rig_, b);
  if (use_imu_ && !attitude_.empty()) {
    auto at = std::lower_bound(attitude_.begin(), attitude_.end(), t,
                               [](const Attitude& s, double x) { return s.t < x; });
    Eigen::Quaterniond q;
    if (at == attitude_.begin())
      q = at->q;
    else if (at == attitude_.end())
      q = attitude_.back().q;
    else {
      const Attitude& a1 = *at;
      const Attitude& a0 = *(at - 1);
      const double a = a1.t > a0.t ? (t - a0.t) / (a1.t - a0.t) : 0.0;
      q = a0.q.slerp(a, a1.q);
    }
    // The IMU gives the orientation; the position stays the flat-floor
    // lever arm of the odometry: turning the 1.2 m tripod by the IMU's tilt
    // was measured worse (an accelerometer bias of ~35 mg is 2 degrees, more
    // than the floor's tilt).
    T.linear() = q.normalized().toRotationMatrix();
  }
  return T;
}

}  // namespace headscan::fusion
