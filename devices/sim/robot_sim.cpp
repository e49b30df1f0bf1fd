#include "devices/sim/robot_sim.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "devices/sim/random.h"
#include "engine/core/error.h"

namespace headscan::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr std::uint64_t kStreamRobot = 11;
}  // namespace

double FloorParams::height(double x, double y) const {
  if (amplitude_m == 0) return 0;
  const double k1 = kTwoPi / wavelength_m;
  const double k2 = kTwoPi / (0.61 * wavelength_m);
  return amplitude_m *
         (std::sin(k1 * (0.8 * x + 0.6 * y)) + std::sin(k2 * (-0.5 * x + 0.866 * y) + 1.3));
}

Eigen::Vector2d FloorParams::gradient(double x, double y) const {
  if (amplitude_m == 0) return Eigen::Vector2d::Zero();
  const double k1 = kTwoPi / wavelength_m;
  const double k2 = kTwoPi / (0.61 * wavelength_m);
  const double c1 = amplitude_m * k1 * std::cos(k1 * (0.8 * x + 0.6 * y));
  const double c2 = amplitude_m * k2 * std::cos(k2 * (-0.5 * x + 0.866 * y) + 1.3);
  return {0.8 * c1 - 0.5 * c2, 0.6 * c1 + 0.866 * c2};
}

nlohmann::json RobotParams::toJson() const {
  nlohmann::json j = headscan::toJson(wheels);
  j["model"] = "two-wheel differential drive, PID wheel speed loop";
  j["left_rpm"] = left_rpm;
  j["right_rpm"] = right_rpm;
  j["circle_radius_m"] = circleRadius(wheels, left_rpm, right_rpm);
  j["loop_period_s"] = loopPeriod(wheels, left_rpm, right_rpm);
  j["physics_rate_hz"] = physics_rate_hz;
  j["control_rate_hz"] = control_rate_hz;
  j["pid"] = {{"kp", kp}, {"ki", ki}, {"kd", kd}};
  j["motor_tau_s"] = motor_tau_s;
  j["motor_noise_radps_per_sqrt_s"] = motor_noise_radps;
  j["slip"] = {{"mean", slip_mean}, {"sigma", slip_sigma}, {"correlation_s", slip_corr_s}};
  j["start_angle_rad"] = start_angle_rad;
  j["floor"] = {{"amplitude_m", floor.amplitude_m}, {"wavelength_m", floor.wavelength_m}};
  j["base_frame"] = "x forward, y left, z up; origin at the axle midpoint on the floor";
  return j;
}

std::string RobotParams::validate() const {
  if (std::string why = wheels.validate(); !why.empty()) return why;
  std::ostringstream why;
  if (!(left_rpm > 0) || !(right_rpm > 0) || left_rpm > 200 || right_rpm > 200 ||
      left_rpm == right_rpm)
    why << "wheel speeds " << left_rpm << " / " << right_rpm
        << " rpm must be in (0, 200] and differ";
  else if (!(physics_rate_hz >= 100) || !(control_rate_hz > 0) || control_rate_hz > physics_rate_hz)
    why << "rates must satisfy 100 <= physics and 0 < control <= physics";
  else if (!(motor_tau_s > 0) || motor_noise_radps < 0 || slip_sigma < 0 || !(slip_corr_s > 0) ||
           slip_mean < 0 || slip_mean >= 0.5)
    why << "motor and slip parameters out of range";
  return why.str();
}

