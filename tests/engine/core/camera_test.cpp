#include "engine/core/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace headscan {
namespace {

TEST(CameraIntrinsics, KinectV2DefaultsMatchTheDesignSketch) {
  const auto k = CameraIntrinsics::kinectV2();
  EXPECT_EQ(k.width, 512);
  EXPECT_EQ(k.height, 424);
  EXPECT_DOUBLE_EQ(k.fx, 365.5);
  EXPECT_DOUBLE_EQ(k.cx, 254.9);
  EXPECT_DOUBLE_EQ(k.cy, 205.4);
  EXPECT_TRUE(k.validate().empty());
}

TEST(CameraIntrinsics, ProjectInvertsUnproject) {
  const auto k = CameraIntrinsics::kinectV2();
  const Eigen::Vector3d p = k.unproject(100.25, 300.5, 1.3);
  const Eigen::Vector2d uv = k.project(p);
  EXPECT_NEAR(uv.x(), 100.25, 1e-9);
  EXPECT_NEAR(uv.y(), 300.5, 1e-9);
  EXPECT_DOUBLE_EQ(p.z(), 1.3);
}

TEST(CameraIntrinsics, ValidateNamesWhatIsWrong) {
  auto k = CameraIntrinsics::kinectV2();
  k.fx = std::nan("");
  EXPECT_NE(k.validate().find("focal"), std::string::npos);
  k = CameraIntrinsics::kinectV2();
  k.width = 0;
  EXPECT_NE(k.validate().find("image size"), std::string::npos);
  k = CameraIntrinsics::kinectV2();
  k.max_depth_m = 0.1;
  EXPECT_NE(k.validate().find("depth range"), std::string::npos);
}

TEST(CameraIntrinsics, DownsampledKeepsPixelCentres) {
  const auto k = CameraIntrinsics::kinectV2();
  const auto h = k.downsampled(1);
  EXPECT_EQ(h.width, 256);
  EXPECT_EQ(h.height, 212);
  // A point projecting to full-res pixel centre (2u+0.5) lands on u in the half image.
  const Eigen::Vector3d p = k.unproject(2 * 40 + 0.5, 2 * 30 + 0.5, 1.0);
  const Eigen::Vector2d uv = h.project(p);
  EXPECT_NEAR(uv.x(), 40.0, 1e-9);
  EXPECT_NEAR(uv.y(), 30.0, 1e-9);
}

TEST(Pose, LookAtPointsTheOpticalAxisAtTheTarget) {
  const Eigen::Vector3d eye(1, 0, 1.2), target(0, 0, 1.1);
  const Pose T = lookAt(eye, target);
  const Eigen::Vector3d z = T.linear().col(2);
  EXPECT_NEAR((z - (target - eye).normalized()).norm(), 0, 1e-12);
  // Image up (-y of the camera) leans towards world +z.
  EXPECT_GT(-T.linear().col(1).z(), 0.9);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_NEAR(translationDistanceBetween(T, Pose::Identity()), eye.norm(), 1e-12);
}

TEST(Pose, RotationAngleBetween) {
  Pose a = Pose::Identity();
  Pose b = Pose::Identity();
  b.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(rotationAngleBetween(a, b), 0.3, 1e-12);
}

}  // namespace
}  // namespace headscan
