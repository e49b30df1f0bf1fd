#include "engine/fusion/hardware_pose.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <tuple>
#include <utility>

#include "engine/core/error.h"
#include "engine/fusion/hardware_pose_detail.h"
#include "engine/fusion/hardware_pose_stream.h"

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

Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

using detail::headingOf;
using detail::manifestNumber;
using detail::unwrapNear;
using detail::vec3;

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

OrientationFilter::OrientationFilter(const Eigen::Matrix3d& R0,
                                     const OrientationFilterParams& params,
                                     const Eigen::Vector3d& mag_field_world,
                                     const Eigen::Vector3d& hard_iron)
    : R_(R0), params_(params), hard_iron_(hard_iron) {
  Eigen::Vector3d h(mag_field_world.x(), mag_field_world.y(), 0.0);
  have_mag_ref_ = h.norm() > 1e-9;
  mag_ref_h_ = have_mag_ref_ ? Eigen::Vector3d(h.normalized()) : Eigen::Vector3d::UnitX();
}

void OrientationFilter::update(const ImuSample& s, double dt, const Eigen::Vector3d& accel_bias) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  // Tilt: the accelerometer measures the specific force, up (+z world) when still.
  const Eigen::Vector3d a = s.accel - accel_bias;
  const double an = a.norm();
  if (an > 1e-6 && std::fabs(an - 9.81) < 2.0) {
    const Eigen::Vector3d v_meas = a / an;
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

std::string toString(HardwarePoseMode mode) {
  switch (mode) {
    case HardwarePoseMode::Legacy:
      return "legacy";
    case HardwarePoseMode::Causal:
      return "causal";
    case HardwarePoseMode::Offline:
      return "offline";
  }
  return "offline";
}

HardwarePoseMode hardwarePoseModeFromString(const std::string& name) {
  if (name == "legacy") return HardwarePoseMode::Legacy;
  if (name == "causal") return HardwarePoseMode::Causal;
  if (name == "offline") return HardwarePoseMode::Offline;
  throw InputError(std::string("hardware pose mode"),
                   "'" + name + "' is not one of legacy, causal, offline");
}

HardwarePoseEstimator::HardwarePoseEstimator(const SessionManifest& manifest,
                                             const std::vector<ImuSample>& imu,
                                             const std::vector<OdometrySample>& odometry,
                                             const HardwarePoseOptions& options)
    : mode_(options.mode), clock_offset_s_(manifest.clock_offset_s) {
  if (!options.use_odometry || odometry.size() < 2 || !manifest.robot.is_object() ||
      manifest.robot.empty())
    return;
  rig_ = RobotRig::fromJson(manifest.robot, "manifest.json robot");
  for (std::size_t i = 1; i < odometry.size(); ++i)
    if (!(odometry[i].t >= odometry[i - 1].t))
      throw InputError(std::string("odometry.csv"),
                       "sample times must not decrease (row " + std::to_string(i + 1) + ")");
  for (std::size_t i = 1; i < imu.size(); ++i)
    if (!(imu[i].t >= imu[i - 1].t))
      throw InputError(std::string("imu.csv"),
                       "sample times must not decrease (row " + std::to_string(i + 1) + ")");
  available_ = true;
  use_imu_ = options.use_imu && imu.size() >= 2;

  model_ = std::make_shared<const detail::ErrorModel>(detail::errorModel(manifest, rig_, options));

  if (options.mode == HardwarePoseMode::Legacy || !use_imu_)
    buildLegacy(manifest, imu, odometry, options);
  else if (options.mode == HardwarePoseMode::Causal)
    buildCausal(manifest, imu, odometry, options);
  else
    buildCalibrated(manifest, imu, odometry, options);
}

void HardwarePoseEstimator::buildLegacy(const SessionManifest& manifest,
                                        const std::vector<ImuSample>& imu,
                                        const std::vector<OdometrySample>& odometry,
                                        const HardwarePoseOptions& options) {
  planar_ = true;
  // Dead reckoning, one planar pose per encoder sample.
  PlanarPose p = rig_.startPose();
  base_.reserve(odometry.size());
  base_.push_back({odometry[0].t, p, Eigen::Vector3d::Zero(), 0.0});
  double travelled = 0;
  const double mpt = rig_.wheels.metresPerTick();
  for (std::size_t i = 1; i < odometry.size(); ++i) {
    const auto dl = odometry[i].left_ticks - odometry[i - 1].left_ticks;
    const auto dr = odometry[i].right_ticks - odometry[i - 1].right_ticks;
    p = integrateTicks(rig_.wheels, p, dl, dr);
    travelled += 0.5 * std::fabs(static_cast<double>(dl + dr)) * mpt;
    base_.push_back({odometry[i].t, p, Eigen::Vector3d::Zero(), travelled});
  }
  calibration_.turns = std::fabs(p.heading - rig_.startPose().heading) / (2 * M_PI);
  // Without calibration: the slip (about 1 %) and the accelerometer offset
  // (about 2 degrees) stay in the pose.
  scale_sigma_ = options.odometry_scale_prior;
  tilt_sigma_rad_ = options.accel_bias_prior_mg * 9.80665e-3 / 9.80665;
  heading_sigma_rad_ = 2.6 * tilt_sigma_rad_;

  if (!use_imu_) return;
  // The compass: the local field and the board's hard-iron offset as the
  // session records them (simulator, or a calibration of the live board).
  Eigen::Vector3d hard_iron = Eigen::Vector3d::Zero();
  Eigen::Vector3d field_world = Eigen::Vector3d::Zero();
  // Start orientation: the rig's, level.
  const Eigen::Matrix3d R0 = cameraPoseOfBase(rig_, rig_.startPose()).linear();
  if (manifest.sensor.contains("imu") && manifest.sensor["imu"].contains("mag")) {
    const auto& mag = manifest.sensor["imu"]["mag"];
    if (mag.contains("hard_iron_ut")) hard_iron = vec3(mag["hard_iron_ut"], hard_iron);
    if (mag.contains("field_world_ut")) field_world = vec3(mag["field_world_ut"], field_world);
  }
  if (field_world.norm() < 1e-9) field_world = R0 * (imu[0].mag - hard_iron);
  calibration_.hard_iron_ut = hard_iron;
  calibration_.hard_iron_source = hard_iron.norm() > 0 ? "manifest" : "none";
  OrientationFilter filter(R0, options.filter, field_world, hard_iron);
  attitude_.reserve(imu.size());
  for (std::size_t i = 0; i < imu.size(); ++i) {
    filter.update(imu[i], i == 0 ? 0.0 : imu[i].t - imu[i - 1].t);
    attitude_.push_back({imu[i].t, Eigen::Quaterniond(filter.orientation())});
  }
}

namespace {

// Centre of the circle through 2-D points, algebraic least squares (Kasa
// 1976): x^2 + y^2 + D x + E y + F = 0. Nothing when the points do not span
// a circle (collinear, too few).
std::optional<Eigen::Vector2d> circleCentre(const std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 10) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts)
    mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (const auto& p0 : pts) {
    const Eigen::Vector2d p = p0 - mean;  // centred for conditioning
    const Eigen::Vector3d a(p.x(), p.y(), 1.0);
    AtA += a * a.transpose();
    Atb += a * (-(p.squaredNorm()));
  }
  const Eigen::Vector3d x = AtA.ldlt().solve(Atb);
  if (!x.allFinite()) return std::nullopt;
  const Eigen::Vector2d c(-0.5 * x[0], -0.5 * x[1]);
  const double r2 = c.squaredNorm() - x[2];
  if (!(r2 > 0)) return std::nullopt;
  return c + mean;
}

