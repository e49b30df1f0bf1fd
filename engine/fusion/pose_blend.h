#pragma once
// Blending of two pose estimates (the paper's ICP / hardware pose fusion,
// Zhang et al., sec. 3.2): rotation by spherical linear interpolation of unit
// quaternions (Shoemake 1985), translation linearly.

#include "engine/core/camera.h"

namespace headscan::fusion {

/// The pose `weight_a` of the way from `b` to `a`: weight_a = 1 gives `a`,
/// 0 gives `b`. Equal poses give that pose for any weight. Quaternions are
/// taken on the same hemisphere so the blend follows the shorter arc.
/// Precondition: weight_a in [0, 1] (clamped).
Pose blendPoses(const Pose& a, const Pose& b, double weight_a);

/// Blends with weights that need not sum to one (normalised here).
/// Precondition: weight_a + weight_b > 0.
Pose blendPoses(const Pose& a, double weight_a, const Pose& b, double weight_b);

/// Makes the rotation part exactly orthonormal (repeated products drift).
Pose orthonormalized(const Pose& p);

}  // namespace headscan::fusion
