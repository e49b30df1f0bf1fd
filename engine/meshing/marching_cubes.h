#pragma once
// Marching cubes over a regular scalar grid (Lorensen & Cline 1987), with the
// case table built at start-up from one rule that resolves ambiguous faces the
// same way in both cells that share them, so the surface is closed and
// manifold wherever the grid is valid (no cracks between cells).

#include <cstdint>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan {

/// A read-only view of a grid: value(x, y, z) = values[x + dims.x() * (y + dims.y() * z)],
/// sample (x, y, z) sits at origin + voxel * (x, y, z).
struct ScalarGridView {
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double voxel = 1.0;
  const float* values = nullptr;
  /// Optional: a cell is meshed only when all its 8 corners are valid (nonzero).
  const std::uint8_t* valid = nullptr;
};

struct MarchingCubesParams {
  float iso = 0.0f;
  /// Inside is where value < iso (a signed distance, negative inside); the
  /// triangles' normals point towards increasing value (outwards).
  bool compute_normals = true;  // normals from the grid's gradient
};

/// Extracts the iso-surface of `grid` as a welded triangle mesh: one vertex
/// per grid edge the surface crosses, shared by the cells round that edge,
/// plus, rarely, one inside a cell whose surface loop runs round an ambiguous
/// face (see marching_cubes_table.cpp). Crossings stay 1% of a voxel away
/// from the samples, so no face has zero area. The surface is closed and
/// manifold wherever it does not meet the grid's border or an unusable cell
/// (a cell is meshed only when its 8 samples are finite and, with a mask,
/// valid); unreferenced vertices are dropped. Parallel over z slabs (TBB);
/// the output does not depend on the thread count.
/// Normals, when asked for, are the normalised central-difference gradient.
/// Follows Lorensen & Cline (1987), with the asymptotic decider of Nielson &
/// Hamann (1991) on the faces.
/// @throws InputError for dims < 2 on an axis, no values, a voxel that is not
///         positive and finite, a non-finite origin or iso value.
/// @throws Cancelled when `progress` is cancelled.
TriangleMesh marchingCubes(const ScalarGridView& grid, const MarchingCubesParams& params = {},
                           const Progress& progress = Progress());

}  // namespace headscan
