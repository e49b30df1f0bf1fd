#include "devices/sim/imu_sim.h"

#include <cmath>
#include <sstream>

#include "devices/sim/random.h"
#include "engine/core/error.h"

namespace headscan::sim {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kMilliG = 9.80665e-3;
constexpr std::uint64_t kStreamImu = 23;

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}
}  // namespace

ImuParams ImuParams::ideal() {
  ImuParams p;
  p.gyro_noise_density_dps = p.gyro_bias_sigma_dps = p.gyro_bias_rw_dps = 0;
  p.accel_noise_mg = p.accel_bias_sigma_mg = 0;
  p.mag_noise_ut = 0;
  p.mag_hard_iron_ut.setZero();
  return p;
}

std::string ImuParams::validate() const {
  std::ostringstream why;
  if (!(rate_hz >= 1) || rate_hz > 4000)
    why << "imu rate_hz " << rate_hz << " must be in [1, 4000]";
  else if (!(t0_s >= 0) || t0_s > 1)
    why << "imu t0_s must be in [0, 1] s";
  else if (gyro_noise_density_dps < 0 || gyro_bias_sigma_dps < 0 || gyro_bias_rw_dps < 0 ||
           accel_noise_mg < 0 || accel_bias_sigma_mg < 0 || mag_noise_ut < 0)
    why << "imu noise parameters must not be negative";
  return why.str();
}

nlohmann::json ImuParams::toJson() const {
  auto v = [](const Eigen::Vector3d& x) { return nlohmann::json{x.x(), x.y(), x.z()}; };
  nlohmann::json j = {
      {"model", "composite: gyroscope (L3G4200D), accelerometer (ADXL345), compass (HMC5883L)"},
      {"rate_hz", rate_hz},
      {"t0_s", t0_s},
      {"frame", "camera frame (x right, y down, z forward)"},
      {"gyro",
       {{"noise_density_dps_per_sqrt_hz", gyro_noise_density_dps},
        {"bias_sigma_dps", gyro_bias_sigma_dps},
        {"bias_random_walk_dps_per_sqrt_s", gyro_bias_rw_dps}}},
      {"accel",
       {{"noise_mg", accel_noise_mg},
        {"bias_sigma_mg", accel_bias_sigma_mg},
        {"gravity_mps2", gravity_mps2}}},
      {"mag",
       {{"noise_ut", mag_noise_ut},
        {"hard_iron_ut", v(mag_hard_iron_ut)},
        {"field_world_ut", v(mag_field_world_ut)}}}};
  if (gyro_bias_dps) j["gyro"]["fixed_bias_dps"] = v(*gyro_bias_dps);
  return j;
}

ImuRun simulateImu(const ImuParams& p, const RobotTrajectory& tr, const Pose& mount,
                   std::uint64_t seed) {
  if (const std::string why = p.validate(); !why.empty()) throw InputError(std::string("imu"), why);
  Rng rng(seed, kStreamImu);
  ImuRun run;
  const double dt = 1.0 / p.rate_hz;
  // Derivatives by central differences of the interpolated trajectory; the
  // steps are a few physics steps wide so the motor noise does not turn into
  // absurd accelerations.
  const double hw = 2.0 / tr.params().physics_rate_hz;
  const double ha = 0.01;
  const double sigG = p.gyro_noise_density_dps * kDeg * std::sqrt(p.rate_hz);
  const double rwG = p.gyro_bias_rw_dps * kDeg * std::sqrt(dt);
  const double sigA = p.accel_noise_mg * kMilliG;
  const double sigM = p.mag_noise_ut;
  Eigen::Vector3d bias;
  if (p.gyro_bias_dps) {
    bias = *p.gyro_bias_dps * kDeg;
  } else {
    for (int k = 0; k < 3; ++k)
      bias[k] = p.gyro_bias_sigma_dps * kDeg * rng.normal();
  }
  run.gyro_bias0_radps = bias;
  Eigen::Vector3d accelBias;
  for (int k = 0; k < 3; ++k)
    accelBias[k] = p.accel_bias_sigma_mg * kMilliG * rng.normal();
  const Eigen::Vector3d g(0, 0, -p.gravity_mps2);
  auto cam = [&](double t) { return tr.basePose(t) * mount; };
  const double end = tr.duration();
  const double margin = std::max(hw, ha);
  for (long k = 0;; ++k) {
    const double t = p.t0_s + static_cast<double>(k) * dt;
    if (t > end) break;
    // Near the ends of the run the differences are taken one-sided by
    // clamping to the run (basePose clamps t); tiny effect on a few samples.
    const double tc = std::clamp(t, margin, std::max(margin, end - margin));
    const Pose T = cam(t);
    const Eigen::Matrix3d Rm = cam(tc - hw).linear();
    const Eigen::Matrix3d Rp = cam(tc + hw).linear();
    const Eigen::Vector3d omega = logSO3(Rm.transpose() * Rp) / (2 * hw);  // camera frame
    const Eigen::Vector3d pm = cam(tc - ha).translation();
    const Eigen::Vector3d p0 = cam(tc).translation();
    const Eigen::Vector3d pp = cam(tc + ha).translation();
    const Eigen::Vector3d acc = (pp - 2 * p0 + pm) / (ha * ha);
    ImuSample s;
    s.t = t;
    s.gyro = omega + bias;
    s.accel = T.linear().transpose() * (acc - g) + accelBias;
    s.mag = T.linear().transpose() * p.mag_field_world_ut + p.mag_hard_iron_ut;
    for (int a = 0; a < 3; ++a) {
      s.gyro[a] += sigG * rng.normal();
      s.accel[a] += sigA * rng.normal();
      s.mag[a] += sigM * rng.normal();
    }
    run.samples.push_back(s);
    for (int a = 0; a < 3; ++a)
      bias[a] += rwG * rng.normal();
  }
  return run;
}

}  // namespace headscan::sim
