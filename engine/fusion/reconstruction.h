#pragma once
// A whole session through the fusion loop: volume placement from the
// session, hardware poses from its IMU and odometry, every frame through
// KinectFusion, the mesh of the volume; and the figures against ground truth
// (trajectory error, surface accuracy with the comparison engine).

#include <functional>
#include <map>
#include <vector>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/kinect_fusion.h"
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
};

struct ReconstructionResult {
  FusionParams params;        // as used: the volume placed
  TriangleMesh mesh;          // world coordinates, metres
  std::map<int, Pose> poses;  // by frame index (FrameRecord::index)
  std::vector<TrackingRecord> tracking;
  std::vector<StageTimings> timings;  // frames that were processed (not rejected)
  bool used_hardware = false;
  int lost_frames = 0;
  int rejected_frames = 0;
  double median_ms_per_frame = 0;
  /// Medians per stage, ms.
  StageTimings median_stage_ms;
  std::size_t volume_bytes = 0;
};

/// Places the volume when its origin is unset: simulated and recorded scans
/// centre it on the scene's look target (manifest.scene.look_target_m) or on
/// the sensor circle's axis at the sensor height; other sessions (TUM) on
/// the point at the median depth of the first frame's centre, seen from `first_pose`.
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

struct SurfaceAccuracy {
  double mean_m = 0;
  double rms_m = 0;
  double max_m = 0;
  std::size_t samples = 0;
};

/// Two-sided distance between the reconstruction near the subject (within
/// `near_m` of `subject`) and the subject's seen surface `visible`, both cut
/// to `region` (the volume: what could be reconstructed), with the
/// comparison engine (exact closest points). @throws InputError for empty meshes.
SurfaceAccuracy surfaceAccuracy(const TriangleMesh& reconstruction, const TriangleMesh& subject,
                                const TriangleMesh& visible, const AxisBox& region,
                                double near_m = 0.02);

/// The volume's box in world coordinates.
AxisBox volumeBox(const VolumeParams& volume);

}  // namespace headscan::fusion