// The accelerometer's 0 g offset from the camera's own up (see
// HardwarePoseOptions::camera_up): at each sample's time (IMU clock =
// depth clock - `clock_offset_s`) the mean accelerometer over the window
// minus g up; their mean. Nothing with fewer usable samples than asked.
struct CameraUpOffset {
  Eigen::Vector3d bias;
  int samples;
  double residual_rad;  // RMS angle between (accel - bias) and up
};
std::optional<CameraUpOffset> cameraUpOffset(const std::vector<ImuSample>& imu,
                                             const HardwarePoseOptions& o, double g,
                                             double clock_offset_s) {
  std::vector<Eigen::Vector3d> accel, up;
  const double half = 0.5 * o.camera_up_window_s;
  for (const CameraUpSample& c : o.camera_up) {
    if (!c.up.allFinite() || c.up.norm() < 0.5) continue;
    const double t = c.t - clock_offset_s;
    std::size_t i = detail::firstAtOrAfter(
        imu.size(), [&](std::size_t k) { return imu[k].t; }, t - half);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (; i < imu.size() && imu[i].t <= t + half; ++i, ++n)
      sum += imu[i].accel;
    // Half the window's samples at least (100 Hz: 25 of 50): not at a gap.
    if (n < std::max(3, static_cast<int>(25 * o.camera_up_window_s))) continue;
    accel.push_back(sum / n);
    up.push_back(c.up.normalized());
  }
  if (accel.empty() || static_cast<int>(accel.size()) < o.min_camera_up_samples)
    return std::nullopt;
  // A frame whose plane was not the level support (a table's narrow band
  // at grazing incidence, a plane mixed with what stands on it) is off by
  // degrees: the mean of the residuals within 3 robust sigmas of their
  // per-axis median (never narrower than 0.05 degree).
  const std::size_t n = accel.size();
  std::vector<Eigen::Vector3d> r(n);
  for (std::size_t k = 0; k < n; ++k)
    r[k] = accel[k] - g * up[k];
  auto medianOf = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  Eigen::Vector3d centre;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k)
      v[k] = r[k][a];
    centre[a] = medianOf(v);
  }
  std::vector<double> dev(n);
  for (std::size_t k = 0; k < n; ++k)
    dev[k] = (r[k] - centre).norm();
  const double keep = std::max(3 * 1.4826 * medianOf(dev), g * 0.05 * M_PI / 180);
  CameraUpOffset out{Eigen::Vector3d::Zero(), 0, 0};
  for (std::size_t k = 0; k < n; ++k)
    if (dev[k] <= keep) out.bias += r[k], ++out.samples;
  if (out.samples < o.min_camera_up_samples) return std::nullopt;
  out.bias /= out.samples;
  double se = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (dev[k] > keep) continue;
    const Eigen::Vector3d a = (accel[k] - out.bias).normalized();
    se += std::pow(std::atan2(a.cross(up[k]).norm(), a.dot(up[k])), 2);
  }
  out.residual_rad = std::sqrt(se / out.samples);
  return out;
}

}  // namespace