RobotTrajectory simulateRobot(const RobotParams& p, double duration_s, std::uint64_t seed) {
  if (const std::string why = p.validate(); !why.empty())
    throw InputError(std::string("robot"), why);
  if (!(duration_s > 0) || duration_s > 3600)
    throw InputError(std::string("robot"), "duration must be in (0, 3600] s");
  RobotTrajectory tr;
  tr.params_ = p;
  Rng rng(seed, kStreamRobot);
  const double dt = 1.0 / p.physics_rate_hz;
  const int stepsPerControl =
      std::max(1, static_cast<int>(std::lround(p.physics_rate_hz / p.control_rate_hz)));
  const double controlDt = stepsPerControl * dt;
  const auto steps = static_cast<std::size_t>(std::ceil(duration_s / dt));
  const double targetL = p.left_rpm * kTwoPi / 60.0;
  const double targetR = p.right_rpm * kTwoPi / 60.0;
  const double rad = p.circle_radius_m;
  const double perTick = kTwoPi / p.wheels.ticks_per_rev;

  RobotState s;
  s.pose.x = rad * std::cos(p.start_angle_rad);
  s.pose.y = rad * std::sin(p.start_angle_rad);
  s.pose.heading = p.start_angle_rad + kTwoPi / 4;  // tangent, centre on the left
  s.left_radps = targetL;                           // the run starts with the wheels up to speed
  s.right_radps = targetR;
  double cmdL = targetL, cmdR = targetR;
  double intL = 0, intR = 0, prevErrL = 0, prevErrR = 0;
  std::int64_t lastTicksL = 0, lastTicksR = 0;
  double slipL = 0, slipR = 0;
  const double slipDecay = std::exp(-dt / p.slip_corr_s);
  const double slipKick = p.slip_sigma * std::sqrt(1 - slipDecay * slipDecay);
  tr.states_.reserve(steps + 1);
  tr.odometry_.reserve(steps / stepsPerControl + 2);
  tr.states_.push_back(s);
  tr.odometry_.push_back({0.0, 0, 0});
  const auto ticks = [perTick](double angle) {
    return static_cast<std::int64_t>(std::floor(angle / perTick));
  };
  for (std::size_t k = 1; k <= steps; ++k) {
    // Motors: first order towards the command, plus a white disturbance.
    const double noiseScale = p.motor_noise_radps * std::sqrt(dt);
    s.left_radps += (cmdL - s.left_radps) * (dt / p.motor_tau_s) + noiseScale * rng.normal();
    s.right_radps += (cmdR - s.right_radps) * (dt / p.motor_tau_s) + noiseScale * rng.normal();
    slipL = slipDecay * slipL + slipKick * rng.normal();
    slipR = slipDecay * slipR + slipKick * rng.normal();
    const double dl = s.left_radps * dt;
    const double dr = s.right_radps * dt;
    s.left_angle += dl;
    s.right_angle += dr;
    const double r = p.wheels.wheel_radius_m;
    s.pose = integrateArc(p.wheels, s.pose, dl * r * (1 - p.slip_mean - slipL),
                          dr * r * (1 - p.slip_mean - slipR));
    s.t = static_cast<double>(k) * dt;
    tr.states_.push_back(s);
    if (k % static_cast<std::size_t>(stepsPerControl) == 0) {
      // The Arduino's loop: speed from pulses counted over the period, PID
      // with feed-forward of the target speed.
      const std::int64_t tl = ticks(s.left_angle);
      const std::int64_t trk = ticks(s.right_angle);
      const double measL = static_cast<double>(tl - lastTicksL) * perTick / controlDt;
      const double measR = static_cast<double>(trk - lastTicksR) * perTick / controlDt;
      lastTicksL = tl;
      lastTicksR = trk;
      const double eL = targetL - measL;
      const double eR = targetR - measR;
      intL += eL * controlDt;
      intR += eR * controlDt;
      cmdL = targetL + p.kp * eL + p.ki * intL + p.kd * (eL - prevErrL) / controlDt;
      cmdR = targetR + p.kp * eR + p.ki * intR + p.kd * (eR - prevErrR) / controlDt;
      prevErrL = eL;
      prevErrR = eR;
      tr.odometry_.push_back({s.t, tl, trk});
    }
  }
  return tr;
}

PlanarPose RobotTrajectory::planarPose(double t) const {
  const double dt = 1.0 / params_.physics_rate_hz;
  const double f = std::clamp(t / dt, 0.0, static_cast<double>(states_.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(f), states_.size() - 2);
  const double a = f - static_cast<double>(i);
  const PlanarPose& p0 = states_[i].pose;
  const PlanarPose& p1 = states_[i + 1].pose;
  return {p0.x + a * (p1.x - p0.x), p0.y + a * (p1.y - p0.y),
          p0.heading + a * (p1.heading - p0.heading)};
}

namespace {
Pose basePoseOnFloor(const FloorParams& floor, const PlanarPose& q) {
  // The base stands on the local tangent plane of the floor: its z axis is
  // the floor normal, its heading the planar heading projected onto it.
  const Eigen::Vector2d g = floor.gradient(q.x, q.y);
  const Eigen::Vector3d n = Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
  const Eigen::Vector3d f0(std::cos(q.heading), std::sin(q.heading), 0.0);
  const Eigen::Vector3d fx = (f0 - f0.dot(n) * n).normalized();
  Pose T = Pose::Identity();
  T.linear().col(0) = fx;
  T.linear().col(1) = n.cross(fx);
  T.linear().col(2) = n;
  T.translation() = Eigen::Vector3d(q.x, q.y, floor.height(q.x, q.y));
  return T;
}
}  // namespace

Pose RobotTrajectory::basePose(double t) const {
  return basePoseOnFloor(params_.floor, planarPose(t));
}

Pose cameraMount(const RobotParams& p, double sensor_height_m, const Eigen::Vector3d& target) {
  PlanarPose start;
  start.x = p.circle_radius_m * std::cos(p.start_angle_rad);
  start.y = p.circle_radius_m * std::sin(p.start_angle_rad);
  start.heading = p.start_angle_rad + kTwoPi / 4;
  FloorParams flat;
  flat.amplitude_m = 0;
  const Pose base = basePoseOnFloor(flat, start);
  const Pose cam = lookAt(Eigen::Vector3d(start.x, start.y, sensor_height_m), target);
  return base.inverse() * cam;
}

}  // namespace headscan::sim
