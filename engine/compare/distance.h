#pragma once
// Distance between two triangle meshes: Metro-style sampling of one mesh and,
// for every sample, the exact closest point on the other mesh's triangles
// found with a bounding-volume hierarchy (Embree's point queries). Both
// directions, min / max / mean / RMS, the two-sided Hausdorff distance, a
// histogram and per-vertex distances for colour maps. This is what MeshLab's
// "Hausdorff Distance" filter computes (SampledMesh = A, TargetMesh = B).
//
// Units: every distance is in the units of the meshes' coordinates (both
// meshes must share them; align with alignment.h first otherwise).

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/compare/sampling.h"
#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan::compare {

/// Exact closest points on a mesh's triangles through a BVH. Build once,
/// query from many threads (queries are const and thread-safe).
class TriangleIndex {
 public:
  /// Builds the BVH over the non-degenerate faces of `mesh` (zero-area faces
  /// cannot be the only closest feature: their edges belong to neighbours or
  /// they are points/segments a scan does not care about; they are counted).
  /// The index copies what it needs; `mesh` may go away afterwards.
  /// `sides`: also prepare inside/outside answers (Hit::side) and closed();
  /// costs extra time and memory, so only signed distances ask for it.
  /// @throws InputError (source `name`) when validateMesh rejects the mesh.
  explicit TriangleIndex(const TriangleMesh& mesh, const std::string& name = "mesh",
                         bool sides = false);
  ~TriangleIndex();
  TriangleIndex(const TriangleIndex&) = delete;
  TriangleIndex& operator=(const TriangleIndex&) = delete;

  struct Hit {
    Vec3d point{Vec3d::Zero()};   // closest point on the surface
    Vec3d normal{Vec3d::Zero()};  // unit normal of the closest face
    double distance = std::numeric_limits<double>::infinity();
    int face = -1;  // -1 when nothing within max_distance
    /// +1 outside, -1 inside, judged with the angle-weighted pseudo-normal of
    /// the closest feature (Baerentzen and Aanaes 2005); meaningful only for
    /// a closed, consistently oriented mesh built with `sides`; +1 otherwise.
    int side = 1;
  };

  /// Closest point on the surface to `p`, searching no farther than `max_distance`.
  /// `bound`, when finite, is a known upper bound of the distance (say, the
  /// distance to a surface point found for a neighbouring query): it only
  /// narrows the search, the answer is the same.
  Hit closest(const Vec3d& p, double max_distance = std::numeric_limits<double>::infinity(),
              double bound = std::numeric_limits<double>::infinity()) const;

  std::size_t degenerateFaces() const;
  /// True when every edge is shared by exactly two faces (so "inside" exists);
  /// known only for an index built with `sides` (false otherwise).
  bool closed() const;
  bool hasSides() const;

  /// Opaque (defined in distance.cpp); public only so the BVH callback can see it.
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

struct DistanceStats {
  std::size_t samples = 0;  // samples that found a closest point within max_distance
  std::size_t ignored = 0;  // samples farther than max_distance (not in the figures)
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double rms = 0.0;
};

struct Histogram {
  double lower = 0.0;      // left edge of the first bin (mesh units)
  double bin_width = 0.0;  // mesh units
  std::vector<std::size_t> counts;
};

struct DirectionalDistances {
  DistanceStats stats;
  std::vector<float> distances;  // unsigned, one per sample (mesh units); NaN for ignored samples
  Histogram histogram;           // of `distances`, from 0 to the largest
};

struct DistanceParams {
  SamplingParams sampling;  // how A is sampled for A->B (and B for B->A)
  /// Samples farther than this from the other mesh are ignored, as MeshLab's
  /// MaxDist (whose default is 5% of the diagonal; ours keeps everything).
  /// Mesh units.
  double max_distance = std::numeric_limits<double>::infinity();
  bool both_directions = true;  // false: A->B only (MeshLab's single run)
  bool per_vertex = true;       // distance of every vertex of A to B, for colour maps
  /// Per-vertex distances signed (outside positive) when B is closed; when it
  /// is not, a warning says so and they stay unsigned.
  bool signed_distance = false;
  int histogram_bins = 32;  // >= 1
};

struct ComparisonResult {
  DirectionalDistances a_to_b;
  DirectionalDistances b_to_a;   // empty when both_directions is false
  double hausdorff = 0.0;        // max(a_to_b.max, b_to_a.max), mesh units
  double bbox_diagonal_a = 0.0;  // MeshLab reports relative to the sampled mesh's (A's) diagonal
  double bbox_diagonal_b = 0.0;
  std::vector<float> vertex_distance_a;  // per vertex of A (signed when `is_signed`), mesh units
  bool is_signed = false;
  std::vector<std::string> warnings;
};

/// One-sided distances of `samples` to the surface indexed by `target`.
/// @throws Cancelled.
DirectionalDistances sampleDistances(const std::vector<Vec3d>& samples, const TriangleIndex& target,
                                     double max_distance, int histogram_bins,
                                     const Progress& progress = Progress());

/// Compares A (sampled) with B (the reference searched), both directions.
/// @throws InputError (naming "A" or "B") for empty meshes, non-finite
///         coordinates, bad indices, meshes of zero area or bad params;
///         Cancelled when progress is cancelled.
ComparisonResult compareMeshes(const TriangleMesh& a, const TriangleMesh& b,
                               const DistanceParams& params = {},
                               const Progress& progress = Progress());

/// Min / max / mean / RMS of the finite values of `distances`.
DistanceStats summarize(const std::vector<float>& distances);

}  // namespace headscan::compare
