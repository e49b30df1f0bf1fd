#pragma once
// Helpers shared by the two selection translation units (not public API).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/mesh.h"

namespace headscan::selection_detail {

/// A unit vector perpendicular to unit `n`, as close to `hint` as possible.
Eigen::Vector3d perpendicularAxis(const Eigen::Vector3d& n, const Eigen::Vector3d& hint);
/// Counter-clockwise convex hull (Andrew's monotone chain), for the seated
/// loop polygon and edits, where PCL's hull would be a heavy detour.
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> pts);
/// The convex polygon moved inwards by `inset` (outwards when negative);
/// empty when nothing is left.
std::vector<Eigen::Vector2d> offsetConvexPolygon(const std::vector<Eigen::Vector2d>& poly,
                                                 double inset);
double medianEdgeLength(const TriangleMesh& mesh);

}  // namespace headscan::selection_detail

namespace headscan {
/// InputError from a literal source name (the core constructor is ambiguous for literals).
inline InputError inputError(const std::string& source, const std::string& reason) {
  return InputError(source, reason);
}
/// Median nearest-neighbour distance of (a sample of) the points (PCL k-d tree).
double estimatePointSpacing(const std::vector<Vec3f>& points);
}  // namespace headscan
