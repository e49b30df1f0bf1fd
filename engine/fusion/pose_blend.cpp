#include "engine/fusion/pose_blend.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace headscan::fusion {
namespace {

Eigen::Vector3d logSo3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Weight of the first estimate per axis: information share.
Eigen::Vector3d shareOfA(const Eigen::Vector3d& sa, const Eigen::Vector3d& sb) {
  Eigen::Vector3d w;
  for (int k = 0; k < 3; ++k) {
    const double va = std::max(sa[k], 1e-9) * std::max(sa[k], 1e-9);
    const double vb = std::max(sb[k], 1e-9) * std::max(sb[k], 1e-9);
    w[k] = vb / (va + vb);
  }
  return w;
}

}  // namespace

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

Pose blendPosesBySigma(const Pose& a, const PoseSigma& sigma_a, const Pose& b,
                       const PoseSigma& sigma_b) {
  const Eigen::Vector3d wr = shareOfA(sigma_a.rotation_rad, sigma_b.rotation_rad);
  const Eigen::Vector3d wt = shareOfA(sigma_a.translation_m, sigma_b.translation_m);
  // Start from b and move towards a by a's share on each axis: the world
  // rotation taking b to a, scaled per axis (first order in the difference).
  const Eigen::Vector3d dr = logSo3(a.linear() * b.linear().transpose());
  Pose out = Pose::Identity();
  out.linear() = expSo3(wr.cwiseProduct(dr)) * b.linear();
  out.translation() = b.translation() + wt.cwiseProduct(a.translation() - b.translation());
  return orthonormalized(out);
}

PoseSigma fusedSigma(const PoseSigma& a, const PoseSigma& b) {
  PoseSigma out;
  for (int k = 0; k < 3; ++k) {
    auto fuse = [](double x, double y) {
      x = std::max(x, 1e-9);
      y = std::max(y, 1e-9);
      return 1.0 / std::sqrt(1.0 / (x * x) + 1.0 / (y * y));
    };
    out.rotation_rad[k] = fuse(a.rotation_rad[k], b.rotation_rad[k]);
    out.translation_m[k] = fuse(a.translation_m[k], b.translation_m[k]);
  }
  return out;
}

Pose orthonormalized(const Pose& p) {
  Pose out = Pose::Identity();
  out.linear() = Eigen::Quaterniond(p.linear()).normalized().toRotationMatrix();
  out.translation() = p.translation();
  return out;
}

}  // namespace headscan::fusion
