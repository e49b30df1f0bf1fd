#pragma once
// The built-in subject: a procedural head-and-shoulders bust made in code
// (skull, brow, eye sockets, nose, lips, chin, ears, neck, shoulders) so that
// the main job needs nothing downloaded. It is also the ground truth of
// simulated scans.
//
// Frame: z up, the face looks along +y, the flat base (a cut through the
// upper chest) at z = 0, the neck axis on x = y = 0. Metres.

#include <cstdint>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan {

struct BustParams {
  double head_height_m = 0.23;  // chin to crown
  double voxel_m = 0.0015;      // meshing resolution (smaller gives more triangles)
  std::uint32_t seed = 0;       // 0 is the reference subject; others vary proportions
  bool shoulders = true;        // false: head and neck only
};

/// Signed distance (metres, negative inside) of the bust at p; the mesh is
/// its zero level set. Exposed so tests and the simulator can query it.
double bustSignedDistance(const BustParams& params, const Eigen::Vector3d& p);

/// The watertight, manifold, outward-oriented bust mesh (100k+ triangles at
/// the default resolution). @throws Cancelled when progress is cancelled.
TriangleMesh makeProceduralBust(const BustParams& params = {}, const Progress& progress = Progress());

/// The axis-aligned box that contains the bust for `params`.
AxisBox bustBounds(const BustParams& params);

}  // namespace headscan
