#pragma once
// Projective point-to-plane ICP, frame to model (Newcombe et al. 2011,
// sec. 3.5; point-to-plane: Chen & Medioni 1992; linearisation: Low 2004).
// Coarse to fine over the frame's pyramid; each iteration finds
// correspondences by projecting the frame's points into the model's raycast
// maps, rejects them by distance and normal angle, accumulates the 6x6
// normal equations in parallel (TBB) and solves them with Eigen's LDLT.

#include "engine/core/camera.h"
#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/fusion_params.h"
#include "engine/fusion/image.h"

namespace headscan::fusion {

struct IcpResult {
  Pose pose = Pose::Identity();  // T_world_camera of the frame
  /// False when the system was degenerate or had too few correspondences;
  /// `pose` is then the last good estimate.
  bool solved = false;
  double rms_residual_m = 0;  // point-to-plane, inliers of the last finest-level iteration
  /// Inliers / the frame's points that project onto a model point, at the
  /// finest level: parts of the frame outside the volume do not count.
  double inlier_ratio = 0;
  int inliers = 0;
  int iterations = 0;
};

/// The model the frame is aligned to: world-frame vertex and normal maps
/// raycast from camera `camera` at `pose`.
struct ModelView {
  const PointMap* vertices = nullptr;
  const PointMap* normals = nullptr;
  PinholeF camera;
  Pose pose = Pose::Identity();
};

/// A Gaussian prior on the frame's pose for MAP ICP: `pose` (T_world_camera)
/// with per-WORLD-axis standard deviations of the rotation about the camera
/// centre (radians) and of the camera centre's position (metres), as
/// `HardwareMotion::sigma` gives them. Precondition: every sigma > 0; an
/// infinite sigma gives that axis no information.
struct IcpPrior {
  Pose pose = Pose::Identity();
  Eigen::Vector3d sigma_rotation_rad = Eigen::Vector3d::Constant(0.005);
  Eigen::Vector3d sigma_translation_m = Eigen::Vector3d::Constant(0.003);
};

/// The sums of one ICP iteration's point-to-plane normal equations.
struct PointToPlaneSums {
  double ata[21] = {};  // upper triangle of J^T W J, row by row
  double atb[6] = {};   // -J^T W r
  double err = 0;       // sum of r^2 over the inliers
  int count = 0;        // inliers
  int valid = 0;        // frame points that found a model point (before rejection)

  void add(const PointToPlaneSums& o);
};

/// One iteration's sums: the frame's points (`vertices`, `normals`, camera
/// frame; every `stride`-th pixel of every `stride`-th row) moved by `T`
/// (T_world_camera), each matched to the model point it projects onto,
/// rejected beyond `max_distance_m` or when the normals' cosine is below
/// `min_normal_cos`, weighted by Huber's IRLS weight (`huber_delta_m`, 0:
/// none). Rows are summed in float, rows into the double totals, in
/// parallel. `vectorised` (default) sums a row in AVX2 lanes where the
/// processor has it, each sum getting the same rounded products in the same
/// order as the scalar loop (false): the same bits (tested).
PointToPlaneSums pointToPlaneSums(const PointMap& vertices, const PointMap& normals, int stride,
                                  const ModelView& model, const Pose& T, float max_distance_m,
                                  float min_normal_cos, float huber_delta_m,
                                  bool vectorised = true);

/// Aligns `frame` (camera-frame pyramid) to `model`, starting from `initial`
/// (T_world_camera). With a `prior`, minimises the MAP cost
///   sum_i rho(n_i . (T p_i - q_i)) / sigma_point^2 + |log(T_prior T^-1)|^2_Lambda
/// (Gauss-Newton on the left-multiplied update; rho = Huber with
/// params.huber_delta_m, Lambda the prior's information): the surface fixes
/// what it constrains, the prior what it leaves free, so a degenerate
/// system (a plane, a near-round head) is still solved. `anchor` (optional)
/// is a second Gaussian term of the same form, added to the same normal
/// equations: the hardware's ABSOLUTE pose with its absolute sigmas
/// (HardwarePoseEstimator::sigmaAt), where `prior` is the last pose moved
/// by the hardware's motion. A prior on the motion alone lets a bias of that
/// motion (odometry distance against gyro heading) accumulate in the
/// directions the surface leaves free; the anchor bounds it there by the
/// compass heading, the accelerometer tilt and the odometry height, which do
/// not drift. Pure function of its inputs; parallel inside.
IcpResult alignFrameToModel(const DepthPyramid& frame, const ModelView& model, const Pose& initial,
                            const IcpParams& params, const IcpPrior* prior = nullptr,
                            const IcpPrior* anchor = nullptr);

}  // namespace headscan::fusion
