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
