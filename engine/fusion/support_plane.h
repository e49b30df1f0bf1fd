#pragma once
// The camera's own measure of "up": the level plane it sees under the
// subject (the table top, or the floor), fitted in the camera frame.
//
// Why: the accelerometer cannot tell its 0 g offset from a constant lean of
// the robot (a floor shaped like a bowl or a dome inside the loop leans it
// by the same angle all round), and ICP cannot see a constant camera pitch
// on a near-round head; the pitch carries the head 3-5 mm up or down against
// the camera positions (docs/fusion.md "Camera tilt from the support"). A
// building's floor and a table are level to a few hundredths of a degree
// (and a tilted one turns with the heading in the camera frame, so over a
// loop its tilt averages out of the accelerometer's offset).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "engine/core/camera.h"
#include "engine/core/progress.h"
#include "engine/fusion/hardware_pose.h"
#include "engine/session/session.h"

namespace headscan::fusion {

/// RANSAC plane search for a near-horizontal plane in one depth frame.
struct LevelPlaneParams {
  int pixel_stride = 4;        // every 4th pixel of every 4th row
  double max_tilt_deg = 10.0;  // from the expected up (walls are 90 off)
  double inlier_m = 0.006;     // distance to the plane (the noise at 2-3 m and 70 degrees)
  int iterations = 300;        // RANSAC samples
  int refine_passes = 4;       // least-squares refits, each on a robust band
  double min_band_m = 0.002;   // the narrowest band a refit keeps
  int min_inliers = 600;       // of the strided points (about 13,000 for 512 x 424)
  double min_extent_m = 0.30;  // a table or floor, not a shoulder
  unsigned seed = 1;           // the search is deterministic
};

/// A plane n . p + offset = 0 in the camera frame, n unit and on the side of
/// the expected up.
struct LevelPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
  int inliers = 0;
  double rms_m = 0;     // of the inliers' distances to the fitted plane
  double extent_m = 0;  // the inliers' largest spread in the plane
};

/// The plane with the most inliers among those within `max_tilt_deg` of
/// `up_guess_camera` (unit, camera frame), refined by a least-squares fit
/// of its inliers (twice). Nothing when no plane has `min_inliers` points
/// spread over `min_extent_m`. Pixels outside the intrinsics' depth range
/// are ignored. @pre `up_guess_camera` has a non-zero norm.
std::optional<LevelPlane> findLevelPlane(const DepthImage& depth,
                                         const CameraIntrinsics& intrinsics,
                                         const Eigen::Vector3d& up_guess_camera,
                                         const LevelPlaneParams& params = {});

/// The level plane's normal in `frames` frames spread evenly over the
/// session (each at its frame time, depth clock), for
/// HardwarePoseOptions::camera_up. `up_guess_camera` is the mount's up
/// (R_mount^T z). Frames that cannot be read or show no level plane are
/// skipped. Reports progress and checks cancel.
std::vector<CameraUpSample> measureCameraUp(const Session& session,
                                            const Eigen::Vector3d& up_guess_camera, int frames,
                                            const LevelPlaneParams& params = {},
                                            const Progress& progress = Progress());

}  // namespace headscan::fusion
