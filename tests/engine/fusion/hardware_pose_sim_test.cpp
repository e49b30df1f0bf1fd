// The hardware pose on the simulator's robot and composite sensor (the very
// samples `headscan simulate` records, without rendering frames): a
// regression guard on the hardware-only trajectory error that the first
// version (HardwarePoseMode::Legacy, 33 to 47 mm) fails, and the honesty
// of the motion sigmas that ICP's prior uses.
#include <gtest/gtest.h>

#include "devices/sim/imu_sim.h"
#include "devices/sim/robot_sim.h"
#include "engine/fusion/hardware_pose.h"

namespace headscan::fusion {
namespace {

struct SimRun {
  SessionManifest manifest;
  sim::RobotTrajectory trajectory;
  Pose mount;
  sim::ImuRun imu;
  std::vector<double> frames;

  explicit SimRun(std::uint64_t seed) {
    // The table scene's geometry with the built-in bust (devices/sim/scene.cpp).
    const sim::RobotParams rp;
    const double sensor_height = 1.16;
    const Eigen::Vector3d target(0, 0, 1.08);
    const double loop =
        headscan::loopPeriod(rp.wheels, rp.left_rpm, rp.right_rpm) / (1.0 - rp.slip_mean);
    const double duration = loop * (1 + 15.0 / 360);
    trajectory = sim::simulateRobot(rp, duration, seed);
    mount = sim::cameraMount(rp, sensor_height, target);
    const sim::ImuParams ip;
    imu = sim::simulateImu(ip, trajectory, mount, seed);
    manifest.robot = rp.toJson();
    manifest.robot["sensor_height_m"] = sensor_height;
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r)
      rows.push_back({mount(r, 0), mount(r, 1), mount(r, 2), mount(r, 3)});
    manifest.robot["T_base_camera"] = rows;
    manifest.sensor["imu"] = ip.toJson();
    for (int i = 0; i < 300; ++i)
      frames.push_back(std::floor(i * duration * 30 / 299) / 30);
  }
  Pose truth(double t) const { return trajectory.basePose(t) * mount; }

  // Unaligned RMSE of camera positions at the frame times, as `reconstruct`
  // reports it for simulated sessions.
  double ate(const HardwarePoseEstimator& hw) const {
    double se = 0;
    for (double t : frames)
      se += std::pow(translationDistanceBetween(*hw.poseAt(t), truth(t)), 2);
    return std::sqrt(se / frames.size());
  }
};

TEST(HardwarePoseSim, HardwareOnlyTrajectoryErrorIsWellBelowTheFirstVersions) {
  for (std::uint64_t seed : {1u, 2u}) {
    const SimRun run(seed);
    HardwarePoseOptions legacy;
    legacy.mode = HardwarePoseMode::Legacy;
    const HardwarePoseEstimator old_hw(run.manifest, run.imu.samples, run.trajectory.odometry(),
                                       legacy);
    const HardwarePoseEstimator hw(run.manifest, run.imu.samples, run.trajectory.odometry());
    const double ate_old = run.ate(old_hw), ate_new = run.ate(hw);
    // Measured (bench_hwpose): legacy 33 / 47 mm, offline about 12 mm.
    EXPECT_GT(ate_old, 0.025) << seed;
    EXPECT_LT(ate_new, 0.020) << seed;
    EXPECT_LT(ate_new, 0.6 * ate_old) << seed;
    // The slip (1 % mean) is found from the loop.
    EXPECT_NEAR(hw.calibration().odometry_scale, 0.99, 0.006) << seed;
  }
}

TEST(HardwarePoseSim, MotionSigmasMatchTheErrors) {
  // Between consecutive frames (0.44 s), the RMS of error / sigma per axis
  // should be about 1: neither overconfident (ICP would trust a wrong prior)
  // nor vague (the prior would not help).
  const SimRun run(3);
  const HardwarePoseEstimator hw(run.manifest, run.imu.samples, run.trajectory.odometry());
  double zt = 0, zr = 0;
  int n = 0;
  for (std::size_t i = 1; i < run.frames.size(); ++i) {
    const double t0 = run.frames[i - 1], t1 = run.frames[i];
    const auto m = hw.motionBetween(t0, t1);
    ASSERT_TRUE(m.has_value());
    const Pose g0 = run.truth(t0);
    const Pose gd = g0.inverse() * run.truth(t1);
    const Eigen::Vector3d et = g0.linear() * (m->delta.translation() - gd.translation());
    const Eigen::AngleAxisd ea(gd.linear().transpose() * m->delta.linear());
    const Eigen::Vector3d er = g0.linear() * (ea.angle() * ea.axis());
    zt += et.cwiseQuotient(m->sigma.translation_m).squaredNorm() / 3;
    zr += er.cwiseQuotient(m->sigma.rotation_rad).squaredNorm() / 3;
    ++n;
  }
  zt = std::sqrt(zt / n);
  zr = std::sqrt(zr / n);
  EXPECT_GT(zt, 0.3);
  EXPECT_LT(zt, 2.0);
  EXPECT_GT(zr, 0.3);
  EXPECT_LT(zr, 2.0);
}

}  // namespace
}  // namespace headscan::fusion
