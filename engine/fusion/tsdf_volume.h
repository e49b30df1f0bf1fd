#pragma once
// A dense TSDF volume of compact voxels (int16 TSDF, uint16 weight) with a
// brick map (8^3 voxels a brick) that records which parts were ever observed,
// so that integration visits only the bricks near the measured surface and
// the raycast skips unobserved space brick by brick.

#include <cstdint>
#include <vector>

#include "engine/core/camera.h"
#include "engine/core/mesh.h"
#include "engine/core/progress.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/image.h"
#include "engine/fusion/tsdf_kernels.h"

namespace headscan::fusion {

class TsdfVolume {
 public:
  static constexpr int kBrick = 8;

  /// @throws InputError when the parameters are invalid or the origin is not
  /// finite (place the volume before constructing it).
  explicit TsdfVolume(const VolumeParams& params);

  /// Forgets everything observed (no reallocation).
  void reset();

  const VolumeParams& params() const { return params_; }
  int resolution() const { return n_; }
  float voxelSize() const { return vs_; }
  float truncation() const { return mu_; }
  /// World position of the centre of voxel (0, 0, 0).
  Eigen::Vector3f origin() const { return origin_; }
  std::size_t memoryBytes() const;

  /// Fuses a depth map (metres, 0 = none) seen by camera `K` at T_world_camera:
  /// every voxel of every brick that the band [d - mu, d + mu] of some pixel
  /// touches gets the projective TSDF update (tsdf_kernels.h). Not thread-safe
  /// against other calls on this volume; runs in parallel inside.
  void integrate(const DepthMap& depth, const PinholeF& K, const Pose& T_world_camera);

  /// Raycasts the zero level set as seen by camera `K` at T_world_camera into
  /// world-frame vertex and normal maps (resized to K; invalid = NaN). With a
  /// `depth_hint` (same size, metres: the frame just integrated), each ray
  /// searches only within 1.5 mu of its measured depth and pixels without one
  /// stay invalid; without a hint every ray marches the whole volume,
  /// skipping unobserved bricks. Normals are the TSDF gradient.
  void raycast(const Pose& T_world_camera, const PinholeF& K, const DepthMap* depth_hint,
               PointMap& vertices, PointMap& normals) const;

  /// Trilinearly interpolated normalised TSDF at a world point; false where
  /// any of the 8 surrounding voxels was never observed or outside.
  bool sample(const Eigen::Vector3f& p_world, float& tsdf) const;

  const Voxel& voxel(int x, int y, int z) const {
    return voxels_[static_cast<std::size_t>(x) + n_ * (static_cast<std::size_t>(y) + n_ * z)];
  }
  bool brickObserved(int bx, int by, int bz) const {
    return observed_[bx + nb_ * (by + nb_ * bz)] != 0;
  }
  int observedBrickCount() const;
  /// Bricks visited by the last `integrate`.
  int lastIntegratedBricks() const { return static_cast<int>(frame_bricks_.size()); }

  /// A float copy of the observed region (bounding box of observed bricks) for
  /// marching cubes: SDF in metres and a validity mask (weight > 0).
  /// `dims` is zero when nothing was observed.
  void exportGrid(std::vector<float>& sdf_m, std::vector<std::uint8_t>& valid,
                  Eigen::Vector3i& dims, Eigen::Vector3d& grid_origin) const;

 private:
  bool sampleGrid(const Eigen::Vector3f& g, float& f) const;
  void markBricks(const DepthMap& depth, const PinholeF& K, const Pose& T_world_camera);

  VolumeParams params_;
  int n_ = 0;
  int nb_ = 0;
  float vs_ = 0;
  float mu_ = 0;
  Eigen::Vector3f origin_;
  std::vector<Voxel> voxels_;
  std::vector<std::uint8_t> observed_;    // per brick, ever integrated
  std::vector<std::uint8_t> frame_mark_;  // per brick, scratch of one integrate call
  std::vector<int> frame_bricks_;         // bricks of the last integrate call
};

/// Marching cubes of the volume's zero level set where observed (weight > 0),
/// welded, normals from the TSDF gradient, world coordinates in metres.
/// Follows Lorensen & Cline 1987 via engine/meshing/marching_cubes.h.
/// @throws Cancelled when `progress` is cancelled.
TriangleMesh extractMesh(const TsdfVolume& volume, const Progress& progress = Progress());

}  // namespace headscan::fusion
