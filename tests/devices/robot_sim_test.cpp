// The simulated robot: the circle the paper's wheel speeds drive, loop
// closure under PID control with motor noise and slip, the uneven floor,
// and encoder odometry.

#include <gtest/gtest.h>

#include <cmath>

#include "devices/sim/robot_sim.h"
#include "engine/core/error.h"

namespace headscan::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Least-squares circle centre and mean radius of the camera path (Kasa fit).
struct Circle {
  Eigen::Vector2d centre;
  double radius = 0;
  double worst = 0;  // largest |distance - radius|
};
Circle fitCircle(const std::vector<Eigen::Vector2d>& p) {
  Eigen::MatrixXd A(p.size(), 3);
  Eigen::VectorXd b(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    A(i, 0) = 2 * p[i].x();
    A(i, 1) = 2 * p[i].y();
    A(i, 2) = 1;
    b(i) = p[i].squaredNorm();
  }
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
  Circle c;
  c.centre = x.head<2>();
  c.radius = std::sqrt(x(2) + c.centre.squaredNorm());
  for (const auto& q : p)
    c.worst = std::max(c.worst, std::abs((q - c.centre).norm() - c.radius));
  return c;
}

TEST(RobotSim, CameraLoopHasOneMetreRadiusAndCloses) {
  RobotParams p;  // the paper's 13 / 16 rpm, default geometry, noise and slip on
  const double period = loopPeriod(p.wheels, p.left_rpm, p.right_rpm) / (1 - p.slip_mean);
  const RobotTrajectory tr = simulateRobot(p, period * 1.05, 42);
  const Pose mount = cameraMount(p, 1.1, Eigen::Vector3d(0, 0, 1.0));
  std::vector<Eigen::Vector2d> path;
  for (double t = 0; t <= period; t += 0.25)
    path.push_back((tr.basePose(t) * mount).translation().head<2>());
  const Circle c = fitCircle(path);
  EXPECT_NEAR(c.radius, 1.0, 0.05);
  EXPECT_LT(c.centre.norm(), 0.05);  // round the subject's axis
  EXPECT_LT(c.worst, 0.05);
  // Closure: after one loop period the camera is back where it started,
  // looking the same way.
  const Pose start = tr.basePose(0) * mount;
  const Pose end = tr.basePose(period) * mount;
  EXPECT_LT((end.translation() - start.translation()).norm(), 0.05);
  EXPECT_LT(rotationAngleBetween(start, end), 3.0 * kPi / 180);
  // The camera keeps the subject's axis in front of it all the way round:
  // the angle between its optical axis and the direction to the axis stays small.
  for (double t = 0; t <= period; t += 2.0) {
    const Pose T = tr.basePose(t) * mount;
    const Eigen::Vector3d toAxis = Eigen::Vector3d(0, 0, 1.0) - T.translation();
    const double angle = std::acos(T.linear().col(2).dot(toAxis.normalized()));
    EXPECT_LT(angle, 5.0 * kPi / 180) << "t = " << t;
  }
}

TEST(RobotSim, PidHoldsTheWheelSpeedsDespiteNoise) {
  RobotParams p;
  const RobotTrajectory tr = simulateRobot(p, 30.0, 3);
  const auto& odo = tr.odometry();
  ASSERT_GT(odo.size(), 1000u);
  EXPECT_NEAR(odo.back().t, 30.0, 0.03);
  // Mean speeds over 30 s from the encoders: 13 and 16 rpm within a pulse.
  const double revsL = static_cast<double>(odo.back().left_ticks) / p.wheels.ticks_per_rev;
  const double revsR = static_cast<double>(odo.back().right_ticks) / p.wheels.ticks_per_rev;
  EXPECT_NEAR(revsL / 0.5, 13.0, 0.05);
  EXPECT_NEAR(revsR / 0.5, 16.0, 0.05);
  // Ticks are cumulative and never run backwards.
  for (std::size_t i = 1; i < odo.size(); ++i) {
    ASSERT_GE(odo[i].left_ticks, odo[i - 1].left_ticks);
    ASSERT_GT(odo[i].t, odo[i - 1].t);
  }
  // The noise is real: instantaneous speeds wander round the target.
  double spread = 0;
  for (const auto& s : tr.states())
    spread = std::max(spread, std::abs(s.right_radps - 16 * 2 * kPi / 60));
  EXPECT_GT(spread, 0.005);
  EXPECT_LT(spread, 0.3);
}