void HardwarePoseEstimator::buildCausal(const SessionManifest& manifest,
                                        const std::vector<ImuSample>& imu,
                                        const std::vector<OdometrySample>& odo,
                                        const HardwarePoseOptions& o) {
  // The one causal implementation is the stream's (a live scan feeds it
  // sample by sample); here it takes the whole session at once.
  planar_ = false;
  HardwarePoseStream stream(manifest, o);
  stream.assign(imu, odo);
  HardwarePoseStream::State st = stream.takeState();
  attitude_.reserve(st.attitude.size());
  for (std::size_t i = 0; i < st.attitude.size(); ++i)
    attitude_.push_back({st.attitude_t[i], st.attitude[i]});
  base_.reserve(st.base_t.size());
  const PlanarPose start = rig_.startPose();
  for (std::size_t j = 0; j < st.base_t.size(); ++j)
    base_.push_back({st.base_t[j], start, st.base_position[j], st.base_distance[j]});
  calibration_ = st.calibration;
  const double g = manifestNumber(manifest.sensor, {"imu", "accel", "gravity_mps2"}, 9.80665);
  const double sigma_b =
      manifestNumber(manifest.sensor, {"imu", "accel", "bias_sigma_mg"}, o.accel_bias_prior_mg) *
      9.80665e-3;
  tilt_sigma_rad_ =
      detail::tiltSigma(sigma_b, detail::accelPriorSeconds(sigma_b, g), st.driven_s, g);
  heading_sigma_rad_ = detail::headingSigma(tilt_sigma_rad_);
  scale_sigma_ = st.scale_sigma;
  if (st.sigma_track && st.sigma_track->size() > 0) causal_sigma_ = st.sigma_track;
}

