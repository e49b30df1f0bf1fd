#pragma once
// Rigid (optionally similarity) alignment of mesh A onto mesh B before they
// are compared: scans from different devices sit in different frames and
// sometimes in different units.
//
//   coarse: centroids and principal axes (every proper sign choice of the
//           axes is tried, plus the unrotated start), or three or more point
//           pairs picked by the user, solved in closed form (Umeyama 1991,
//           "Least-squares estimation of transformation parameters between
//           two point patterns", with the optional uniform scale);
//   fine:   point-to-plane ICP (Chen and Medioni 1991) against the exact
//           closest points on B's triangles, trimmed to the closest fraction
//           of the pairs for partial overlap (Chetverikov et al. 2002,
//           "The trimmed iterative closest point algorithm"), optionally
//           with a uniform scale solved in the same linearised step.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan::compare {

/// x_B = scale * rotation * x_A + translation.
struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const {
    return scale * (rotation * x) + translation;
  }
  Eigen::Matrix4d matrix() const;
  /// This transform after `first`: (this * first)(x) = this(first(x)).
  Similarity operator*(const Similarity& first) const;
  Similarity inverse() const;
  /// The rotation angle in radians.
  double angle() const;
};

enum class CoarseAlignment {
  None,           // start ICP from the identity
  PrincipalAxes,  // centroids + principal axes (sign ambiguities tried)
  PointPairs,     // Umeyama on `point_pairs`
};

struct AlignParams {
  CoarseAlignment coarse = CoarseAlignment::PrincipalAxes;
  /// (point on A, matching point on B) pairs for PointPairs; at least 3, not collinear.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> point_pairs;
  bool scale = false;  // solve a uniform scale as well (e.g. metres against millimetres)
  bool icp = true;     // false: coarse alignment only

  std::size_t samples = 20000;  // surface samples of A used by ICP (area-weighted, seeded)
  std::uint64_t seed = 1;
  int max_iterations = 60;  // ICP iterations at most
  /// Fraction of the pairs (closest first) that each ICP step uses, in (0, 1];
  /// below 1 tolerates partial overlap and outliers.
  double trim_fraction = 0.9;
  /// ICP stops when a step rotates less than this (radians) and moves and
  /// rescales less than `convergence_relative` times B's bounding-box diagonal.
  double convergence_rotation_rad = 1e-7;
  double convergence_relative = 1e-8;
  /// Iterations of the short ICP that judges each coarse candidate.
  int candidate_iterations = 8;
};

struct AlignResult {
  Similarity transform;         // maps A onto B
  std::string coarse;           // "none", "principal-axes", "point-pairs"
  Similarity coarse_transform;  // the coarse start ICP refined
  int iterations = 0;
  bool converged = false;
  /// RMS of the point-to-plane residuals of the kept pairs after the last
  /// step, and the RMS point-to-point distance of the same pairs; B's units.
  double rms_point_to_plane = 0.0;
  double rms_point_to_point = 0.0;
  double kept_fraction = 0.0;  // pairs used by the last step / samples
};

/// Least-squares similarity (or rigid, when `with_scale` is false) mapping
/// `from[i]` onto `to[i]` (Umeyama 1991).
/// @throws InputError (source "point pairs") when fewer than 3 pairs, sizes
///         differ, values are not finite or the points are collinear.
Similarity umeyama(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                   bool with_scale);

/// Aligns A onto B. A and B may be in different units when `params.scale`.
/// @throws InputError for unusable meshes (named "A", "B") or params;
///         Cancelled when progress is cancelled.
AlignResult alignMeshes(const TriangleMesh& a, const TriangleMesh& b,
                        const AlignParams& params = {}, const Progress& progress = Progress());

/// Applies `t` to every vertex (and normal) of `mesh`.
void applySimilarity(TriangleMesh& mesh, const Similarity& t);

}  // namespace headscan::compare
