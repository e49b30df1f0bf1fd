// The composite sensor: integrating the gyroscope alone drifts as its
// configured bias, bias walk and white noise say; gravity and the Earth's
// field show up where they should.

#include <gtest/gtest.h>

#include <cmath>

#include "devices/sim/imu_sim.h"

namespace headscan::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

// Orientation from the gyroscope alone, started at the true orientation.
Eigen::Matrix3d integrateGyro(const std::vector<ImuSample>& s, const Eigen::Matrix3d& R0,
                              double until) {
  Eigen::Matrix3d R = R0;
  for (std::size_t i = 0; i + 1 < s.size() && s[i + 1].t <= until; ++i) {
    const double dt = s[i + 1].t - s[i].t;
    const Eigen::Vector3d w = 0.5 * (s[i].gyro + s[i + 1].gyro) * dt;
    if (w.norm() > 0) R = R * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  }
  return R;
}

struct Rig {
  RobotParams robot;
  RobotTrajectory trajectory;
  Pose mount;
  explicit Rig(double duration, std::uint64_t seed = 5) {
    trajectory = simulateRobot(robot, duration, seed);
    mount = cameraMount(robot, 1.1, Eigen::Vector3d(0, 0, 1.0));
  }
  Pose camera(double t) const { return trajectory.basePose(t) * mount; }
};

double driftAngle(const Rig& rig, const ImuRun& run, double until) {
  const double t0 = run.samples.front().t;
  const Eigen::Matrix3d R = integrateGyro(run.samples, rig.camera(t0).linear(), until);
  const double tEnd = [&] {
    double t = t0;
    for (const auto& s : run.samples)
      if (s.t <= until) t = s.t;
    return t;
  }();
  return Eigen::AngleAxisd(rig.camera(tEnd).linear().transpose() * R).angle();
}

TEST(ImuSim, IdealGyroIntegratesToTheTrueOrientation) {
  const Rig rig(40.0);
  const ImuRun run = simulateImu(ImuParams::ideal(), rig.trajectory, rig.mount, 1);
  ASSERT_GT(run.samples.size(), 3900u);
  // The robot turned about 2 rad in 40 s; the integration is off by a tiny fraction.
  EXPECT_LT(driftAngle(rig, run, 40.0), 0.2 * kDeg);
}

TEST(ImuSim, ConstantBiasDriftsLinearly) {
  const Rig rig(40.0);
  ImuParams p = ImuParams::ideal();
  p.gyro_bias_dps = Eigen::Vector3d(0.0, 0.3, 0.0);  // about the camera's vertical axis
  const ImuRun run = simulateImu(p, rig.trajectory, rig.mount, 1);
  for (double t : {10.0, 20.0, 40.0})
    EXPECT_NEAR(driftAngle(rig, run, t), 0.3 * kDeg * t, 0.04 * 0.3 * kDeg * t) << t;
}

TEST(ImuSim, WhiteNoiseGivesAngleRandomWalk) {
  const Rig rig(30.0);
  ImuParams p = ImuParams::ideal();
  p.gyro_noise_density_dps = 0.03;  // L3G4200D
  // Over many seeds, each axis' angle error after T has std N * sqrt(T).
  double ss = 0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const ImuRun run = simulateImu(p, rig.trajectory, rig.mount, seed);
    const Eigen::Matrix3d R =
        integrateGyro(run.samples, rig.camera(run.samples.front().t).linear(), 30.0);
    const Eigen::AngleAxisd e(rig.camera(run.samples.back().t).linear().transpose() * R);
    const Eigen::Vector3d v = e.angle() * e.axis();
    for (int a = 0; a < 3; ++a, ++n)
      ss += v[a] * v[a];
  }
  const double measured = std::sqrt(ss / n);
  const double expected = 0.03 * kDeg * std::sqrt(30.0);
  EXPECT_NEAR(measured, expected, 0.2 * expected);
}

TEST(ImuSim, BiasRandomWalkGrowsAsTimeToTheThreeHalves) {
  const Rig rig(30.0);
  ImuParams p = ImuParams::ideal();
  p.gyro_bias_rw_dps = 0.01;
  double ss = 0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const ImuRun run = simulateImu(p, rig.trajectory, rig.mount, seed);
    const Eigen::Matrix3d R =
        integrateGyro(run.samples, rig.camera(run.samples.front().t).linear(), 30.0);
    const Eigen::AngleAxisd e(rig.camera(run.samples.back().t).linear().transpose() * R);
    const Eigen::Vector3d v = e.angle() * e.axis();
    for (int a = 0; a < 3; ++a, ++n)
      ss += v[a] * v[a];
  }
  // Integral of a Wiener process of rate s over T: std s * T^1.5 / sqrt(3).
  const double expected = 0.01 * kDeg * std::pow(30.0, 1.5) / std::sqrt(3.0);
  EXPECT_NEAR(std::sqrt(ss / n), expected, 0.25 * expected);
}

TEST(ImuSim, AccelerometerSeesGravityAndCompassTheLocalField) {
  const Rig rig(10.0);
  const ImuParams ideal = ImuParams::ideal();
  const ImuRun run = simulateImu(ideal, rig.trajectory, rig.mount, 1);
  // Specific force points up (away from the floor) in the world: on
  // average exactly gravity; sample by sample the robot's vibration (motor
  // noise) adds a few cm/s^2.
  Eigen::Vector3d meanUp = Eigen::Vector3d::Zero();
  for (const ImuSample& s : run.samples) {
    const Pose T = rig.camera(s.t);
    const Eigen::Vector3d up = T.linear() * s.accel;
    meanUp += up;
    EXPECT_NEAR(up.z(), 9.80665, 0.1);
    EXPECT_LT(up.head<2>().norm(), 0.15);
    EXPECT_LT((T.linear() * s.mag - ideal.mag_field_world_ut).norm(), 1e-6);
  }
  meanUp /= static_cast<double>(run.samples.size());
  EXPECT_NEAR(meanUp.z(), 9.80665, 0.002);
  EXPECT_LT(meanUp.head<2>().norm(), 0.005);
  // With the defaults the hard-iron offset shifts the compass and the noise is real.
  ImuParams p;
  const ImuRun noisy = simulateImu(p, rig.trajectory, rig.mount, 1);
  ASSERT_EQ(noisy.samples.size(), run.samples.size());
  Eigen::Vector3d meanDiff = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < run.samples.size(); ++i)
    meanDiff += noisy.samples[i].mag - run.samples[i].mag;
  meanDiff /= static_cast<double>(run.samples.size());
  EXPECT_LT((meanDiff - p.mag_hard_iron_ut).norm(), 0.05);
  // Samples have their own clock: 100 Hz from t0, not on camera frame times.
  EXPECT_NEAR(noisy.samples[1].t - noisy.samples[0].t, 0.01, 1e-12);
  EXPECT_NEAR(noisy.samples[0].t, p.t0_s, 1e-12);
}

}  // namespace
}  // namespace headscan::sim
