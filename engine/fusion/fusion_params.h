#pragma once
// Parameters of the reconstruction (KinectFusion with hardware pose fusion).
// Every field has its default and unit; the whole struct round-trips through
// the session's JSON (manifest.stages["reconstruct"]) so that a result can be
// reproduced from its session.

#include <Eigen/Core>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace headscan::fusion {

/// Where the TSDF volume sits and how fine it is.
struct VolumeParams {
  int resolution = 256;         // voxels per side (a multiple of the brick size, 8)
  double voxel_size_m = 0.002;  // 256 x 2 mm = 0.512 m, a head and shoulders
  /// World position of the centre of voxel (0, 0, 0); NaN = place from the first frame.
  Eigen::Vector3d origin_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Truncation distance mu of the TSDF; KinectFusion uses a few voxels.
  double truncation_m = 0.008;
  /// W_alpha: the weight is capped here, so the running average becomes a
  /// moving average over about this many frames (Newcombe et al. 2011, eq. 11-13).
  int max_weight = 64;

  double sideLength() const { return resolution * voxel_size_m; }
};

/// Bilateral filter of the depth image (Tomasi & Manduchi 1998, as KinectFusion).
struct FilterParams {
  int radius_px = 2;            // window (2r+1)^2
  double sigma_space_px = 2.0;  // spatial Gaussian
  double sigma_depth_m = 0.02;  // range Gaussian; larger steps are edges and kept apart
  /// Pixels next to a depth step larger than this fraction of their depth
  /// (0.02: 2 cm at 1 m) are dropped before filtering and integration
  /// (flying pixels; removeDepthEdges). 0 keeps them.
  double edge_jump_per_m = 0.02;
  /// Keeps the near side of such a step (removeDepthEdges' keep_smooth with
  /// near_side_only): a pixel nearer than the neighbour across the step whose
  /// two pixels on the other side predict it linearly within this times the
  /// jump threshold, the occluder's clean rim (a crown against the far wall).
  /// The far side and mixed pixels are still dropped; the rim pixels are
  /// integrated but not tracked (ICP and its model get the two-sided map).
  /// 0 (the default): both sides dropped. 1 (with edge_near_min_gap 3 and
  /// edge_near_weight 0.25) fuses the crowns: with tracking the ATE, mean
  /// and RMS are equal or lower on all seven sessions measured and
  /// demosthenes' max falls 11.8 -> 4.7 mm, but the max rises on three (the
  /// mannequin's underside 8.0 -> 11.3 mm): docs/fusion.md, "Rims (session
  /// 6)". So it stays off.
  double edge_keep_near = 0.0;
  /// With edge_keep_near: the near side is kept only where the farther
  /// pixels across its steps lie at least this times the jump threshold
  /// behind it (3: 6 % of the depth, 5 cm at 0.8 m; removeDepthEdges'
  /// near_min_gap). In front of a near background a mixed pixel passes the
  /// line test too often to be told from the rim: with 0 the mannequin's
  /// floor max rose 6.8 -> 12.0 mm from mixes of its overhang's edge and the
  /// neck behind it (docs/fusion.md, "Rims (session 6)"). 0: any step.
  double edge_near_min_gap = 3.0;
  /// With edge_keep_near: the TSDF weight of a rim pixel's measurement, as a
  /// fraction (0, 1] of a frame (TsdfVolume::integrate's rim_weight). A
  /// grazing return fused at a tracked pose a millimetre off lands beside
  /// its surface; at 0.25 the tracked mean and RMS with the rule were equal
  /// or lower than without it on all seven sessions, at 1 the mean was
  /// higher on five (docs/fusion.md, "Rims (session 6)").
  double edge_near_weight = 0.25;
};

/// Projective point-to-plane ICP, frame to model (Newcombe et al. 2011, sec. 3.5).
struct IcpParams {
  int levels = 3;
  /// Iterations per pyramid level, finest first.
  int iterations[3] = {4, 5, 8};
  double max_distance_m = 0.03;      // correspondences farther apart are rejected
  double max_normal_angle_deg = 30;  // and those whose normals disagree more
  /// Stop a level when the update is smaller than this (metres / radians).
  double convergence_translation_m = 1e-5;
  double convergence_rotation_rad = 1e-5;
  /// Pixel stride of the input points used at the finest level (1 = all).
  int finest_stride = 2;
  /// Huber threshold on the point-to-plane residual (metres): larger
  /// residuals (edges, flying pixels, the model's unfinished rim) get the
  /// weight delta / |r| instead of 1 (Huber 1964; IRLS). 0 = plain least squares.
  double huber_delta_m = 0.003;
  /// The data term's residual sigma (metres, about the Kinect v2's axial
  /// noise at 1 m): scales the point-to-plane term against the prior's
  /// information in MAP ICP.
  double point_sigma_m = 0.0015;
};

/// When is a frame's tracking considered lost.
struct TrackingLossParams {
  double min_inlier_ratio = 0.35;     // of the frame's points that land on the model (finest level)
  double max_rms_residual_m = 0.006;  // point-to-plane RMS of the inliers
  double max_translation_jump_m = 0.05;  // ICP against the prior (hardware or previous)
  double max_rotation_jump_deg = 8.0;
  /// A frame is rejected (not tracked, not integrated) when fewer of its
  /// pixels than this fraction have a depth inside the camera's range.
  double min_valid_fraction = 0.02;
};

