#include "engine/fusion/kinect_fusion.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <sstream>
#include <utility>

#include "engine/core/error.h"
#include "engine/fusion/pose_blend.h"

namespace headscan::fusion {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

}  // namespace

std::string frameRejectionReason(const DepthImage& depth, const CameraIntrinsics& expected,
                                 double min_valid_fraction) {
  const std::string bad = depth.intrinsics.validate();
  if (!bad.empty()) return "intrinsics: " + bad;
  if (depth.width() != expected.width || depth.height() != expected.height) {
    std::ostringstream s;
    s << "frame is " << depth.width() << " x " << depth.height() << ", the session's camera is "
      << expected.width << " x " << expected.height;
    return s.str();
  }
  if (depth.data.size() != static_cast<std::size_t>(depth.width()) * depth.height())
    return "frame holds " + std::to_string(depth.data.size()) + " pixels, not width x height";
  if (!(depth.units_per_metre > 0) || !std::isfinite(depth.units_per_metre))
    return "depth scale (units per metre) is not a positive number";
  const double lo = depth.intrinsics.min_depth_m * depth.units_per_metre;
  const double hi = depth.intrinsics.max_depth_m * depth.units_per_metre;
  // Counted in parallel: this runs on every frame before anything else.
  using Counts = std::pair<std::size_t, std::size_t>;  // zeros, in range
  const auto [zeros, in_range] = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, depth.data.size(), 16384), Counts{0, 0},
      [&](const tbb::blocked_range<std::size_t>& r, Counts c) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const auto d = depth.data[i];
          c.first += d == 0;
          c.second += d != 0 && d >= lo && d <= hi;
        }
        return c;
      },
      [](Counts a, const Counts& b) {
        return Counts{a.first + b.first, a.second + b.second};
      });
  const double n = static_cast<double>(depth.data.size());
  if (in_range >= min_valid_fraction * n && in_range > 0) return {};
  if (zeros == depth.data.size()) return "no depth at all (every pixel is 0)";
  std::ostringstream s;
  s << "only " << in_range << " of " << depth.data.size()
    << " pixels hold a depth inside the camera's range";
  if (zeros + in_range < depth.data.size() / 2) s << " (saturated or out of range)";
  return s.str();
}

Eigen::Vector3d volumeOriginForCentre(const VolumeParams& volume, const Eigen::Vector3d& centre) {
  const double half = 0.5 * (volume.resolution - 1) * volume.voxel_size_m;
  return centre - Eigen::Vector3d::Constant(half);
}

KinectFusion::KinectFusion(const FusionParams& params, const CameraIntrinsics& intrinsics)
    : params_(params), intrinsics_(intrinsics), volume_(params.volume) {
  const std::string why = params.validate();
  if (!why.empty()) throw InputError(std::string("reconstruction parameters"), why);
  const std::string bad = intrinsics.validate();
  if (!bad.empty()) throw InputError(std::string("camera intrinsics"), bad);
  camera_ = PinholeF::from(intrinsics);
  raw_.resize(intrinsics.width, intrinsics.height);
  unfiltered_.resize(intrinsics.width, intrinsics.height);
  model_vertices_.resize(intrinsics.width, intrinsics.height);
  model_normals_.resize(intrinsics.width, intrinsics.height);
}

Pose KinectFusion::predictPose(const std::optional<Pose>& hw) const {
  if (hw) {
    // The hardware's motion since the last frame applied to our last pose:
    // its absolute drift does not enter ICP's initial guess.
    if (prev_hw_) return orthonormalized(pose_ * (prev_hw_->inverse() * *hw));
    return *hw;
  }
  // Constant velocity.
  if (tracked_frames_ >= 2 && !lost_)
    return orthonormalized(pose_ * (prev_pose_.inverse() * pose_));
  return pose_;
}

