// The hardware pose on the simulator's robot and composite sensor (the very
// samples `headscan simulate` records, without rendering frames): a
// regression guard on the hardware-only trajectory error that the first
// version (HardwarePoseMode::Legacy, 33 to 47 mm) fails, and the honesty
// of the motion sigmas that ICP's prior uses.
#include <gtest/gtest.h>

#include <random>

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

// Mean over the frames of the angle between the estimate's and the truth's
// up in the camera frame: the constant tilt error, degrees.
double meanTiltErrorDeg(const SimRun& run, const HardwarePoseEstimator& hw) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (double t : run.frames) {
    const Eigen::Vector3d est = hw.poseAt(t)->linear().transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d truth = run.truth(t).linear().transpose() * Eigen::Vector3d::UnitZ();
    sum += est.cross(truth);
  }
  return std::asin(std::min(1.0, sum.norm() / run.frames.size())) * 180 / M_PI;
}

TEST(HardwarePoseSim, CameraUpSamplesRemoveTheFloorsLean) {
  // The simulator's floor leans the robot the same way all round the loop,
  // which the flat-floor calibration takes for an accelerometer offset. Up
  // as the camera sees it (here the truth's, 40 frames, 0.05 degree of
  // noise per frame and two frames 3 degrees off, as a plane fit that
  // caught the wrong surface gives) removes it.
  const SimRun run(1);
  const HardwarePoseEstimator flat(run.manifest, run.imu.samples, run.trajectory.odometry());
  HardwarePoseOptions o;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05 * M_PI / 180);
  for (int k = 0; k < 40; ++k) {
    const double t = run.frames[static_cast<std::size_t>(k * 299 / 39)];
    Eigen::Vector3d up = run.truth(t).linear().transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d axis = up.unitOrthogonal();
    const double off = (k == 7 || k == 23) ? 3 * M_PI / 180 : noise(rng);
    up = Eigen::AngleAxisd(off, axis) * up;
    o.camera_up.push_back({t, up});
  }
  const HardwarePoseEstimator seen(run.manifest, run.imu.samples, run.trajectory.odometry(), o);
  EXPECT_EQ(flat.calibration().accel_offset_source, "flat floor");
  EXPECT_EQ(seen.calibration().accel_offset_source, "camera up");
  EXPECT_GE(seen.calibration().camera_up_samples, 36);  // the two wrong ones left out
  EXPECT_LE(seen.calibration().camera_up_samples, 38);
  const double before = meanTiltErrorDeg(run, flat), after = meanTiltErrorDeg(run, seen);
  EXPECT_GT(before, 0.15);  // measured 0.3 on the simulator's floor
  EXPECT_LT(after, 0.05);
  // Too few samples: the flat-floor calibration stays.
  o.camera_up.resize(5);
  const HardwarePoseEstimator few(run.manifest, run.imu.samples, run.trajectory.odometry(), o);
  EXPECT_EQ(few.calibration().accel_offset_source, "flat floor");
}

}  // namespace
}  // namespace headscan::fusion