void HardwarePoseEstimator::buildCalibrated(const SessionManifest& manifest,
                                            const std::vector<ImuSample>& imu,
                                            const std::vector<OdometrySample>& odo,
                                            const HardwarePoseOptions& o) {
  // Offline: the calibrations from the whole session first, then the
  // poses (the causal mode is buildCausal's).
  planar_ = false;
  const Eigen::Matrix3d Rm = rig_.T_base_camera.linear();
  // Up in the camera frame on a flat floor: the mount's, whatever the heading.
  const Eigen::Vector3d up_c = Rm.transpose() * Eigen::Vector3d::UnitZ();
  const nlohmann::json& sen = manifest.sensor;
  const double g = manifestNumber(sen, {"imu", "accel", "gravity_mps2"}, 9.80665);
  const double mpt = rig_.wheels.metresPerTick();
  const std::size_t no = odo.size();

  // Wheel travel since the first sample and the odometry's heading change.
  std::vector<double> dist(no), psi_odo(no);
  for (std::size_t j = 0; j < no; ++j) {
    const double dl = static_cast<double>(odo[j].left_ticks - odo[0].left_ticks) * mpt;
    const double dr = static_cast<double>(odo[j].right_ticks - odo[0].right_ticks) * mpt;
    dist[j] = 0.5 * (dl + dr);
    psi_odo[j] = (dr - dl) / rig_.wheels.track_m;
  }
  calibration_.turns = std::fabs(psi_odo.back()) / (2 * M_PI);

  // Standstill before the robot drives: no pulse on either wheel.
  const std::size_t moving = detail::firstMovingSample(odo);
  const double t_still_end = odo[moving - 1].t;
  const Eigen::Vector3d gyro_bias0 = detail::standstillGyroBias(
      imu, odo[0].t, t_still_end, o.min_standstill_s, &calibration_.standstill_s);
  calibration_.gyro_bias_radps = gyro_bias0;

  // Accelerometer offset: the residual against gravity on the flat floor,
  // averaged over whole loops, shrunk towards the prior by the floor's own
  // tilt (detail::accelPriorSeconds).
  const double sigma_b =
      manifestNumber(sen, {"imu", "accel", "bias_sigma_mg"}, o.accel_bias_prior_mg) * 9.80665e-3;
  const double T0 = detail::accelPriorSeconds(sigma_b, g);
  double t_bias_end = odo.back().t;
  if (calibration_.turns >= 1) {
    const double whole = 2 * M_PI * std::floor(calibration_.turns);
    for (std::size_t j = 0; j < no; ++j)
      if (std::fabs(psi_odo[j]) >= whole) {
        t_bias_end = odo[j].t;
        break;
      }
  }
  auto residualWeight = [&](std::size_t i) {
    if (i == 0) return 0.0;
    const double t = imu[i].t;
    if (t <= t_still_end || t > t_bias_end) return 0.0;
    return imu[i].t - imu[i - 1].t;
  };
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  double driven_s = 0;
  if (std::isfinite(T0)) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < imu.size(); ++i) {
      const double w = residualWeight(i);
      sum += w * (imu[i].accel - g * up_c);
      driven_s += w;
    }
    accel_bias = sum / (driven_s + T0);
  }
  // Better, where the camera measured up itself: the accelerometer at the
  // same instants minus gravity along that up is the offset alone, whatever
  // the floor leans the robot by (bowl, dome or waves), with no prior.
  if (const auto from_camera = cameraUpOffset(imu, o, g, clock_offset_s_)) {
    accel_bias = from_camera->bias;
    calibration_.accel_offset_source = "camera up";
    calibration_.camera_up_samples = from_camera->samples;
    calibration_.camera_up_residual_rad = from_camera->residual_rad;
  }

  // Hard iron: the manifest's calibration, else the centre of the circle
  // the field draws in the horizontal plane of the camera over the loop;
  // its vertical part is not observable and does not matter for the
  // heading (only the horizontal field is used).
  Eigen::Vector3d hard_iron = Eigen::Vector3d::Zero();
  Eigen::Vector3d field_world = Eigen::Vector3d::Zero();
  calibration_.hard_iron_source =
      detail::manifestCompass(sen, &hard_iron, &field_world) ? "manifest" : "none";
  if (calibration_.hard_iron_source == "none" && calibration_.turns >= 0.5) {
    const Eigen::Vector3d e1 = up_c.unitOrthogonal();
    const Eigen::Vector3d e2 = up_c.cross(e1);
    std::vector<Eigen::Vector2d> pts;
    pts.reserve(imu.size());
    for (const ImuSample& s : imu)
      if (s.t > t_still_end) pts.emplace_back(s.mag.dot(e1), s.mag.dot(e2));
    if (auto c = circleCentre(pts)) {
      hard_iron = c->x() * e1 + c->y() * e2;
      calibration_.hard_iron_source = "loop";
    }
  }
  calibration_.hard_iron_ut = hard_iron;

  // Start orientation: the rig's heading, tilted by the corrected
  // accelerometer over the first 0.3 s (the floor under the start).
  const Eigen::Matrix3d R_flat = cameraPoseOfBase(rig_, rig_.startPose()).linear();
  Eigen::Matrix3d R0 = R_flat;
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero(), m0 = Eigen::Vector3d::Zero();
  int n0 = 0;
  for (const ImuSample& s : imu) {
    if (s.t > imu.front().t + 0.3) break;
    a0 += s.accel;
    m0 += s.mag;
    ++n0;
  }
  a0 /= n0;
  m0 /= n0;
  if ((a0 - accel_bias).norm() > 1e-6)
    R0 =
        R_flat *
        Eigen::Quaterniond::FromTwoVectors((a0 - accel_bias).normalized(), up_c).toRotationMatrix();
  if (field_world.norm() < 1e-9) field_world = R0 * (m0 - hard_iron);

  // The filter, twice: the first pass's mean gyro bias starts the second.
  auto run = [&](const Eigen::Vector3d& bias_start, bool store) {
    OrientationFilter filter(R0, o.filter, field_world, hard_iron);
    filter.setGyroBias(bias_start);
    Eigen::Vector3d bias_sum = Eigen::Vector3d::Zero();
    int nb = 0;
    if (store) attitude_.reserve(imu.size());
    for (std::size_t i = 0; i < imu.size(); ++i) {
      filter.update(imu[i], i == 0 ? 0.0 : imu[i].t - imu[i - 1].t, accel_bias);
      if (store) attitude_.push_back({imu[i].t, Eigen::Quaterniond(filter.orientation())});
      if (2 * i >= imu.size()) {
        bias_sum += filter.gyroBias();
        ++nb;
      }
    }
    return Eigen::Vector3d(bias_sum / std::max(1, nb));
  };
  const Eigen::Vector3d b1 = run(gyro_bias0, false);
  run(calibration_.standstill_s > 0 ? gyro_bias0 : b1, true);
  calibration_.accel_bias_mps2 = accel_bias;

  // Heading of the base by the IMU at each encoder sample, unwrapped.
  std::vector<double> psi_imu(no);
  for (std::size_t j = 0; j < no; ++j) {
    const Eigen::Matrix3d Rb = attitudeAt(odo[j].t)->toRotationMatrix() * Rm.transpose();
    psi_imu[j] = j == 0 ? headingOf(Rb) : unwrapNear(psi_imu[j - 1], headingOf(Rb));
  }

  // Slip scale from the whole loop; the IMU heading's error at each end is
  // about 0.3 degree (the compass with the calibrated tilt); prior 1 +-
  // odometry_scale_prior.
  tilt_sigma_rad_ = detail::tiltSigma(sigma_b, T0, driven_s, g);
  heading_sigma_rad_ = detail::headingSigma(tilt_sigma_rad_);
  const double kHeadingSigma = 0.005;
  const double prior_info = 1.0 / (o.odometry_scale_prior * o.odometry_scale_prior);
  const std::size_t j0 = moving - 1;
  const auto [scale, scale_sigma] = detail::slipScale(
      psi_odo.back() - psi_odo[j0], psi_imu.back() - psi_imu[j0], kHeadingSigma, prior_info);
  scale_sigma_ = scale_sigma;

  // Heading: the wheels' (scaled) corrected towards the IMU's by a
  // first-order filter of their difference, forward and backward (so
  // without lag); the correction turns the attitudes about the vertical.
  if (o.heading_odometry_tau_s > 0 && no > 2) {
    std::vector<double> diff(no, 0.0), psi_w(no, psi_imu[0]);
    for (std::size_t j = 1; j < no; ++j)
      psi_w[j] = psi_w[j - 1] + scale * (psi_odo[j] - psi_odo[j - 1]);
    for (std::size_t j = 0; j < no; ++j)
      diff[j] = psi_imu[j] - psi_w[j];
    std::vector<double> lp(diff);
    auto pass = [&](std::vector<double>& v, bool forward) {
      for (std::size_t k = 1; k < no; ++k) {
        const std::size_t j = forward ? k : no - 1 - k;
        const std::size_t prev = forward ? j - 1 : j + 1;
        v[j] = detail::headingBlendStep(v[prev], v[j], std::fabs(odo[j].t - odo[prev].t),
                                        o.heading_odometry_tau_s, kHeadingSigma);
      }
    };
    pass(lp, true);
    pass(lp, false);
    std::vector<double> corr(no);
    for (std::size_t j = 0; j < no; ++j)
      corr[j] = psi_w[j] + lp[j] - psi_imu[j];
    for (Attitude& at : attitude_)
      at.q = detail::turnedAboutVertical(detail::headingCorrectionAt(
                                             at.t, no, [&](std::size_t j) { return odo[j].t; },
                                             [&](std::size_t j) { return corr[j]; }),
                                         at.q);
  }

  // Position: the scaled wheel distance along the base's forward axis
  // (which carries the floor's slope), at the middle of each encoder step.
  const PlanarPose start = rig_.startPose();
  Eigen::Vector3d p(start.x, start.y, 0.0);
  double travelled = 0;
  base_.reserve(no);
  base_.push_back({odo[0].t, start, p, 0.0});
  for (std::size_t j = 1; j < no; ++j) {
    const double ds = scale * (dist[j] - dist[j - 1]);
    const Eigen::Matrix3d Rb =
        attitudeAt(0.5 * (odo[j - 1].t + odo[j].t))->toRotationMatrix() * Rm.transpose();
    p += ds * Rb.col(0);
    travelled += std::fabs(ds);
    base_.push_back({odo[j].t, start, p, travelled});
  }
  calibration_.odometry_scale = scale;
}

