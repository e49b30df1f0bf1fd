#pragma once
// Closing small holes of a triangle mesh with smooth patches (Liepa, "Filling
// holes in meshes", SGP 2003): each boundary loop that is small enough is
// triangulated by the minimum-weight triangulation of its polygon (the largest
// dihedral angle first, then the area, so the patch does not fold against the
// surface round it), refined until its triangles are as dense as the mesh at
// the loop, and faired (the patch's inner vertices solve the bi-Laplace
// equation with the surrounding surface fixed, so the patch continues the
// surface's slope at the loop instead of spanning it flat).
//
// Why for a scan: a surface that the sensor saw only at grazing incidence (a
// head's crown seen from a camera below it) is measured too sparsely to be
// fused, and leaves a hole whose rim is well measured; the faired patch
// continues the rim's curvature over it.

#include <cstddef>
#include <vector>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan {

struct HoleFillParams {
  /// A hole is filled when the largest distance between two of its boundary
  /// vertices is at most this (mesh units). 0: none.
  double max_diameter = 0.0;
  /// Loops with more boundary edges are left open: the triangulation takes
  /// time cubic in this.
  int max_boundary_edges = 600;
  /// Solve the bi-Laplace equation for the patch's inner vertices (false: the
  /// refined minimum-weight triangulation only, flat between the loop's
  /// vertices).
  bool fair = true;
};

struct HoleFillReport {
  std::size_t holes = 0;          // boundary loops found
  std::size_t filled = 0;         // loops closed
  std::size_t skipped_large = 0;  // larger than max_diameter or max_boundary_edges
  std::size_t skipped_complex =
      0;  // through a vertex with several boundary edges, or untriangulable
  std::size_t vertices_added = 0;
  std::size_t faces_added = 0;
};

/// Fills the holes of `mesh` that `params` allows, in place: vertices and
/// faces are appended after the existing ones (a caller tells the patches by
/// their index), none removed or moved. A hole is a closed loop of
/// boundary edges (edges of one face); a loop through a vertex that has more
/// than one boundary edge leaving it (two holes touching, a non-manifold
/// vertex) is left open, as is one whose triangulation would repeat an edge
/// the mesh has. New faces are oriented like the faces round the loop; new
/// vertices get normals from the patch when the mesh has normals.
/// @throws InputError when a face indexes a missing vertex or the parameters
///         are not finite and non-negative.
/// @throws Cancelled when `progress` is cancelled.
HoleFillReport fillHoles(TriangleMesh& mesh, const HoleFillParams& params,
                         const Progress& progress = Progress());

}  // namespace headscan
