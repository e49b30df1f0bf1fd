// The hardware pose follows an analytic circle drive from encoder ticks and
// an IMU whose gyro is biased: odometry gives the path, the complementary
// filter keeps the orientation by gravity and compass.
#include "engine/fusion/hardware_pose.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"

namespace headscan::fusion {
namespace {

struct Drive {
  WheelGeometry wheels;
  double left_rpm = 13, right_rpm = 16;
  double start_angle = -M_PI / 2;
  Pose mount = Pose::Identity();
  Eigen::Vector3d field{0.0, 19.0, -49.5};
  Eigen::Vector3d hard_iron{12.0, -7.0, 4.0};
  // Sensor errors and the floor (all off by default: the exact drive).
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  // m/s^2, sensor frame
  double slip = 0;          // fraction of the wheels' travel lost on the floor, both wheels
  double standstill_s = 0;  // the robot waits this long before driving
  double gyro_noise = 0;    // rad/s per sample
  double accel_noise = 0;   // m/s^2 per sample
  double mag_noise = 0;     // uT per sample
  bool record_hard_iron = true;

  Drive() {
    // The camera 1.1 m up, looking at the circle's centre (left of the robot), tilted down.
    mount = lookAt(Eigen::Vector3d(0, 0, 1.1), Eigen::Vector3d(0, 1.0, 0.9));
  }
  double radius() const { return circleRadius(wheels, left_rpm, right_rpm); }
  // Yaw rate the wheels' rotation commands (what the encoders imply).
  double omega() const {
    const double wl = left_rpm * 2 * M_PI / 60, wr = right_rpm * 2 * M_PI / 60;
    return wheels.wheel_radius_m * (wr - wl) / wheels.track_m;
  }
  double loop() const { return 2 * M_PI / (omega() * (1 - slip)); }
  double driving(double t) const { return std::max(0.0, t - standstill_s); }
  Pose truth(double t) const {
    // A slip both wheels share: the same circle, driven more slowly.
    const double a = start_angle + (1 - slip) * omega() * driving(t);
    Pose B = Pose::Identity();
    B.linear() = Eigen::AngleAxisd(a + M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    B.translation() = Eigen::Vector3d(radius() * std::cos(a), radius() * std::sin(a), 0);
    return B * mount;
  }
  SessionManifest manifest() const {
    SessionManifest m;
    m.robot = toJson(wheels);
    m.robot["circle_radius_m"] = radius();
    m.robot["start_angle_rad"] = start_angle;
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r)
      rows.push_back({mount(r, 0), mount(r, 1), mount(r, 2), mount(r, 3)});
    m.robot["T_base_camera"] = rows;
    if (record_hard_iron)
      m.sensor["imu"]["mag"]["hard_iron_ut"] = {hard_iron.x(), hard_iron.y(), hard_iron.z()};
    m.sensor["imu"]["mag"]["field_world_ut"] = {field.x(), field.y(), field.z()};
    return m;
  }
  std::vector<OdometrySample> odometry(double duration, double rate) const {
    std::vector<OdometrySample> out;
    for (int i = 0; i <= duration * rate; ++i) {
      const double t = i / rate;
      const double turns_l = left_rpm / 60 * driving(t), turns_r = right_rpm / 60 * driving(t);
      out.push_back({t, static_cast<std::int64_t>(std::floor(turns_l * wheels.ticks_per_rev)),
                     static_cast<std::int64_t>(std::floor(turns_r * wheels.ticks_per_rev))});
    }
    return out;
  }
  std::vector<ImuSample> imu(double duration, double rate, const Eigen::Vector3d& gyro_bias,
                             unsigned seed = 7) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n01(0.0, 1.0);
    auto noise = [&](double sigma) {
      return Eigen::Vector3d(sigma * n01(rng), sigma * n01(rng), sigma * n01(rng));
    };
    std::vector<ImuSample> out;
    for (int i = 0; i <= duration * rate; ++i) {
      ImuSample s;
      s.t = i / rate;
      const Pose T = truth(s.t);
      const Eigen::Matrix3d R = T.linear();
      const double w = s.t > standstill_s ? (1 - slip) * omega() : 0.0;
      // The camera circles the world's z axis: its centripetal acceleration.
      const Eigen::Vector3d acc(-w * w * T.translation().x(), -w * w * T.translation().y(), 0);
      s.gyro =
          mount.linear().transpose() * Eigen::Vector3d(0, 0, w) + gyro_bias + noise(gyro_noise);
      s.accel =
          R.transpose() * (acc + Eigen::Vector3d(0, 0, 9.80665)) + accel_bias + noise(accel_noise);
      s.mag = R.transpose() * field + hard_iron + noise(mag_noise);
      out.push_back(s);
    }
    return out;
  }
  // The ADXL345 / L3G4200D / HMC5883L noise of the simulator (docs/simulator.md).
  void datasheetNoise() {
    gyro_noise = 0.03 * M_PI / 180 * std::sqrt(100.0);
    accel_noise = 3.0 * 9.80665e-3;
    mag_noise = 0.2;
  }
};

double worstTranslation(const HardwarePoseEstimator& hw, const Drive& d, double T) {
  double worst = 0;
  for (double t = 0.5; t < T; t += 1.0 / 3)
    worst = std::max(worst, translationDistanceBetween(*hw.poseAt(t), d.truth(t)));
  return worst;
}

double worstRotationDeg(const HardwarePoseEstimator& hw, const Drive& d, double T, double from) {
  double worst = 0;
  for (double t = from; t < T; t += 1.0 / 3)
    worst = std::max(worst, rotationAngleBetween(*hw.poseAt(t), d.truth(t)));
  return worst * 180 / M_PI;
}

HardwarePoseOptions modeOptions(HardwarePoseMode mode) {
  HardwarePoseOptions o;
  o.mode = mode;
  return o;
}

TEST(HardwarePose, FollowsTheCircleFromTicksAndImu) {
  const Drive d;
  const double T = 60;
  const Eigen::Vector3d bias = Eigen::Vector3d(0.3, -0.5, 0.4) * M_PI / 180;  // deg/s
  const HardwarePoseEstimator hw(d.manifest(), d.imu(T, 100, bias), d.odometry(T, 50));
  ASSERT_TRUE(hw.available());
  double worst_t = 0, worst_r = 0;
  for (double t = 0.5; t < T; t += 1.0 / 3) {  // frame times between the samples
    const auto p = hw.poseAt(t);
    ASSERT_TRUE(p.has_value());
    worst_t = std::max(worst_t, translationDistanceBetween(*p, d.truth(t)));
    if (t > 10) worst_r = std::max(worst_r, rotationAngleBetween(*p, d.truth(t)));
  }
  EXPECT_LT(worst_t, 0.005);
  // The gyro alone would be 30 degrees off after a minute.
  EXPECT_LT(worst_r * 180 / M_PI, 1.0);
  EXPECT_FALSE(hw.poseAt(T + 5).has_value());
}

TEST(HardwarePose, WithoutImuOrientationComesFromOdometry) {
  const Drive d;
  HardwarePoseOptions o;
  o.use_imu = false;
  const HardwarePoseEstimator hw(d.manifest(), {}, d.odometry(30, 50), o);
  const auto p = hw.poseAt(20.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT(translationDistanceBetween(*p, d.truth(20.0)), 0.005);
  EXPECT_LT(rotationAngleBetween(*p, d.truth(20.0)) * 180 / M_PI, 0.3);
}

TEST(HardwarePose, ClockOffsetShiftsFrameTimes) {
  const Drive d;
  SessionManifest m = d.manifest();
  m.clock_offset_s = 0.25;  // the depth clock runs 0.25 s ahead of the IMU's
  const HardwarePoseEstimator hw(m, d.imu(30, 100, Eigen::Vector3d::Zero()), d.odometry(30, 50));
  const auto p = hw.poseAt(10.25);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT(translationDistanceBetween(*p, d.truth(10.0)), 0.002);
}

TEST(HardwarePose, NoOdometryMeansNoHardwarePoseAndBadRobotFieldsAreNamed) {
  const Drive d;
  EXPECT_FALSE(HardwarePoseEstimator(d.manifest(), {}, {}).available());
  SessionManifest m = d.manifest();
  m.robot.erase("T_base_camera");
  try {
    HardwarePoseEstimator(m, {}, d.odometry(5, 50));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("T_base_camera"), std::string::npos);
  }
}

TEST(HardwarePose, AccelerometerOffsetIsRecoveredFromTheLoop) {
  // An ADXL345-sized 0 g offset (25 to 35 mg per axis, a 2.5 degree tilt):
  // the mount gives the true gravity direction in the camera on the flat
  // floor, so the mean residual over the loop is the offset. Model: the
  // estimate is shrunk towards the 0 prior by T0 / (T + T0), T0 ~ 1.2 s of a
  // 130 s loop (0.3 mg here); the noise's mean is 0.03 mg; the centripetal
  // acceleration (ignored) 0.25 mg. Bound: 1 mg per axis.
  Drive d;
  d.accel_bias = Eigen::Vector3d(0.25, -0.35, 0.30);
  d.datasheetNoise();
  const double T = 1.05 * d.loop();
  const Eigen::Vector3d gyro_bias = Eigen::Vector3d(0.1, -0.05, 0.08) * M_PI / 180;
  const auto imu = d.imu(T, 100, gyro_bias);
  const auto odo = d.odometry(T, 50);
  const HardwarePoseEstimator hw(d.manifest(), imu, odo);
  ASSERT_EQ(hw.mode(), HardwarePoseMode::Offline);
  const Eigen::Vector3d err = hw.calibration().accel_bias_mps2 - d.accel_bias;
  EXPECT_LT(err.cwiseAbs().maxCoeff(), 1.0 * 9.80665e-3) << err.transpose();
  EXPECT_NEAR(hw.calibration().turns, 1.05, 0.01);
  // What it buys: the tilt. The uncalibrated filter sits on the offset's
  // 2.5 degrees; the calibrated one within a fraction of a degree.
  const HardwarePoseEstimator legacy(d.manifest(), imu, odo, modeOptions(HardwarePoseMode::Legacy));
  EXPECT_GT(worstRotationDeg(legacy, d, T, 10), 1.5);
  EXPECT_LT(worstRotationDeg(hw, d, T, 10), 0.3);
}

TEST(HardwarePose, SlipScaleIsRecoveredFromTheLoopHeading) {
  // 1 % slip on both wheels, invisible to the encoders: the IMU's heading
  // change over the loop is 0.99 of the wheels'. Bound on the scale from
  // the heading's error (~0.1 degree at each end of 380 degrees): 0.1 %.
  Drive d;
  d.slip = 0.01;
  d.datasheetNoise();
  const double T = 1.05 * d.loop();
  const auto imu = d.imu(T, 100, Eigen::Vector3d(0.05, 0.1, -0.1) * M_PI / 180);
  const auto odo = d.odometry(T, 50);
  const HardwarePoseEstimator hw(d.manifest(), imu, odo);
  EXPECT_NEAR(hw.calibration().odometry_scale, 0.99, 0.001);
  // Dead reckoning without the scale is 1 % of the 6.6 m path off at the end.
  const HardwarePoseEstimator legacy(d.manifest(), imu, odo, modeOptions(HardwarePoseMode::Legacy));
  EXPECT_GT(worstTranslation(legacy, d, T), 0.03);
  EXPECT_LT(worstTranslation(hw, d, T), 0.008);
}

TEST(HardwarePose, HardIronIsFoundFromTheLoopWhenNotRecorded) {
  // The horizontal field turns once round the camera over a loop: the
  // circle it draws is centred on the board's own field. Only the part
  // across the mount's up axis is observable (and used).
  Drive d;
  d.record_hard_iron = false;
  d.datasheetNoise();
  const double T = 1.05 * d.loop();
  const HardwarePoseEstimator hw(d.manifest(), d.imu(T, 100, Eigen::Vector3d::Zero()),
                                 d.odometry(T, 50));
  EXPECT_EQ(hw.calibration().hard_iron_source, "loop");
  const Eigen::Vector3d up = d.mount.linear().transpose() * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d err = hw.calibration().hard_iron_ut - d.hard_iron;
  err -= err.dot(up) * up;
  EXPECT_LT(err.norm(), 0.3) << err.transpose();
  EXPECT_LT(worstRotationDeg(hw, d, T, 10), 0.5);
}

TEST(HardwarePose, StandstillBeforeDrivingCalibratesTheGyro) {
  // 2 s still (no encoder pulse): the mean gyro is its bias, to the noise's
  // 0.3 deg/s per sample / sqrt(200) = 0.02 deg/s; bound 3 sigma.
  Drive d;
  d.standstill_s = 2.0;
  d.datasheetNoise();
  const Eigen::Vector3d bias = Eigen::Vector3d(0.3, -0.2, 0.25) * M_PI / 180;
  const HardwarePoseEstimator hw(d.manifest(), d.imu(40, 100, bias), d.odometry(40, 50));
  EXPECT_NEAR(hw.calibration().standstill_s, 2.0, 0.05);
  EXPECT_LT((hw.calibration().gyro_bias_radps - bias).cwiseAbs().maxCoeff() * 180 / M_PI, 0.065);
  // No standstill, no such calibration.
  const Drive moving;
  const HardwarePoseEstimator hw2(moving.manifest(), moving.imu(20, 100, bias),
                                  moving.odometry(20, 50));
  EXPECT_EQ(hw2.calibration().standstill_s, 0.0);
}

TEST(HardwarePose, CausalPosesUseOnlyThePast) {
  // The causal pose at 30 s is the same whether the session goes on to 130 s
  // or stops at 40 s: nothing after it entered (the live scan's condition).
  Drive d;
  d.accel_bias = Eigen::Vector3d(0.2, 0.3, -0.1);
  d.slip = 0.01;
  d.datasheetNoise();
  const double T = d.loop();
  const auto imu = d.imu(T, 100, Eigen::Vector3d::Zero());
  const auto odo = d.odometry(T, 50);
  std::vector<ImuSample> imu40;
  std::vector<OdometrySample> odo40;
  for (const auto& s : imu)
    if (s.t <= 40) imu40.push_back(s);
  for (const auto& s : odo)
    if (s.t <= 40) odo40.push_back(s);
  const auto o = modeOptions(HardwarePoseMode::Causal);
  const HardwarePoseEstimator full(d.manifest(), imu, odo, o);
  const HardwarePoseEstimator part(d.manifest(), imu40, odo40, o);
  for (double t : {5.0, 17.3, 30.0}) {
    EXPECT_LT(translationDistanceBetween(*full.poseAt(t), *part.poseAt(t)), 1e-9) << t;
    EXPECT_LT(rotationAngleBetween(*full.poseAt(t), *part.poseAt(t)), 1e-9) << t;
  }
  // The offline estimate, by contrast, uses the whole loop.
  const HardwarePoseEstimator off_full(d.manifest(), imu, odo);
  const HardwarePoseEstimator off_part(d.manifest(), imu40, odo40);
  EXPECT_GT(translationDistanceBetween(*off_full.poseAt(30), *off_part.poseAt(30)), 1e-6);
}

TEST(HardwarePose, MotionBetweenFramesComesWithItsSigma) {
  Drive d;
  d.datasheetNoise();
  const HardwarePoseEstimator hw(d.manifest(), d.imu(40, 100, Eigen::Vector3d::Zero()),
                                 d.odometry(40, 50));
  const auto m = hw.motionBetween(20.0, 20.5);
  ASSERT_TRUE(m.has_value());
  const Pose expect = d.truth(20.0).inverse() * d.truth(20.5);
  EXPECT_LT(translationDistanceBetween(m->delta, expect), 0.002);
  EXPECT_LT(rotationAngleBetween(m->delta, expect), 0.002);
  // Between frames half a second apart: sub-millimetre, hundredths of a degree.
  EXPECT_GT(m->sigma.translation_m.minCoeff(), 0.0);
  EXPECT_LT(m->sigma.translation_m.maxCoeff(), 0.003);
  EXPECT_GT(m->sigma.rotation_rad.minCoeff(), 0.0);
  EXPECT_LT(m->sigma.rotation_rad.maxCoeff() * 180 / M_PI, 0.2);
  // Longer motions are less certain; the absolute pose's sigma grows with the path.
  const auto longer = hw.motionBetween(20.0, 30.0);
  EXPECT_GT(longer->sigma.translation_m.norm(), m->sigma.translation_m.norm());
  EXPECT_GT(hw.sigmaAt(35.0)->translation_m.norm(), hw.sigmaAt(2.0)->translation_m.norm());
  EXPECT_FALSE(hw.motionBetween(20.0, 100.0).has_value());
}

TEST(HardwarePose, ModesByNameAndDecreasingTimesAreNamed) {
  EXPECT_EQ(hardwarePoseModeFromString("causal"), HardwarePoseMode::Causal);
  EXPECT_EQ(toString(hardwarePoseModeFromString("legacy")), "legacy");
  EXPECT_THROW(hardwarePoseModeFromString("kalman"), InputError);
  const Drive d;
  auto odo = d.odometry(5, 50);
  std::swap(odo[10], odo[11]);
  try {
    HardwarePoseEstimator(d.manifest(), {}, odo);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("odometry.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace headscan::fusion
