// The hardware pose follows an analytic circle drive from encoder ticks and
// an IMU whose gyro is biased: odometry gives the path, the complementary
// filter keeps the orientation by gravity and compass.
#include "engine/fusion/hardware_pose.h"

#include <gtest/gtest.h>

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

  Drive() {
    // The camera 1.1 m up, looking at the circle's centre (left of the robot), tilted down.
    mount = lookAt(Eigen::Vector3d(0, 0, 1.1), Eigen::Vector3d(0, 1.0, 0.9));
  }
  double radius() const { return circleRadius(wheels, left_rpm, right_rpm); }
  double omega() const {
    const double wl = left_rpm * 2 * M_PI / 60, wr = right_rpm * 2 * M_PI / 60;
    return wheels.wheel_radius_m * (wr - wl) / wheels.track_m;
  }
  Pose truth(double t) const {
    const double a = start_angle + omega() * t;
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
    m.sensor["imu"]["mag"]["hard_iron_ut"] = {hard_iron.x(), hard_iron.y(), hard_iron.z()};
    m.sensor["imu"]["mag"]["field_world_ut"] = {field.x(), field.y(), field.z()};
    return m;
  }
  std::vector<OdometrySample> odometry(double duration, double rate) const {
    std::vector<OdometrySample> out;
    for (int i = 0; i <= duration * rate; ++i) {
      const double t = i / rate;
      const double turns_l = left_rpm / 60 * t, turns_r = right_rpm / 60 * t;
      out.push_back({t, static_cast<std::int64_t>(std::floor(turns_l * wheels.ticks_per_rev)),
                     static_cast<std::int64_t>(std::floor(turns_r * wheels.ticks_per_rev))});
    }
    return out;
  }
  std::vector<ImuSample> imu(double duration, double rate, const Eigen::Vector3d& gyro_bias) const {
    std::vector<ImuSample> out;
    for (int i = 0; i <= duration * rate; ++i) {
      ImuSample s;
      s.t = i / rate;
      const Eigen::Matrix3d R = truth(s.t).linear();
      s.gyro = mount.linear().transpose() * Eigen::Vector3d(0, 0, omega()) + gyro_bias;
      s.accel = R.transpose() * Eigen::Vector3d(0, 0, 9.81);
      s.mag = R.transpose() * field + hard_iron;
      out.push_back(s);
    }
    return out;
  }
};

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

}  // namespace
}  // namespace headscan::fusion