enum class BlendMode {
  /// The paper: final = blend(ICP pose, hardware pose) in the world frame.
  Absolute,
  /// Blend the frame-to-frame motions instead, so slow hardware drift does
  /// not pull the estimate away from the model.
  Relative,
};

/// Closing the mesh's holes where the sensor measured surface that the TSDF
/// lost (a crown seen only at its silhouette, whose rim pixels the edge
/// filter drops; a pocket seen by a few grazing returns): each hole up to
/// `max_hole_m` across gets a faired patch (engine/meshing/hole_filling.h),
/// and a patch face stays only where at least `min_frames` frames measured
/// it: a raw return at the face's pixel within `tolerance_m` of its depth,
/// seen within `max_incidence_deg` of its normal. A patch over surface no
/// ray met (the undersides of chin and jaw, which a faired patch would close
/// as well) is left out, so the mesh keeps to what was scanned
/// (docs/fusion.md, "Measured hole filling (session 7)").
struct MeshFillParams {
  /// The largest hole filled: the largest distance between two of its
  /// boundary vertices (a head's crown hole is 5-8 cm). 0: no filling.
  double max_hole_m = 0.12;
  /// A return measures a face when its depth lies this close to the face
  /// centre's (about the Kinect v2's noise at 70 degrees).
  double tolerance_m = 0.004;
  /// ... and the face is seen within this angle of its normal: the Kinect
  /// v2 returns nothing beyond 75 degrees.
  double max_incidence_deg = 75.0;
  int min_frames = 1;
};

/// How the hardware (IMU and odometry) pose is used.
struct PoseFusionParams {
  bool use_hardware = true;
  /// MAP ICP: the hardware motion since the last frame, applied to the last
  /// pose, enters ICP's normal equations as a Gaussian prior on the 6-dof
  /// update (information = 1 / sigma^2 per axis, rotation about the camera
  /// centre). The data fix what the surface constrains; the prior fixes the
  /// directions the surface leaves free (sliding round a near-round head),
  /// and the hardware's absolute bias (tilt, slip) never enters.
  bool prior_in_icp = true;
  /// Per frame, looser than the simulated hardware's motion errors (gyro
  /// 0.044 degrees, odometry 0.54 mm median a frame, docs/fusion.md) so that
  /// filter transients and slip do not pull ICP off the surface.
  double prior_sigma_rotation_deg = 0.3;
  double prior_sigma_translation_m = 0.003;
  /// When the hardware gives its motion's own per-axis sigmas
  /// (HardwarePoseEstimator::motionBetween, as `reconstruct` passes them),
  /// the prior uses those times this factor instead of the fixed sigmas
  /// above (0 = always the fixed ones). The fixed sigmas stay for callers
  /// without an error model (the live wizard, tests).
  double prior_sigma_scale = 1.0;
  /// A second term in ICP's normal equations, towards the hardware's
  /// ABSOLUTE pose (compass heading, accelerometer tilt and odometry, which
  /// do not drift) with its absolute per-axis sigmas
  /// (HardwarePoseEstimator::sigmaAt) times this factor; 0 = off. The
  /// motion prior alone lets the hardware motion's bias (its distance
  /// against its heading) accumulate round a near-round head; this bounds
  /// it (docs/fusion.md "Tracking round the head"). Needs the motion prior
  /// (prior_in_icp) and an error model (reconstruct passes sigmaAt).
  double absolute_prior_scale = 0.3;
  /// Whether that absolute term also holds the tilt (rotation about the
  /// world's horizontal axes). Off: the hardware's tilt error is a constant
  /// bias (the floor's curvature inside the loop), which the anchor would
  /// impose every frame; heading and position are anchored either way.
  bool absolute_prior_tilt = false;
  /// Frames, spread evenly over the session, in which the level support
  /// (table top or floor) measures the camera's up for the hardware pose's
  /// accelerometer offset (support_plane.h; HardwarePoseOptions::camera_up);
  /// 0 = the flat-floor calibration alone. The hardware's tilt is then the
  /// camera's true one, also in the first pose, which tracking keeps: the
  /// flat floor's 0.2-0.3 degree pitch lifted a head 3-5 mm (docs/fusion.md
  /// "Camera tilt from the support").
  int camera_up_frames = 40;
  /// The blend after ICP (the paper's 0.8 ICP / 0.2 hardware; a mode, not the
  /// default: blending the absolute hardware pose pulls the model off its surface).
  double icp_weight = 1.0;
  double hardware_weight = 0.0;
  BlendMode mode = BlendMode::Absolute;
};

struct FusionParams {
  VolumeParams volume;
  FilterParams filter;
  IcpParams icp;
  TrackingLossParams loss;
  PoseFusionParams pose;
  MeshFillParams fill;

  nlohmann::json toJson() const;
  /// Reads the fields present in `j` over the defaults.
  /// @throws InputError naming `source` and the field when a value is out of range.
  static FusionParams fromJson(const nlohmann::json& j, const std::string& source);
  /// Empty when usable, otherwise what is wrong.
  std::string validate() const;
};

std::string toString(BlendMode mode);

}  // namespace headscan::fusion
