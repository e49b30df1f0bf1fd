#pragma once
// A dense TSDF volume of compact voxels (int16 TSDF, uint16 weight) with a
// brick map (8^3 voxels a brick) that records which parts were ever observed,
// so that integration visits only the bricks near the measured surface and
// the raycast skips unobserved space brick by brick. Voxels are stored brick
// after brick (8^3 = 2 KiB contiguous), so integrating a brick reads and
// writes one block of memory instead of 64 cache lines on 8 pages.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/camera.h"
#include "engine/core/mesh.h"
#include "engine/core/progress.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/image.h"
#include "engine/fusion/tsdf_kernels.h"

namespace headscan::fusion {

/// How measurements enter the TSDF and which voxels are meshed: what sets the
/// reconstruction's error floor (docs/fusion.md, "Where the max error comes
/// from", has the measurements behind each default).
struct TsdfOptions {
  /// Weight each measurement by the Kinect v2's noise at its incidence angle
  /// (incidenceWeight, Fankhauser et al. 2015), the angle taken from the
  /// depth map's own normal; false: every measurement weighs one frame.
  /// Off by default: it lowers the ground-truth-pose floor (mean and RMS on
  /// every subject measured) but the tracked bust's ATE rose from 0.99 to
  /// 1.97 mm with it (docs/fusion.md), so it waits for a tracking check on
  /// more sessions.
  bool incidence_weighting = false;
  /// Measurements whose estimated incidence exceeds this (degrees) are not
  /// fused at all (only with incidence_weighting).
  double max_incidence_deg = 80.0;
  /// The sample is the distance to the measured point's tangent plane (the
  /// projective distance times cos theta, Bylow et al. 2013) instead of the
  /// distance along the ray, which overestimates it by 1 / cos theta.
  bool point_to_plane = false;
  /// Marching cubes meshes only cells whose 8 voxels carry at least this
  /// weight (frames at normal incidence): a surface that a few grazing or
  /// stray measurements alone support is left open instead of guessed.
  /// 0: every observed voxel.
  double mesh_min_weight = 0.0;
  /// Marching cubes leaves out voxels near the zero level (within 1.5
  /// voxels) whose TSDF gradient is steeper than this (metres per metre; a
  /// distance field has 1, a projective one 1 / cos theta): such a crossing
  /// is no measured surface but where the band behind one surface meets free
  /// space carved by rays that passed it. 0: off.
  double mesh_max_gradient = 0.0;
  /// Marching cubes meshes only surface that measurements touched (on by
  /// default): a voxel is "measured near" when at least
  /// `mesh_min_near_samples` of its samples had a distance |sdf| along the
  /// ray of at most `mesh_near_voxels` voxels (a measured point lay that close
  /// along the voxel's own ray), and a voxel is meshed only when a
  /// measured-near voxel in its 3 x 3 x 3 neighbourhood saw the surface
  /// there from the front (below). So every cell with a measured-near corner
  /// is meshed. What it leaves out (docs/fusion.md, "Where the max error
  /// comes from"): zero crossings where the band behind a surface meets
  /// space carved by rays that passed it (under the chin, where no ray meets
  /// the surface below 75 degrees) and the closed blobs that one stray
  /// return makes. 0: off (every observed voxel is meshed). Costs 4 bytes a
  /// voxel (64 MiB at 256^3, 128 MiB with the TSDF).
  double mesh_near_voxels = 1.0;
  /// See mesh_near_voxels: how many near samples (of any frames) make a
  /// voxel measured near; 2 leaves out what a single return alone supports.
  int mesh_min_near_samples = 2;
  /// See mesh_near_voxels: a voxel is meshed only when the surface there
  /// (its TSDF gradient, pointing to free space) and the mean ray of the near
  /// samples of a measured-near neighbour make an angle of at most this
  /// (degrees) with the ray reversed. A surface can only be measured from its
  /// front, so the mean ray of the samples that measured it meets it from the
  /// front (under 90 degrees); a crossing that every ray met from behind
  /// (the underside of the chin, closed by the band behind its front and the
  /// space carved below it, while every ray came from above) was never
  /// measured. 0: no direction test.
  double mesh_max_view_angle_deg = 90.0;
  /// Half-width (pixels) of the differences that give each pixel's normal:
  /// wider than 1 so the sensor's noise does not swamp the angle.
  int normal_radius_px = 2;
  /// Speed only: the integration projects a brick's rows of 8 voxels into
  /// the image with AVX2 where the processor has it, with the scalar loop's
  /// arithmetic lane by lane (the same pixels, so the same volume, tested);
  /// false: the scalar loop everywhere.
  bool vectorised = true;
};

namespace detail {
/// Memory for the volume's per-voxel arrays (tens of MiB): 2 MiB aligned and
/// asked of the kernel as transparent huge pages, so that the integration's
/// and raycast's scattered accesses miss the TLB less. Page-aligned blocks
/// for small sizes. @throws std::bad_alloc.
void* allocateVoxelMemory(std::size_t bytes);
void freeVoxelMemory(void* p, std::size_t bytes);

template <typename T>
struct VoxelAllocator {
  using value_type = T;
  VoxelAllocator() = default;
  template <typename U>
  VoxelAllocator(const VoxelAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocateVoxelMemory(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { freeVoxelMemory(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const VoxelAllocator<U>&) const {
    return true;
  }
};
}  // namespace detail

class TsdfVolume {
 public:
  static constexpr int kBrick = 8;
  static_assert(kBrick == 8, "index() and the loops assume 8^3 bricks");

  /// @throws InputError when the parameters are invalid or the origin is not
  /// finite (place the volume before constructing it).
  explicit TsdfVolume(const VolumeParams& params, const TsdfOptions& options = {});

  const TsdfOptions& options() const { return options_; }
  /// Takes effect from the next integrate / exportGrid.
  void setOptions(const TsdfOptions& options) { options_ = options; }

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
  /// touches gets the projective TSDF update (tsdf_kernels.h), weighted by
  /// the pixel's incidence (TsdfOptions). Not thread-safe against other calls
  /// on this volume; runs in parallel inside.
  /// With `strict` (the same frame with both sides of every depth step
  /// dropped, removeDepthEdges' strict map) a pixel that `depth` has and
  /// `strict` lacks, a rim pixel kept by the near-side edge rule, is fused at
  /// `rim_weight` (0..1] of its weight, at least the smallest unit: a rim's
  /// grazing return, fused at a tracked pose a millimetre off, lands beside
  /// its surface (docs/fusion.md, "Rims (session 6)").
  /// @throws InputError when `strict` is not the size of `depth` or
  /// `rim_weight` is not in (0, 1].
  void integrate(const DepthMap& depth, const PinholeF& K, const Pose& T_world_camera,
                 const DepthMap* strict = nullptr, float rim_weight = 1.0f);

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

  const Voxel& voxel(int x, int y, int z) const { return voxels_[index(x, y, z)]; }
  bool brickObserved(int bx, int by, int bz) const {
    return observed_[bx + nb_ * (by + nb_ * bz)] != 0;
  }
  int observedBrickCount() const;
  /// Bricks visited by the last `integrate`.
  int lastIntegratedBricks() const { return static_cast<int>(frame_bricks_.size()); }

  /// How many samples of voxel (x, y, z) lay within
  /// TsdfOptions::mesh_near_voxels of their measured point (saturates at
  /// 255); 0 when that option is off.
  int nearSamples(int x, int y, int z) const {
    return near_.empty() ? 0 : near_[index(x, y, z)].hits;
  }
  /// The mean world direction (not normalised; zero when none) of the rays
  /// of the first 32 of those near samples.
  Eigen::Vector3f nearViewDirection(int x, int y, int z) const;

  /// Weight of a voxel in frames at normal incidence.
  static float weightFrames(const Voxel& v) {
    return static_cast<float>(v.weight) / static_cast<float>(kWeightUnit);
  }

  /// A float copy of the observed region (bounding box of observed bricks) for
  /// marching cubes: SDF in metres and a validity mask (weight > 0, at
  /// least TsdfOptions::mesh_min_weight, and near a measured-near voxel that
  /// saw it from the front when TsdfOptions::mesh_near_voxels is on).
  /// `dims` is zero when nothing was observed.
  void exportGrid(std::vector<float>& sdf_m, std::vector<std::uint8_t>& valid,
                  Eigen::Vector3i& dims, Eigen::Vector3d& grid_origin) const;

 private:
  bool sampleGrid(const Eigen::Vector3f& g, float& f) const;
  void markBricks(const DepthMap& depth, const PinholeF& K, const Pose& T_world_camera);
  void computePixelWeights(const DepthMap& depth, const PinholeF& K);
  void weighRims(const DepthMap& depth, const DepthMap& strict, float rim_weight);

  VolumeParams params_;
  TsdfOptions options_;
  int n_ = 0;
  int nb_ = 0;
  float vs_ = 0;
  float mu_ = 0;
  Eigen::Vector3f origin_;
  std::vector<Voxel, detail::VoxelAllocator<Voxel>> voxels_;
  // Brick-major: brick (x / 8, y / 8, z / 8) in the brick map's order, then
  // x, y, z inside the brick (x fastest).
  std::size_t index(int x, int y, int z) const {
    const std::size_t brick =
        static_cast<std::size_t>(x >> 3) +
        static_cast<std::size_t>(nb_) *
            (static_cast<std::size_t>(y >> 3) + static_cast<std::size_t>(nb_) * (z >> 3));
    return (brick << 9) + static_cast<std::size_t>((x & 7) | ((y & 7) << 3) | ((z & 7) << 6));
  }
  // Per voxel (TsdfOptions::mesh_near_voxels): the count of near samples and the
  // mean of their rays' world directions in units of 1/127; empty when off.
  struct NearVoxel {
    std::uint8_t hits = 0;
    std::int8_t dir[3] = {0, 0, 0};
  };
  static_assert(sizeof(NearVoxel) == 4, "one word a voxel");
  std::vector<NearVoxel, detail::VoxelAllocator<NearVoxel>> near_;  // same order as voxels_
  std::vector<std::uint8_t> observed_;                              // per brick, ever integrated
  std::vector<std::uint8_t> frame_mark_;     // per brick, scratch of one integrate call
  std::vector<int> frame_bricks_;            // bricks of the last integrate call
  std::vector<std::uint16_t> pixel_weight_;  // per pixel of the frame being fused, fixed point
  std::vector<float> pixel_cos_;             // its estimated cos(incidence)
};

/// Marching cubes of the volume's zero level set where observed (weight > 0),
/// welded, normals from the TSDF gradient, world coordinates in metres.
/// Follows Lorensen & Cline 1987 via engine/meshing/marching_cubes.h.
/// @throws Cancelled when `progress` is cancelled.
TriangleMesh extractMesh(const TsdfVolume& volume, const Progress& progress = Progress());

}  // namespace headscan::fusion