std::optional<Eigen::Quaterniond> HardwarePoseEstimator::attitudeAt(double t) const {
  if (attitude_.empty()) return std::nullopt;
  return detail::interpolateAttitude(
      attitude_.size(), [&](std::size_t i) { return attitude_[i].t; },
      [&](std::size_t i) { return attitude_[i].q; }, t);
}

double HardwarePoseEstimator::distanceAt(double t) const {
  return detail::distanceAlong(base_, t);
}

std::optional<Pose> HardwarePoseEstimator::poseAt(double t_frame) const {
  if (!available_) return std::nullopt;
  const double t = t_frame - clock_offset_s_;
  if (t < base_.front().t - 0.05 || t > base_.back().t + 0.05) return std::nullopt;
  auto it = std::lower_bound(base_.begin(), base_.end(), t,
                             [](const Sample& s, double x) { return s.t < x; });
  const Sample* s0 = it == base_.begin() ? &*it : &*(it - 1);
  const Sample* s1 = it == base_.end() ? &base_.back() : &*it;
  const double a = s1->t > s0->t ? std::clamp((t - s0->t) / (s1->t - s0->t), 0.0, 1.0) : 0.0;
  if (!planar_)
    return detail::cameraPoseFromBase(rig_, *attitudeAt(t), s0->t, s0->position, s1->t,
                                      s1->position, t);
  PlanarPose b;
  b.x = s0->base.x + a * (s1->base.x - s0->base.x);
  b.y = s0->base.y + a * (s1->base.y - s0->base.y);
  b.heading = s0->base.heading + a * (s1->base.heading - s0->base.heading);
  Pose T = cameraPoseOfBase(rig_, b);
  // Legacy: the IMU gives the orientation; the position stays the flat-floor
  // lever arm of the odometry (the raw accelerometer's offset, ~2 degrees,
  // is more than the floor's tilt).
  if (auto q = attitudeAt(t)) T.linear() = q->toRotationMatrix();
  return T;
}