TEST(RobotSim, EncoderOdometryTracksTheTruthUpToSlip) {
  RobotParams p;
  const double period = loopPeriod(p.wheels, p.left_rpm, p.right_rpm);
  const RobotTrajectory tr = simulateRobot(p, period * 0.5, 8);
  PlanarPose dead;
  const PlanarPose truth0 = tr.planarPose(0);
  dead = truth0;
  const auto& odo = tr.odometry();
  for (std::size_t i = 1; i < odo.size(); ++i)
    dead = integrateTicks(p.wheels, dead, odo[i].left_ticks - odo[i - 1].left_ticks,
                          odo[i].right_ticks - odo[i - 1].right_ticks);
  const PlanarPose truth = tr.planarPose(odo.back().t);
  const double err = std::hypot(dead.x - truth.x, dead.y - truth.y);
  // Half a loop is pi metres of path; 1 % slip makes odometry run ahead by
  // about 3 cm, which it must show (the slip is invisible to the encoders)
  // but not much more.
  EXPECT_GT(err, 0.01);
  EXPECT_LT(err, 0.08);
  // Without slip and noise the dead reckoning is exact to the pulse.
  RobotParams ideal = p;
  ideal.slip_mean = ideal.slip_sigma = ideal.motor_noise_radps = 0;
  const RobotTrajectory tr2 = simulateRobot(ideal, period * 0.5, 8);
  dead = tr2.planarPose(0);
  for (std::size_t i = 1; i < tr2.odometry().size(); ++i)
    dead = integrateTicks(ideal.wheels, dead,
                          tr2.odometry()[i].left_ticks - tr2.odometry()[i - 1].left_ticks,
                          tr2.odometry()[i].right_ticks - tr2.odometry()[i - 1].right_ticks);
  const PlanarPose t2 = tr2.planarPose(tr2.odometry().back().t);
  EXPECT_LT(std::hypot(dead.x - t2.x, dead.y - t2.y), 0.005);
}

TEST(RobotSim, UnevenFloorTiltsTheRobotSlightly) {
  RobotParams p;
  const RobotTrajectory tr = simulateRobot(p, 60.0, 1);
  double maxTilt = 0, maxZ = 0;
  for (double t = 0; t < 60; t += 0.1) {
    const Pose T = tr.basePose(t);
    maxTilt = std::max(maxTilt, std::acos(std::min(1.0, T.linear()(2, 2))));
    maxZ = std::max(maxZ, std::abs(T.translation().z()));
  }
  EXPECT_GT(maxTilt, 0.2 * kPi / 180);
  EXPECT_LT(maxTilt, 2.5 * kPi / 180);
  EXPECT_GT(maxZ, 0.001);
  EXPECT_LE(maxZ, 2 * p.floor.amplitude_m + 1e-9);
}

TEST(RobotSim, SameSeedSameRunAndBadParametersAreRejected) {
  RobotParams p;
  const RobotTrajectory a = simulateRobot(p, 5.0, 77);
  const RobotTrajectory b = simulateRobot(p, 5.0, 77);
  const RobotTrajectory c = simulateRobot(p, 5.0, 78);
  ASSERT_EQ(a.states().size(), b.states().size());
  EXPECT_EQ(a.states().back().pose.x, b.states().back().pose.x);
  EXPECT_NE(a.states().back().pose.x, c.states().back().pose.x);
  RobotParams bad = p;
  bad.left_rpm = bad.right_rpm;
  EXPECT_THROW(simulateRobot(bad, 5.0, 1), InputError);
  bad = p;
  bad.wheels.ticks_per_rev = 0;
  EXPECT_THROW(simulateRobot(bad, 5.0, 1), InputError);
  EXPECT_THROW(simulateRobot(p, -1.0, 1), InputError);
}

}  // namespace
}  // namespace headscan::sim
