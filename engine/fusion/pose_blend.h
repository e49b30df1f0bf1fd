#pragma once
// Blending of two pose estimates (the paper's ICP / hardware pose fusion,
// Zhang et al., sec. 3.2): rotation by spherical linear interpolation of unit
// quaternions (Shoemake 1985), translation linearly; and the same blend with
// per-axis weights from the two estimates' uncertainties (the information
// form of two independent Gaussian estimates on the tangent space of SE(3)
// at the first, first order, as in a Kalman update with H = I).

#include "engine/core/camera.h"

namespace headscan::fusion {

/// 1-sigma of a pose estimate per WORLD axis: the rotation error (radians,
/// the components of the small world-frame rotation taking the estimate to
/// the truth) and the camera centre's position error (metres).
struct PoseSigma {
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Constant(0.01);
  Eigen::Vector3d translation_m = Eigen::Vector3d::Constant(0.01);
};

/// The pose `weight_a` of the way from `b` to `a`: weight_a = 1 gives `a`,
/// 0 gives `b`. Equal poses give that pose for any weight. Quaternions are
/// taken on the same hemisphere so the blend follows the shorter arc.
/// Precondition: weight_a in [0, 1] (clamped).
Pose blendPoses(const Pose& a, const Pose& b, double weight_a);

/// Blends with weights that need not sum to one (normalised here).
/// Precondition: weight_a + weight_b > 0.
Pose blendPoses(const Pose& a, double weight_a, const Pose& b, double weight_b);

/// Fuses two independent estimates of one pose by their uncertainties, each
/// world axis with its own weight sigma_b^2 / (sigma_a^2 + sigma_b^2) towards
/// `a`: the rotation correction is applied about the camera centre (left,
/// world frame) and the centre moves per axis. Equal poses give the pose;
/// equal sigmas give the 0.5 blend. Precondition: sigmas positive (a sigma
/// of 0 is taken as 1e-9, so that estimate wins its axis).
Pose blendPosesBySigma(const Pose& a, const PoseSigma& sigma_a, const Pose& b,
                       const PoseSigma& sigma_b);

/// The sigma of the fused estimate of blendPosesBySigma (per axis
/// 1 / sqrt(1/sa^2 + 1/sb^2)).
PoseSigma fusedSigma(const PoseSigma& a, const PoseSigma& b);

/// Makes the rotation part exactly orthonormal (repeated products drift).
Pose orthonormalized(const Pose& p);

}  // namespace headscan::fusion
