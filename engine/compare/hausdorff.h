#pragma once
// The largest distance from one surface to another (the directed Hausdorff
// distance), found to a stated tolerance rather than estimated from random
// samples.
//
// Why: the largest of N random samples only bounds the Hausdorff distance
// from below, and on a scan it misses by a sample spacing's worth of the
// distance's slope: with 200k face samples on a 400k-face reconstruction most
// faces get no sample at all, and the reported maximum moved by 0.3-0.8 mm
// between sample counts (docs/fusion.md, "The maximum, measured exactly").
// A maximum compared against a millimetre target has to be the maximum.
//
// How: distance to a surface is 1-Lipschitz, so on a triangle whose corners
// lie d0, d1, d2 from the surface and whose longest edge is L, no point lies
// farther than min(d0, d1, d2) + L; and since the distance to any one
// triangle t of the other surface is convex, none lies farther than the
// largest distance of the three corners to t (t: a corner's closest
// triangle), which is exact where one triangle is closest throughout.
// Every vertex is measured first; a
// triangle whose bound could still beat the largest distance found by more
// than the tolerance is split into four at its edge midpoints, whose
// distances are measured, and so on (branch and bound, as in Tang, Lee and
// Kim, "Interactive Hausdorff distance computation for general polygonal
// models", SIGGRAPH 2009, here on the sampled side only). The edges halve at
// every split, so the search ends, and where it ends nothing on the surface
// lies farther than `distance + tolerance`.

#include <cstddef>

#include "engine/compare/distance.h"
#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan::compare {

struct DirectedHausdorff {
  /// The largest distance found from a point of the mesh to the target:
  /// the Hausdorff distance h(a, b) lies in [distance, distance + tolerance].
  double distance = 0.0;
  /// Where on the mesh it was found (the mesh's coordinates).
  Vec3d where = Vec3d::Zero();
  /// Closest-point queries made (vertices, then the splits' midpoints).
  std::size_t queries = 0;
};

/// The directed Hausdorff distance from the faces of `a` (every point on
/// them, not only vertices; vertices no face uses do not count) to the
/// faces of `b`, to within `tolerance` (mesh units, > 0).
/// @throws InputError (source "A" or "B") when a mesh fails validateMesh or
///         the tolerance is not positive and finite; Cancelled when
///         `progress` is cancelled.
DirectedHausdorff directedHausdorff(const TriangleMesh& a, const TriangleMesh& b, double tolerance,
                                    const Progress& progress = Progress());

/// The same with `b`'s index already built (a caller that also samples
/// against it builds it once). @pre `b_index` was built from `b`.
DirectedHausdorff directedHausdorff(const TriangleMesh& a, const TriangleMesh& b,
                                    const TriangleIndex& b_index, double tolerance,
                                    const Progress& progress = Progress());

}  // namespace headscan::compare