std::optional<PoseSigma> HardwarePoseEstimator::sigmaAt(double t_frame) const {
  if (!poseAt(t_frame)) return std::nullopt;
  const double t = t_frame - clock_offset_s_;
  // Causal: what the running calibrations knew at t; else the final ones.
  const detail::CalibrationSigma c =
      causal_sigma_ ? detail::causalCalibrationSigma(*causal_sigma_, t)
                    : detail::CalibrationSigma{tilt_sigma_rad_, heading_sigma_rad_, scale_sigma_};
  return detail::absoluteSigma(*model_, c, distanceAt(t));
}

std::optional<HardwareMotion> HardwarePoseEstimator::motionBetween(double t0_frame,
                                                                   double t1_frame) const {
  const auto p0 = poseAt(t0_frame);
  const auto p1 = poseAt(t1_frame);
  if (!p0 || !p1) return std::nullopt;
  HardwareMotion m;
  m.delta = p0->inverse() * *p1;
  const double t0 = t0_frame - clock_offset_s_, t1 = t1_frame - clock_offset_s_;
  const double d = std::fabs(distanceAt(t1) - distanceAt(t0));
  // Causal: the running scale's error at the step's end.
  double scale_sigma = scale_sigma_, tilt = 0, yaw = 0;
  if (causal_sigma_) {
    scale_sigma = causal_sigma_->scale[causal_sigma_->sampleAt(std::max(t0, t1))];
    std::tie(tilt, yaw) =
        detail::causalMotionTerms(*causal_sigma_, *model_, std::min(t0, t1), std::max(t0, t1), d);
  }
  m.sigma = detail::motionSigma(*model_, std::fabs(t1_frame - t0_frame), d, planar_, scale_sigma,
                                *p0, rig_.T_base_camera.linear(), tilt, yaw);
  return m;
}

Pose cameraPoseOfBase(const RobotRig& rig, const PlanarPose& base) {
  Pose B = Pose::Identity();
  B.linear() = Eigen::AngleAxisd(base.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  B.translation() = Eigen::Vector3d(base.x, base.y, 0.0);
  return B * rig.T_base_camera;
}

}  // namespace headscan::fusion