FrameResult KinectFusion::processFrame(const DepthImage& depth,
                                       const std::optional<Pose>& hardware_pose_in, int frame_index,
                                       const std::optional<PoseSigma>& hardware_motion_sigma,
                                       const std::optional<PoseSigma>& hardware_pose_sigma) {
  FrameResult out;
  out.record.frame = frame_index;
  std::optional<Pose> hw;
  if (params_.pose.use_hardware && hardware_pose_in && hardware_pose_in->matrix().allFinite())
    hw = orthonormalized(*hardware_pose_in);

  const std::string reject =
      frameRejectionReason(depth, intrinsics_, params_.loss.min_valid_fraction);
  if (!reject.empty()) {
    out.record.state = TrackingState::Rejected;
    out.record.reason = reject;
    out.pose = initialised_ ? predictPose(hw) : (hw ? *hw : initial_pose_);
    if (initialised_) {
      prev_pose_ = pose_;
      pose_ = out.pose;
    }
    if (hw) prev_hw_ = hw;
    return out;
  }

  const double cpu0 = processCpuMs();
  auto t0 = Clock::now();
  const DepthMap& tracked = dropDepthEdges(depth);
  bilateralFilter(tracked, params_.filter, pyramid_.depth[0]);
  pyramid_.build(intrinsics_, params_.icp.levels, static_cast<float>(params_.filter.sigma_depth_m));
  out.timings.filter_ms = msSince(t0);

  Pose pose;
  bool integrate = true;
  if (!initialised_) {
    pose = hw ? *hw : initial_pose_;
    out.record.state = TrackingState::Good;
    out.record.inlier_ratio = 1.0;
  } else {
    const Pose prior = predictPose(hw);
    t0 = Clock::now();
    IcpResult icp;
    if (have_model_) {
      const ModelView model{&model_vertices_, &model_normals_, camera_, model_pose_};
      IcpPrior map_prior;
      map_prior.pose = prior;
      map_prior.sigma_rotation_rad.setConstant(params_.pose.prior_sigma_rotation_deg * M_PI /
                                               180.0);
      map_prior.sigma_translation_m.setConstant(params_.pose.prior_sigma_translation_m);
      const double scale = params_.pose.prior_sigma_scale;
      if (hardware_motion_sigma && scale > 0) {
        const Eigen::Vector3d r = scale * hardware_motion_sigma->rotation_rad;
        const Eigen::Vector3d t = scale * hardware_motion_sigma->translation_m;
        // A sigma of 0 would make the prior a hard constraint and a NaN
        // would poison the solve: such a model is not used at all.
        if (r.allFinite() && t.allFinite() && r.minCoeff() > 0 && t.minCoeff() > 0) {
          map_prior.sigma_rotation_rad = r;
          map_prior.sigma_translation_m = t;
        }
      }
      const bool use_prior = hw && prev_hw_ && params_.pose.prior_in_icp;
      // The absolute hardware pose as a second term: what the motion prior
      // lets accumulate (the motion's own bias) it pulls back.
      IcpPrior anchor;
      bool use_anchor = false;
      const double abs_scale = params_.pose.absolute_prior_scale;
      if (use_prior && hardware_pose_sigma && abs_scale > 0) {
        const Eigen::Vector3d r = abs_scale * hardware_pose_sigma->rotation_rad;
        const Eigen::Vector3d t = abs_scale * hardware_pose_sigma->translation_m;
        if (r.allFinite() && t.allFinite() && r.minCoeff() > 0 && t.minCoeff() > 0) {
          anchor.pose = *hw;
          anchor.sigma_rotation_rad = r;
          anchor.sigma_translation_m = t;
          // The hardware's tilt error is a constant bias (the floor's
          // curvature inside the loop, which the accelerometer cannot tell
          // from its offset: 0.3 degree of camera pitch on the simulator's
          // floor) that an anchor on the tilt imposes every frame (measured:
          // docs/fusion.md "Tracking round the head"); the motion prior holds
          // the tilt from frame to frame.
          if (!params_.pose.absolute_prior_tilt)
            anchor.sigma_rotation_rad.head<2>().setConstant(
                std::numeric_limits<double>::infinity());
          use_anchor = true;
        }
      }
      icp = alignFrameToModel(pyramid_, model, prior, params_.icp, use_prior ? &map_prior : nullptr,
                              use_anchor ? &anchor : nullptr);
    }
    out.timings.icp_ms = msSince(t0);
    out.record.icp_residual_m = icp.rms_residual_m;
    out.record.inlier_ratio = icp.inlier_ratio;

    std::string why;
    const double jump_t = translationDistanceBetween(icp.pose, prior);
    const double jump_r = rotationAngleBetween(icp.pose, prior) * 180.0 / M_PI;
    std::ostringstream s;
    if (!have_model_) {
      s << "no model to track against";
    } else if (!icp.solved) {
      s << "ICP found too few correspondences (" << icp.inliers << ")";
    } else if (icp.inlier_ratio < params_.loss.min_inlier_ratio) {
      s << "inlier ratio " << icp.inlier_ratio << " < " << params_.loss.min_inlier_ratio;
    } else if (icp.rms_residual_m > params_.loss.max_rms_residual_m) {
      s << "residual " << icp.rms_residual_m * 1000 << " mm > "
        << params_.loss.max_rms_residual_m * 1000 << " mm";
    } else if (jump_t > params_.loss.max_translation_jump_m ||
               jump_r > params_.loss.max_rotation_jump_deg) {
      s << "implausible motion against the " << (hw ? "hardware" : "predicted") << " pose ("
        << jump_t * 1000 << " mm, " << jump_r << " deg)";
    }
    why = s.str();

    if (!why.empty()) {
      pose = prior;
      integrate = false;
      out.record.state = TrackingState::Lost;
      out.record.reason = why;
      lost_ = true;
    } else {
      pose = orthonormalized(icp.pose);
      if (hw && params_.pose.hardware_weight > 0) {
        const double wi = params_.pose.icp_weight, wh = params_.pose.hardware_weight;
        if (params_.pose.mode == BlendMode::Absolute) {
          pose = blendPoses(pose, wi, *hw, wh);
        } else if (prev_hw_) {
          const Pose d_icp = pose_.inverse() * pose;
          const Pose d_hw = prev_hw_->inverse() * *hw;
          pose = orthonormalized(pose_ * blendPoses(d_icp, wi, d_hw, wh));
        }
      }
      out.record.state = lost_ ? TrackingState::Recovered : TrackingState::Good;
      lost_ = false;
    }
  }

  if (integrate) {
    t0 = Clock::now();
    integrateDepth(pose);
    out.timings.integrate_ms = msSince(t0);
    ++tracked_frames_;
  }
  t0 = Clock::now();
  // After a loss the frame's depth says nothing about where the model is.
  // The model where the tracked depth is, so ICP's model is what it was
  // without the rims.
  volume_.raycast(pose, camera_, integrate ? &tracked : nullptr, model_vertices_, model_normals_);
  out.timings.raycast_ms = msSince(t0);
  out.timings.cpu_ms = processCpuMs() - cpu0;
  model_pose_ = pose;
  have_model_ = true;

  prev_pose_ = initialised_ ? pose_ : pose;
  pose_ = pose;
  if (hw) prev_hw_ = hw;
  initialised_ = true;
  out.pose = pose;
  out.integrated = integrate;
  return out;
}

