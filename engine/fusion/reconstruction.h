#pragma once
// A whole session through the fusion loop: volume placement from the
// session, hardware poses from its IMU and odometry, every frame through
// KinectFusion, the mesh of the volume; and the figures against ground truth
// (trajectory error, surface accuracy with the comparison engine).

#include <functional>
#include <limits>
#include <map>
#include <vector>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/hardware_pose.h"
#include "engine/fusion/kinect_fusion.h"
#include "engine/fusion/measured_fill.h"
#include "engine/session/session.h"

namespace headscan::fusion {

struct ReconstructionOptions {
  FusionParams params;
  /// Side length (metres) of the volume; when set, the voxel size follows
  /// from it and the resolution (unless `voxel_size_m` is set too, then the
  /// resolution follows, rounded up to a multiple of 8).
  std::optional<double> size_m;
  std::optional<double> voxel_size_m;
  int max_frames = 0;  // 0: all
  bool extract_mesh = true;
  /// Fuse every frame at its ground-truth pose instead of tracking (the
  /// floor of the surface error; frames without one are rejected).
  /// @throws InputError from reconstructSession when the session has no ground truth.
  bool ground_truth_poses = false;
};

struct ReconstructionResult {
  FusionParams params;        // as used: the volume placed
  TriangleMesh mesh;          // world coordinates, metres
  std::map<int, Pose> poses;  // by frame index (FrameRecord::index)
  std::vector<TrackingRecord> tracking;
  std::vector<StageTimings> timings;  // frames that were processed (not rejected)
  bool used_hardware = false;
  /// What the hardware pose calibrated (the accelerometer offset's source:
  /// the camera's own up from the support plane, or the flat floor).
  HardwareCalibration hardware_calibration;
  int lost_frames = 0;
  int rejected_frames = 0;
  double median_ms_per_frame = 0;
  /// Medians per stage, ms.
  StageTimings median_stage_ms;
  std::size_t volume_bytes = 0;
  /// What the measured hole filling did (FusionParams::fill).
  MeshFillReport fill;
};

/// The hardware pose's options for a session as `reconstructSession` takes
/// them: odometry and IMU as `params.pose.use_hardware` says, and the camera's
/// up measured from the level support in `params.pose.camera_up_frames`
/// frames (support_plane.h) when the session has IMU, odometry and a robot.
HardwarePoseOptions hardwarePoseOptions(const Session& session, const FusionParams& params,
                                        const Progress& progress = Progress());

/// Places the volume when its origin is unset: simulated and recorded scans
/// centre it on the scene's look target (manifest.scene.look_target_m) or on
/// the sensor circle's axis at the sensor height; other sessions (TUM) on
/// the point at the median depth of the first frame's centre, seen from `first_pose`.
/// A table scan (manifest.scene.kind "table") gets its volume lowered until
/// the table top, found in the first frame's depth below the centre, is
/// inside (floor 2.5 cm under it), its top kept at least 0.15 m over the
/// centre; when no table is found the volume stays centred.
/// @throws InputError when the first frame cannot be read.
FusionParams placeVolume(const Session& session, FusionParams params, const Pose& first_pose);

/// Reconstructs `session`. `on_frame` (optional) sees every frame's result as
/// it comes (for a progress display). Garbage frames are recorded as rejected
/// and skipped; unreadable frame files are rejected with the reader's message.
/// @throws InputError for an unusable session or parameters; Cancelled.
ReconstructionResult reconstructSession(
    const Session& session, const ReconstructionOptions& options,
    const Progress& progress = Progress(),
    const std::function<void(int, const FrameResult&)>& on_frame = {});

/// Absolute trajectory error (RMSE of camera positions, metres) of
/// `estimated` against the session's ground truth, after the rigid alignment
/// of Horn / Umeyama as the TUM benchmark tools do (when `align`). NaN when
/// fewer than 3 frames have both.
double absoluteTrajectoryRmse(const std::map<int, Pose>& estimated, const Session& session,
                              bool align);

/// The rigid motion (Horn / Umeyama, no scale) that best maps the estimated
/// camera positions onto the ground truth's: T_truth_estimate. The world of
/// a reconstruction is fixed by its first pose (the hardware's, whose
/// lever-arm error on an uneven floor is millimetres); evaluations remove
/// that gauge as the TUM tools do. Identity when fewer than 3 frames have both.
Pose trajectoryAlignment(const std::map<int, Pose>& estimated, const Session& session);

struct SurfaceAccuracy {
  double mean_m = 0;  // two-sided: over the samples of both directions
  double rms_m = 0;
  /// The Hausdorff distance: the larger of the two directions' maxima,
  /// each searched over every point of its side to within 0.01 mm
  /// (compare::directedHausdorff), not the largest of the samples.
  double max_m = 0;
  std::size_t samples = 0;
  /// Each direction alone (where the error comes from): reconstruction to
  /// ground truth (extra or misplaced surface), ground truth to
  /// reconstruction (missing or misplaced surface).
  double max_reconstruction_to_truth_m = 0;
  double max_truth_to_reconstruction_m = 0;
  double mean_reconstruction_to_truth_m = 0;
  double mean_truth_to_reconstruction_m = 0;
  /// Where the largest distance was found (world, metres).
  Eigen::Vector3d worst_point_m = Eigen::Vector3d::Zero();
};

/// The faces of `m` whose three vertices have `keep` set, with their
/// vertices re-indexed (no other attribute kept): the cut surfaceAccuracy
/// makes on both sides. @pre keep.size() == m.vertices.size().
TriangleMesh cutMesh(const TriangleMesh& m, const std::vector<char>& keep);

/// Two-sided distance between the reconstruction near the subject (within
/// `near_m` of `subject`) and the subject's seen surface `visible`, with the
/// comparison engine: exact closest points; mean and RMS over 200k
/// area-uniform face samples each way, the maxima searched exactly.
/// Both are cut to the same box, `region` (the volume, in the
/// reconstruction's frame) shrunk by 1 cm, so that neither the volume's
/// border nor surface outside it counts. `T_truth_reconstruction` maps the
/// reconstruction's frame into the ground truth's (see trajectoryAlignment);
/// the ground-truth meshes are moved by its inverse. When `support_z_m` is
/// finite (the ground truth's table top, or the seated bust's base, in the
/// ground truth's world), both sides also lose what lies below it + 5 mm:
/// the issue measures the subject "after cutting the ground-truth head
/// region", and the support within `near_m` of the subject's base is not the
/// subject (a volume that holds the table would otherwise count its ring
/// round the base as error). @throws InputError for empty meshes.
SurfaceAccuracy surfaceAccuracy(const TriangleMesh& reconstruction, const TriangleMesh& subject,
                                const TriangleMesh& visible, const AxisBox& region,
                                double near_m = 0.02,
                                const Pose& T_truth_reconstruction = Pose::Identity(),
                                double support_z_m = -std::numeric_limits<double>::infinity());

/// The height of the ground truth's support (manifest scene.support_z_m,
/// written by the simulator) for surfaceAccuracy's cut; minus infinity when
/// the session has none (recorded and TUM sessions). Evaluation only: the
/// reconstruction never reads it.
double groundTruthSupportZ(const Session& session);

/// The volume's box in world coordinates.
AxisBox volumeBox(const VolumeParams& volume);

}  // namespace headscan::fusion
