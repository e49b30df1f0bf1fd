#pragma once
// The light stand-in the 3D view draws while the camera moves over a large
// mesh (level of detail for interaction). Drawing only: the document never
// sees it, and nothing is measured or exported from it.

#include <cstddef>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan::studio {

/// A coarse copy of `mesh` with about `target_triangles` triangles, by
/// vertex clustering (Rossignac and Borrel, "Multi-resolution 3D
/// approximations for rendering complex scenes", 1993): vertices are
/// gathered into cubic cells, each cell becomes one vertex at the mean of its
/// members (mean colour, mean normal), and triangles whose corners fall in
/// fewer than three cells are dropped. The cell size comes from the surface
/// area A: a surface of A cut into cells of side h has about 2 A / h^2
/// triangles, so h = sqrt(2 A / target). O(vertices + faces), one pass each.
///
/// Preconditions: face indices are inside `mesh.vertices` (checked: a bad
/// index throws InputError naming the face). A mesh already at or under
/// `target_triangles`, or with no area, is returned as it is. The result has
/// vertex normals (area-weighted from its own faces when `mesh` has none) and
/// keeps vertex colours when `mesh` has them.
/// @throws InputError for a face index out of range or target_triangles == 0;
/// @throws Cancelled when `progress` is cancelled.
TriangleMesh makeInteractionProxy(const TriangleMesh& mesh, std::size_t target_triangles,
                                  const Progress& progress = Progress());

}  // namespace headscan::studio