const DepthMap& KinectFusion::dropDepthEdges(const DepthImage& depth) {
  depthToMetres(depth, unfiltered_);
  // With the near-side rule the rim pixels are integrated but not tracked:
  // a rim's grazing return lies off its surface by millimetres along the
  // ray, which the TSDF's average absorbs and ICP's point-to-plane residual
  // does not (ATE equal or lower on 5 of 7 sessions than with ICP fed the
  // rims: docs/fusion.md, "Rims (session 6)").
  const bool keep_near = params_.filter.edge_keep_near > 0;
  removeDepthEdges(unfiltered_, static_cast<float>(params_.filter.edge_jump_per_m), raw_,
                   static_cast<float>(params_.filter.edge_keep_near), keep_near,
                   static_cast<float>(params_.filter.edge_near_min_gap),
                   keep_near ? &strict_ : nullptr);
  return keep_near ? strict_ : raw_;
}

void KinectFusion::integrateDepth(const Pose& T_world_camera) {
  const bool keep_near = params_.filter.edge_keep_near > 0;
  volume_.integrate(raw_, camera_, T_world_camera, keep_near ? &strict_ : nullptr,
                    static_cast<float>(params_.filter.edge_near_weight));
}

FrameResult KinectFusion::fuseFrameAtPose(const DepthImage& depth, const Pose& T_world_camera,
                                          int frame_index) {
  FrameResult out;
  out.record.frame = frame_index;
  out.pose = T_world_camera;
  const std::string reject =
      frameRejectionReason(depth, intrinsics_, params_.loss.min_valid_fraction);
  if (!reject.empty()) {
    out.record.state = TrackingState::Rejected;
    out.record.reason = reject;
    return out;
  }
  const double cpu0 = processCpuMs();
  auto t0 = Clock::now();
  dropDepthEdges(depth);
  out.timings.filter_ms = msSince(t0);
  t0 = Clock::now();
  integrateDepth(T_world_camera);
  out.timings.integrate_ms = msSince(t0);
  out.timings.cpu_ms = processCpuMs() - cpu0;
  out.record.state = TrackingState::Good;
  out.record.inlier_ratio = 1.0;
  out.integrated = true;
  prev_pose_ = initialised_ ? pose_ : T_world_camera;
  pose_ = model_pose_ = T_world_camera;
  initialised_ = true;
  ++tracked_frames_;
  return out;
}

}  // namespace headscan::fusion
