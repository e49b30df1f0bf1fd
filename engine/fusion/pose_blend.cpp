#include "engine/fusion/pose_blend.h"

#include <algorithm>

namespace headscan::fusion {

Pose blendPoses(const Pose& a, const Pose& b, double weight_a) {
  const double w = std::clamp(weight_a, 0.0, 1.0);
  const Eigen::Quaterniond qa(a.linear());
  Eigen::Quaterniond qb(b.linear());
  // Eigen's slerp takes the shorter arc itself; normalise for safety.
  const Eigen::Quaterniond q = qb.normalized().slerp(w, qa.normalized()).normalized();
  Pose out = Pose::Identity();
  out.linear() = q.toRotationMatrix();
  out.translation() = w * a.translation() + (1.0 - w) * b.translation();
  return out;
}

Pose blendPoses(const Pose& a, double weight_a, const Pose& b, double weight_b) {
  return blendPoses(a, b, weight_a / (weight_a + weight_b));
}

Pose orthonormalized(const Pose& p) {
  Pose out = Pose::Identity();
  out.linear() = Eigen::Quaterniond(p.linear()).normalized().toRotationMatrix();
  out.translation() = p.translation();
  return out;
}

}  // namespace headscan::fusion
