#include "engine/fusion/pose_blend.h"

#include <gtest/gtest.h>

namespace headscan::fusion {
namespace {

Pose makePose(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& t) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).matrix();
  p.translation() = t;
  return p;
}

TEST(PoseBlend, EqualPosesGiveThePoseForAnyWeight) {
  const Pose p = makePose({0.3, -1, 0.2}, 2.1, {0.4, -1.2, 0.75});
  for (double w : {0.0, 0.2, 0.5, 0.8, 1.0}) {
    const Pose b = blendPoses(p, p, w);
    EXPECT_LT(translationDistanceBetween(b, p), 1e-12) << w;
    EXPECT_LT(rotationAngleBetween(b, p), 1e-7) << w;
  }
}

TEST(PoseBlend, WeightsPickTheEndsAndInterpolateBetween) {
  const Pose a = makePose(Eigen::Vector3d::UnitZ(), 0.5, {1, 0, 0});
  const Pose b = makePose(Eigen::Vector3d::UnitZ(), 0.1, {0, 1, 0});
  EXPECT_TRUE(blendPoses(a, b, 1.0).isApprox(a, 1e-12));
  EXPECT_TRUE(blendPoses(a, b, 0.0).isApprox(b, 1e-12));
  // The paper's 0.8 ICP / 0.2 hardware: the angle is 80 % of the way to a.
  const Pose m = blendPoses(a, 0.8, b, 0.2);
  EXPECT_NEAR(Eigen::AngleAxisd(m.linear()).angle(), 0.1 + 0.8 * 0.4, 1e-9);
  EXPECT_TRUE(m.translation().isApprox(Eigen::Vector3d(0.8, 0.2, 0), 1e-12));
}

TEST(PoseBlend, TakesTheShorterArc) {
  // 170 and -170 degrees about z are 20 degrees apart; the blend must stay near 180.
  const Pose a = makePose(Eigen::Vector3d::UnitZ(), 170 * M_PI / 180, Eigen::Vector3d::Zero());
  const Pose b = makePose(Eigen::Vector3d::UnitZ(), -170 * M_PI / 180, Eigen::Vector3d::Zero());
  const Pose m = blendPoses(a, b, 0.5);
  EXPECT_NEAR(rotationAngleBetween(m, a), 10 * M_PI / 180, 1e-9);
  EXPECT_NEAR(rotationAngleBetween(m, b), 10 * M_PI / 180, 1e-9);
}

}  // namespace
}  // namespace headscan::fusion

namespace headscan::fusion {
namespace {

PoseSigma sigmaOf(double r, double t) {
  PoseSigma s;
  s.rotation_rad.setConstant(r);
  s.translation_m.setConstant(t);
  return s;
}

TEST(PoseBlendBySigma, EqualPosesGiveThePoseAndEqualSigmasTheMidpoint) {
  const Pose p = makePose({0.3, -1, 0.2}, 2.1, {0.4, -1.2, 0.75});
  const Pose e = blendPosesBySigma(p, sigmaOf(0.01, 0.002), p, sigmaOf(0.003, 0.02));
  EXPECT_LT(translationDistanceBetween(e, p), 1e-12);
  EXPECT_LT(rotationAngleBetween(e, p), 1e-7);
  const Pose a = makePose(Eigen::Vector3d::UnitZ(), 0.30, {1, 0, 0});
  const Pose b = makePose(Eigen::Vector3d::UnitZ(), 0.10, {0, 1, 0});
  const Pose m = blendPosesBySigma(a, sigmaOf(0.01, 0.01), b, sigmaOf(0.01, 0.01));
  EXPECT_LT(rotationAngleBetween(m, blendPoses(a, b, 0.5)), 1e-9);
  EXPECT_LT(translationDistanceBetween(m, blendPoses(a, b, 0.5)), 1e-12);
}

TEST(PoseBlendBySigma, EachAxisFollowsTheMoreCertainEstimate) {
  // a knows x well and y badly, b the other way round: the blend takes x from
  // a and y from b, with the information weights sb^2 / (sa^2 + sb^2).
  Pose a = Pose::Identity(), b = Pose::Identity();
  a.translation() = Eigen::Vector3d(0.10, 0.10, 0.0);
  b.translation() = Eigen::Vector3d(0.00, 0.00, 0.0);
  PoseSigma sa = sigmaOf(0.01, 0.01), sb = sigmaOf(0.01, 0.01);
  sa.translation_m = Eigen::Vector3d(0.001, 0.010, 0.01);
  sb.translation_m = Eigen::Vector3d(0.010, 0.001, 0.01);
  const Pose m = blendPosesBySigma(a, sa, b, sb);
  const double w = 0.01 * 0.01 / (0.001 * 0.001 + 0.01 * 0.01);
  EXPECT_NEAR(m.translation().x(), 0.10 * w, 1e-12);
  EXPECT_NEAR(m.translation().y(), 0.10 * (1 - w), 1e-12);
  EXPECT_NEAR(m.translation().z(), 0.0, 1e-12);
  // Rotation: a yaw that a is sure of and b is not.
  a = makePose(Eigen::Vector3d::UnitZ(), 0.02, Eigen::Vector3d::Zero());
  b = Pose::Identity();
  sa = sigmaOf(0.001, 0.01);
  sb = sigmaOf(0.1, 0.01);
  const Pose r = blendPosesBySigma(a, sa, b, sb);
  EXPECT_NEAR(Eigen::AngleAxisd(r.linear()).angle(), 0.02 * (0.01 / (0.01 + 1e-6)), 1e-9);
  const PoseSigma f = fusedSigma(sa, sb);
  EXPECT_NEAR(f.rotation_rad.z(), 1 / std::sqrt(1 / (0.001 * 0.001) + 1 / (0.1 * 0.1)), 1e-12);
  EXPECT_LT(f.translation_m.x(), 0.01);
}

}  // namespace
}  // namespace headscan::fusion
