#pragma once
// Closing a reconstruction's holes only where the sensor measured surface.
//
// The TSDF leaves holes where the depth was too sparse or too mixed to fuse:
// a crown seen only at its silhouette against the far wall (the edge filter
// drops those pixels), a pocket seen by a few grazing returns. It also leaves
// holes where no ray met the surface at all (the underside of a chin seen
// from above). A faired patch closes both kinds alike, but only the first is
// scanned surface; the second would be invented. So every patch face is
// checked against the raw depth frames: it stays when a frame has a return
// at the face's pixel at the face's depth, seen within the sensor's grazing
// limit of its normal (docs/fusion.md, "Measured hole filling (session 7)").

#include <cstddef>
#include <functional>
#include <vector>

#include "engine/core/camera.h"
#include "engine/core/mesh.h"
#include "engine/core/progress.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/image.h"

namespace headscan::fusion {

/// How many frames measured each of the faces [first_face, end) of a mesh
/// (the patches fillHoles appended): a frame measures a face when the face
/// centre projects into its image, faces the camera within
/// `params.max_incidence_deg`, and the depth at that pixel lies within
/// `params.tolerance_m` of the centre's depth. Frames are added one at a
/// time, so a session's frames need not be in memory together.
class FaceMeasurements {
 public:
  FaceMeasurements(const TriangleMesh& mesh, std::size_t first_face, const MeshFillParams& params);

  /// One frame: depth in metres along the camera's z (0: no return) seen
  /// with intrinsics `K` from T_world_camera. A depth map of another size
  /// than K's measures nothing.
  void addFrame(const DepthMap& depth, const PinholeF& K, const Pose& T_world_camera);

  /// Frames that measured face `face` (an index into the mesh, at least
  /// first_face).
  int frames(std::size_t face) const { return count_[face - first_]; }

  /// Removes from `mesh` (the mesh given to the constructor) the faces from
  /// first_face on that fewer than `params.min_frames` frames measured.
  /// Returns how many it removed; unreferenced vertices stay.
  std::size_t removeUnmeasured(TriangleMesh& mesh) const;

 private:
  std::size_t first_;
  MeshFillParams params_;
  std::vector<Eigen::Vector3f> centre_;
  std::vector<Eigen::Vector3f> normal_;  // unit, zero for a degenerate face
  std::vector<int> count_;
};

struct MeshFillReport {
  std::size_t holes = 0;           // boundary loops of the mesh
  std::size_t filled = 0;          // loops a patch was made for
  std::size_t faces_added = 0;     // patch faces before the check
  std::size_t faces_measured = 0;  // patch faces kept
};

/// The reconstruction's hole filling: fills the holes of `mesh` up to
/// `params.max_hole_m` across (fillHoles), then keeps the patch faces that
/// `params.min_frames` of the frames measured (FaceMeasurements).
/// `next_frame` yields the frames (depth in metres, T_world_camera) one after
/// the other and returns false after the last; `frame_count` is how many it
/// will yield (for the progress). Does nothing when params.max_hole_m is 0.
/// @throws Cancelled when `progress` is cancelled.
MeshFillReport fillMeasuredHoles(TriangleMesh& mesh, const MeshFillParams& params,
                                 const PinholeF& K,
                                 const std::function<bool(DepthMap&, Pose&)>& next_frame,
                                 int frame_count, const Progress& progress = Progress());

}  // namespace headscan::fusion
