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
  bool shoulders = true;        // false: head and neck only, the base cut through the neck
};

/// Signed distance (metres, negative inside) of the bust at p; the mesh is
/// its zero level set. Exposed so tests and the simulator can query it.
/// Close to a true distance near the surface (smooth unions of ellipsoid
/// bounds); never larger than the true distance by more than a few per cent.
/// @throws InputError when head_height_m is not positive, finite and <= 5 m.
double bustSignedDistance(const BustParams& params, const Eigen::Vector3d& p);

/// The watertight, manifold, outward-oriented bust mesh (100k+ triangles at
/// the default resolution), one component, marching cubes of
/// bustSignedDistance on a grid of voxel_m round bustBounds(), with
/// area-weighted vertex normals. Deterministic for given parameters.
/// @throws InputError for a voxel_m that is not positive and finite, or so
///         fine that the grid would not fit in memory; @throws Cancelled when
///         progress is cancelled.
TriangleMesh makeProceduralBust(const BustParams& params = {},
                                const Progress& progress = Progress());

/// The axis-aligned box that contains the bust for `params`.
AxisBox bustBounds(const BustParams& params);

/// Points of the bust's surface for `params` (metres, the bust's frame), for
/// tests, the simulator and selection: the crown is the highest point of the
/// head, the chin its lowest point on the midline in front of the neck
/// (crown.z - chin.z == head_height_m), the eyes the fronts of the eyeballs.
struct BustLandmarks {
  Eigen::Vector3d crown = Eigen::Vector3d::Zero();
  Eigen::Vector3d chin = Eigen::Vector3d::Zero();
  Eigen::Vector3d nose_tip = Eigen::Vector3d::Zero();
  // Facing +y with z up, the subject's right is +x.
  Eigen::Vector3d left_eye = Eigen::Vector3d::Zero();   // -x side
  Eigen::Vector3d right_eye = Eigen::Vector3d::Zero();  // +x side
  double head_height_m = 0.0;
};
/// @throws InputError when head_height_m is not positive and finite.
BustLandmarks bustLandmarks(const BustParams& params);

}  // namespace headscan
