#pragma once
// The reconstruction loop: KinectFusion (Newcombe et al. 2011) with the
// hardware (IMU + odometry) pose of Zhang et al. as ICP's initial guess, as a
// blend partner of the ICP pose and as the fallback when tracking is lost.
//
// Per frame: validate (garbage frames are rejected with a reason and the
// loop goes on), depth to metres, bilateral filter, 3-level vertex/normal
// pyramid, ICP against the model raycast at the previous pose, loss check,
// pose blend, TSDF integration, raycast of the new model. Every buffer lives
// as long as the pipeline: the per-frame loop allocates nothing.

#include <optional>
#include <string>

#include "engine/core/camera.h"
#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/icp.h"
#include "engine/fusion/pose_blend.h"
#include "engine/fusion/tsdf_volume.h"
#include "engine/session/session.h"

namespace headscan::fusion {

/// Milliseconds spent per stage on one frame.
struct StageTimings {
  double filter_ms = 0;  // depth to metres, bilateral filter, pyramid, normals
  double icp_ms = 0;
  double integrate_ms = 0;
  double raycast_ms = 0;
  /// Processor time of the whole frame summed over all threads (ms): on a
  /// shared, loaded machine this is what the frame costs; with N idle
  /// cores the wall time is at least cpu_ms / N.
  double cpu_ms = 0;
  double total() const { return filter_ms + icp_ms + integrate_ms + raycast_ms; }
};

struct FrameResult {
  Pose pose = Pose::Identity();  // T_world_camera used for this frame
  TrackingRecord record;
  StageTimings timings;
  bool integrated = false;
};

/// Why a frame cannot be used at all (empty when usable): wrong size, bad
/// intrinsics, all zero, all out of range. Does not look at the pose.
std::string frameRejectionReason(const DepthImage& depth, const CameraIntrinsics& expected,
                                 double min_valid_fraction);

/// The volume origin (centre of voxel 0) that centres the volume on `centre`.
Eigen::Vector3d volumeOriginForCentre(const VolumeParams& volume, const Eigen::Vector3d& centre);

class KinectFusion {
 public:
  /// `params.volume.origin_m` must be set (see volumeOriginForCentre).
  /// @throws InputError when parameters or intrinsics are invalid.
  KinectFusion(const FusionParams& params, const CameraIntrinsics& intrinsics);

  /// The pose of the first frame when no hardware pose comes with it
  /// (default: identity).
  void setInitialPose(const Pose& T_world_camera) { initial_pose_ = T_world_camera; }

  /// Processes one frame. `hardware_pose` (T_world_camera from IMU and
  /// odometry, time-aligned to this frame) is optional; it is ignored when
  /// params.pose.use_hardware is false. `hardware_motion_sigma` (optional)
  /// is the 1-sigma per world axis of the hardware's motion since the
  /// hardware pose of the previous call (HardwarePoseEstimator::motionBetween):
  /// with params.pose.prior_sigma_scale > 0 it sets the MAP prior's
  /// information instead of the fixed prior sigmas. Sigmas that are not
  /// finite and positive are ignored (the fixed ones are used).
  /// `hardware_pose_sigma` (optional) is the 1-sigma per world axis of
  /// `hardware_pose` itself (HardwarePoseEstimator::sigmaAt): with
  /// params.pose.absolute_prior_scale > 0 and the motion prior on, ICP is
  /// also pulled towards the absolute hardware pose with that information
  /// (IcpPrior `anchor` of alignFrameToModel); without it, or with sigmas
  /// that are not finite and positive, there is no such term.
  FrameResult processFrame(const DepthImage& depth, const std::optional<Pose>& hardware_pose,
                           int frame_index,
                           const std::optional<PoseSigma>& hardware_motion_sigma = std::nullopt,
                           const std::optional<PoseSigma>& hardware_pose_sigma = std::nullopt);

  /// Fuses one frame at a pose given from outside (no tracking): with the
  /// ground-truth poses this measures the floor that the volume, the sensor
  /// noise and the meshing set, apart from tracking. Garbage frames are
  /// rejected as in processFrame.
  FrameResult fuseFrameAtPose(const DepthImage& depth, const Pose& T_world_camera, int frame_index);

  const FusionParams& params() const { return params_; }
  const TsdfVolume& volume() const { return volume_; }
  /// The model as last raycast (world frame), and the pose it was cast from.
  const PointMap& modelVertices() const { return model_vertices_; }
  const PointMap& modelNormals() const { return model_normals_; }
  const Pose& modelPose() const { return model_pose_; }
  const DepthPyramid& pyramid() const { return pyramid_; }
  bool initialised() const { return initialised_; }

 private:
  Pose predictPose(const std::optional<Pose>& hw) const;
  // The frame in metres with its depth edges dropped (raw_, what is
  // integrated) and, with filter.edge_keep_near, the map with both sides of
  // every step dropped (strict_); returns the map tracking uses.
  const DepthMap& dropDepthEdges(const DepthImage& depth);
  // Fuses raw_ at the pose, the rim pixels at filter.edge_near_weight.
  void integrateDepth(const Pose& T_world_camera);

  FusionParams params_;
  CameraIntrinsics intrinsics_;
  PinholeF camera_;
  TsdfVolume volume_;
  DepthMap unfiltered_;  // metres, as measured
  DepthMap raw_;         // metres, depth edges dropped: what is integrated
  // Both sides of every depth step dropped (only with filter.edge_keep_near;
  // raw_ is that map otherwise): what tracking sees.
  DepthMap strict_;
  DepthPyramid pyramid_;
  PointMap model_vertices_;
  PointMap model_normals_;
  Pose model_pose_ = Pose::Identity();
  Pose initial_pose_ = Pose::Identity();
  Pose pose_ = Pose::Identity();       // last frame's pose
  Pose prev_pose_ = Pose::Identity();  // the one before (constant-velocity prediction)
  std::optional<Pose> prev_hw_;
  bool initialised_ = false;
  bool have_model_ = false;
  bool lost_ = false;
  int tracked_frames_ = 0;
};

}  // namespace headscan::fusion
