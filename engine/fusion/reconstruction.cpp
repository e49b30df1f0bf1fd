#include "engine/fusion/reconstruction.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/compare/distance.h"
#include "engine/compare/hausdorff.h"
#include "engine/compare/sampling.h"
#include "engine/core/error.h"
#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/hardware_pose.h"
#include "engine/fusion/support_plane.h"

namespace headscan::fusion {
namespace {

// The largest distances are found to within this (metres): a hundredth of
// the figures' last printed digit.
constexpr double kMaxTolerance = 1e-5;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Calls `visit(depth)` on the readable frames among a session's first ten,
// in order, until it returns true. A frame that cannot be read is skipped
// here: the reconstruction itself reports it when it reaches it.
template <class Visit>
void visitFirstFrames(const Session& session, Visit&& visit) {
  for (int i = 0; i < std::min(10, session.frameCount()); ++i) {
    DepthImage d;
    try {
      d = session.loadDepth(i);
    } catch (const InputError&) {
      continue;
    }
    if (visit(static_cast<const DepthImage&>(d))) return;
  }
}

// The height (world z) of the table under a subject, from the first
// readable frame among the first ten: its points within `kRadius` of the
// vertical through `centre` and between 5 cm and 0.6 m below it, binned by
// height in 1 cm bins; the table top is the fullest 3-bin window, when it
// holds at least `kMinPoints` points spread over at least `kMinExtent` (a
// table, not the top of a shoulder), and its height is their median. The
// world is z up (the hardware pose's gravity). Nothing when none qualifies.
std::optional<double> supportHeightBelow(const Session& session, const Pose& first_pose,
                                         const Eigen::Vector3d& centre) {
  constexpr double kRadius = 0.35, kTop = 0.05, kDepth = 0.6, kBin = 0.01;
  constexpr int kBins = static_cast<int>(kDepth / kBin), kMinPoints = 2000;
  constexpr double kMinExtent = 0.2;
  const CameraIntrinsics& in = session.manifest().intrinsics;
  std::optional<double> height;
  visitFirstFrames(session, [&](const DepthImage& d) {
    std::vector<Eigen::Vector3d> pts;
    std::vector<int> count(kBins, 0);
    for (int v = 0; v < d.height(); ++v)
      for (int u = 0; u < d.width(); ++u) {
        if (d.at(u, v) == 0) continue;
        const Eigen::Vector3d p = first_pose * in.unproject(u, v, d.metres(u, v));
        const double below = centre.z() - p.z();
        if (below < kTop || below >= kDepth || (p - centre).head<2>().norm() > kRadius) continue;
        ++count[static_cast<int>(below / kBin)];
        pts.push_back(p);
      }
    if (pts.empty()) return false;  // nothing below the subject: the next frame
    int best = -1, best_count = 0;
    for (int b = 0; b < kBins; ++b) {
      const int c = count[b] + (b > 0 ? count[b - 1] : 0) + (b + 1 < kBins ? count[b + 1] : 0);
      if (c > best_count) best = b, best_count = c;
    }
    if (best_count < kMinPoints) return true;
    const double lo = centre.z() - (best + 2) * kBin, hi = centre.z() - (best - 1) * kBin;
    std::vector<double> zs;
    AxisBox extent;
    for (const Eigen::Vector3d& p : pts)
      if (p.z() >= lo && p.z() < hi) {
        zs.push_back(p.z());
        extent.extend(Eigen::Vector3d(p.x(), p.y(), 0));
      }
    if (std::max(extent.size().x(), extent.size().y()) >= kMinExtent) height = median(zs);
    return true;
  });
  return height;
}

// Up in the camera frame on a flat floor: the mount's (R_mount^T z).
Eigen::Vector3d mountUp(const SessionManifest& m) {
  return RobotRig::fromJson(m.robot, "manifest.json robot").T_base_camera.linear().transpose() *
         Eigen::Vector3d::UnitZ();
}

}  // namespace

AxisBox volumeBox(const VolumeParams& volume) {
  AxisBox b;
  const Eigen::Vector3d lo = volume.origin_m;
  b.extend(lo);
  b.extend(lo + Eigen::Vector3d::Constant((volume.resolution - 1) * volume.voxel_size_m));
  return b;
}

HardwarePoseOptions hardwarePoseOptions(const Session& session, const FusionParams& params,
                                        const Progress& progress) {
  const SessionManifest& m = session.manifest();
  HardwarePoseOptions hw_opts;
  hw_opts.use_odometry = params.pose.use_hardware;
  hw_opts.use_imu = params.pose.use_hardware;
  if (hw_opts.use_imu && params.pose.camera_up_frames > 0 && !session.imu().empty() &&
      !session.odometry().empty() && m.robot.is_object())
    hw_opts.camera_up =
        measureCameraUp(session, mountUp(m), params.pose.camera_up_frames, {}, progress);
  return hw_opts;
}

FusionParams placeVolume(const Session& session, FusionParams params, const Pose& first_pose) {
  if (params.volume.origin_m.allFinite()) return params;
  const SessionManifest& m = session.manifest();
  Eigen::Vector3d centre;
  bool placed = false;
  if (m.scene.is_object() && m.scene.contains("look_target_m")) {
    const auto& t = m.scene["look_target_m"];
    if (t.is_array() && t.size() == 3 && t[0].is_number() && t[1].is_number() && t[2].is_number()) {
      centre = {t[0].get<double>(), t[1].get<double>(), t[2].get<double>()};
      placed = true;
    }
  }
  if (!placed && m.robot.is_object() && m.robot.contains("sensor_height_m") &&
      m.robot["sensor_height_m"].is_number()) {
    centre = {0.0, 0.0, m.robot["sensor_height_m"].get<double>()};
    placed = true;
  }
  if (!placed) {
    // The median depth of the first readable frame's central window.
    double depth = 1.0;
    visitFirstFrames(session, [&](const DepthImage& d) {
      std::vector<double> ds;
      for (int v = d.height() / 3; v < 2 * d.height() / 3; ++v)
        for (int u = d.width() / 3; u < 2 * d.width() / 3; ++u)
          if (d.at(u, v) > 0) ds.push_back(d.metres(u, v));
      if (ds.size() <= 100) return false;
      depth = median(ds);
      return true;
    });
    centre = first_pose * Eigen::Vector3d(0, 0, depth);
  }
  // A head on a table (the paper's Algorithm 1) is cut out on the table's
  // plane, so the volume must hold the table top: centred on the head, the
  // default 0.512 m cube stops about 7 cm above the table under the built-in
  // bust. For a scan the technician marked as a table scan, the table top is
  // found in the first frame's depth (what a real session has; the
  // simulator's own support height is not read) and the volume is lowered
  // until its floor is `kBelowSupport` under it, never so far that its top
  // drops below `kAboveTarget` over the centre (the head's centre: half a
  // 0.23 m head above it is the crown, plus a few centimetres).
  constexpr double kBelowSupport = 0.025, kAboveTarget = 0.15;
  if (placed && m.scene.is_object() && m.scene.contains("kind") && m.scene["kind"] == "table") {
    const double half = 0.5 * (params.volume.resolution - 1) * params.volume.voxel_size_m;
    if (const auto support = supportHeightBelow(session, first_pose, centre))
      if (centre.z() - half > *support - kBelowSupport)
        centre.z() = std::max(*support - kBelowSupport + half, centre.z() + kAboveTarget - half);
  }
  params.volume.origin_m = volumeOriginForCentre(params.volume, centre);
  return params;
}

namespace {

// The reconstruction's last step (measured_fill.h) over the session's frames
// at `poses` (by frame index; the fused frames only), read again one at a
// time so that no depth is held through the fusion.
MeshFillReport fillSessionHoles(TriangleMesh& mesh, const Session& session,
                                const std::map<int, Pose>& poses, const MeshFillParams& fill,
                                const Progress& progress) {
  const CameraIntrinsics& K = session.manifest().intrinsics;
  int next = 0;
  const int n = session.frameCount();
  // The raw depth (range limits only): the edge filter's dropped rims are
  // the measurements the patches stand in for.
  const auto nextFrame = [&](DepthMap& depth, Pose& T) {
    for (; next < n; ++next) {
      const auto it = poses.find(session.frame(next).index);
      if (it == poses.end()) continue;
      DepthImage raw;
      try {
        raw = session.loadDepth(next);
      } catch (const InputError&) {
        continue;  // the fusion reported it as rejected
      }
      depthToMetres(raw, depth);
      T = it->second;
      ++next;
      return true;
    }
    return false;
  };
  return fillMeasuredHoles(mesh, fill, PinholeF::from(K), nextFrame, static_cast<int>(poses.size()),
                           progress);
}

}  // namespace

ReconstructionResult reconstructSession(
    const Session& session, const ReconstructionOptions& options, const Progress& progress,
    const std::function<void(int, const FrameResult&)>& on_frame) {
  ReconstructionResult out;
  FusionParams params = options.params;
  if (options.size_m || options.voxel_size_m) {
    if (options.size_m && !(*options.size_m > 0 && *options.size_m <= 20))
      throw InputError(std::string("--size"), "must be in (0, 20] m");
    if (options.voxel_size_m && !(*options.voxel_size_m > 0 && *options.voxel_size_m <= 0.1))
      throw InputError(std::string("--voxel"), "must be in (0, 0.1] m");
    if (options.size_m && options.voxel_size_m) {
      params.volume.voxel_size_m = *options.voxel_size_m;
      const int n = static_cast<int>(std::ceil(*options.size_m / *options.voxel_size_m / 8.0)) * 8;
      if (n > 1024)
        throw InputError(std::string("--size/--voxel"),
                         "ask for " + std::to_string(n) + " voxels a side; at most 1024");
      params.volume.resolution = n;
    } else if (options.size_m) {
      params.volume.voxel_size_m = *options.size_m / params.volume.resolution;
    } else {
      params.volume.voxel_size_m = *options.voxel_size_m;
    }
    // Keep the truncation at 4 voxels, as the default.
    params.volume.truncation_m = 4 * params.volume.voxel_size_m;
  }
  if (const std::string why = params.validate(); !why.empty())
    throw InputError(std::string("reconstruction parameters"), why);
  if (session.frameCount() == 0) throw InputError(session.directory(), "the session has no frames");
  if (options.ground_truth_poses && !session.hasGroundTruth())
    throw InputError(session.directory(), "ground-truth poses asked for, the session has none");

  const SessionManifest& m = session.manifest();
  const HardwarePoseOptions hw_opts = hardwarePoseOptions(session, params, progress.sub(0.0, 0.0));
  const HardwarePoseEstimator hardware(m, session.imu(), session.odometry(), hw_opts);
  out.used_hardware = hardware.available();
  out.hardware_calibration = hardware.calibration();

  // First pose: the hardware's, else ground truth's first (so trajectories
  // compare in the same frame), else identity.
  Pose first = Pose::Identity();
  if (auto hw = hardware.poseAt(session.frame(0).t))
    first = *hw;
  else if (auto gt = session.groundTruthPose(session.frame(0).index))
    first = *gt;
  params = placeVolume(session, params, first);
  out.params = params;

  KinectFusion kf(params, m.intrinsics);
  kf.setInitialPose(first);
  const int frames = options.max_frames > 0 ? std::min(options.max_frames, session.frameCount())
                                            : session.frameCount();
  std::vector<double> total, filter, icp, integ, ray, cpu;
  std::optional<double> prev_hw_t;  // time of the last frame processFrame saw
  for (int i = 0; i < frames; ++i) {
    progress.checkCancelled();
    const FrameRecord& rec = session.frame(i);
    FrameResult r;
    DepthImage depth;
    bool readable = true;
    try {
      depth = session.loadDepth(i);
    } catch (const InputError& e) {
      readable = false;
      r.record.frame = rec.index;
      r.record.state = TrackingState::Rejected;
      r.record.reason = e.what();
      r.pose = kf.initialised() ? kf.modelPose() : first;
    }
    if (readable && options.ground_truth_poses) {
      if (auto gt = session.groundTruthPose(rec.index)) {
        r = kf.fuseFrameAtPose(depth, *gt, rec.index);
      } else {
        r.record.frame = rec.index;
        r.record.state = TrackingState::Rejected;
        r.record.reason = "no ground-truth pose";
        r.pose = first;
      }
    } else if (readable) {
      // The prior's information is the hardware's own error model for the
      // motion since the last frame given to the loop.
      std::optional<PoseSigma> motion_sigma;
      if (prev_hw_t)
        if (auto m = hardware.motionBetween(*prev_hw_t, rec.t)) motion_sigma = m->sigma;
      r = kf.processFrame(depth, hardware.poseAt(rec.t), rec.index, motion_sigma,
                          hardware.sigmaAt(rec.t));
      prev_hw_t = rec.t;
    }
    out.tracking.push_back(r.record);
    out.poses[rec.index] = r.pose;
    if (r.record.state == TrackingState::Lost) ++out.lost_frames;
    if (r.record.state == TrackingState::Rejected) {
      ++out.rejected_frames;
    } else {
      out.timings.push_back(r.timings);
      total.push_back(r.timings.total());
      filter.push_back(r.timings.filter_ms);
      icp.push_back(r.timings.icp_ms);
      integ.push_back(r.timings.integrate_ms);
      ray.push_back(r.timings.raycast_ms);
      cpu.push_back(r.timings.cpu_ms);
    }
    if (on_frame) on_frame(i, r);
    progress.report(static_cast<double>(i + 1) / (frames + (options.extract_mesh ? 2 : 0)),
                    "reconstruct");
  }
  // After the frames: the volume allocates its per-voxel near-sample
  // records (measured-only meshing) at the first integration.
  out.volume_bytes = kf.volume().memoryBytes();
  out.median_ms_per_frame = median(total);
  out.median_stage_ms = {median(filter), median(icp), median(integ), median(ray), median(cpu)};
  if (options.extract_mesh) {
    const double done = static_cast<double>(frames) / (frames + 2);
    const double meshed = static_cast<double>(frames + 1) / (frames + 2);
    out.mesh = extractMesh(kf.volume(), progress.sub(done, meshed));
    // Rejected frames carry a stand-in pose (the model's or the first): no
    // measurement at it.
    std::map<int, Pose> fused = out.poses;
    for (const TrackingRecord& t : out.tracking)
      if (t.state == TrackingState::Rejected) fused.erase(t.frame);
    out.fill = fillSessionHoles(out.mesh, session, fused, params.fill, progress.sub(meshed, 1.0));
  }
  return out;
}

namespace {

// Camera positions of the frames that have both an estimate and ground truth.
void pairedPositions(const std::map<int, Pose>& estimated, const Session& session,
                     Eigen::Matrix3Xd& A, Eigen::Matrix3Xd& B) {
  std::vector<Eigen::Vector3d> a, b;
  for (const auto& [index, pose] : estimated) {
    auto it = session.groundTruthPoses().find(index);
    if (it == session.groundTruthPoses().end()) continue;
    a.push_back(pose.translation());
    b.push_back(it->second.translation());
  }
  A.resize(3, static_cast<Eigen::Index>(a.size()));
  B.resize(3, static_cast<Eigen::Index>(b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) {
    A.col(static_cast<Eigen::Index>(i)) = a[i];
    B.col(static_cast<Eigen::Index>(i)) = b[i];
  }
}

}  // namespace

Pose trajectoryAlignment(const std::map<int, Pose>& estimated, const Session& session) {
  Eigen::Matrix3Xd A, B;
  pairedPositions(estimated, session, A, B);
  Pose T = Pose::Identity();
  if (A.cols() < 3) return T;
  T.matrix() = Eigen::umeyama(A, B, false);
  return T;
}

double absoluteTrajectoryRmse(const std::map<int, Pose>& estimated, const Session& session,
                              bool align) {
  Eigen::Matrix3Xd A, B;
  pairedPositions(estimated, session, A, B);
  if (A.cols() < 3) return std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  if (align) T = Eigen::umeyama(A, B, false);
  double se = 0;
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const Eigen::Vector3d p = T.block<3, 3>(0, 0) * A.col(i) + T.block<3, 1>(0, 3);
    se += (p - B.col(i)).squaredNorm();
  }
  return std::sqrt(se / static_cast<double>(A.cols()));
}

namespace {

bool inside(const AxisBox& b, const Vec3f& p) {
  const Eigen::Vector3d q = p.cast<double>();
  return (q.array() >= b.min.array()).all() && (q.array() <= b.max.array()).all();
}

TriangleMesh transformed(const TriangleMesh& m, const Pose& T) {
  TriangleMesh out = m;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (Vec3f& v : out.vertices)
    v = R * v + t;
  for (Vec3f& n : out.normals)
    n = R * n;
  return out;
}

}  // namespace

TriangleMesh cutMesh(const TriangleMesh& m, const std::vector<char>& keep) {
  TriangleMesh out;
  std::vector<int> map(m.vertices.size(), -1);
  for (const Vec3i& f : m.faces) {
    if (!keep[f[0]] || !keep[f[1]] || !keep[f[2]]) continue;
    Vec3i g;
    for (int k = 0; k < 3; ++k) {
      int& idx = map[f[k]];
      if (idx < 0) {
        idx = static_cast<int>(out.vertices.size());
        out.vertices.push_back(m.vertices[f[k]]);
      }
      g[k] = idx;
    }
    out.faces.push_back(g);
  }
  return out;
}

SurfaceAccuracy surfaceAccuracy(const TriangleMesh& reconstruction, const TriangleMesh& subject_in,
                                const TriangleMesh& visible_in, const AxisBox& region,
                                double near_m, const Pose& T_truth_reconstruction,
                                double support_z_m) {
  if (reconstruction.empty()) throw InputError(std::string("reconstruction"), "the mesh is empty");
  // Distances do not change under a rigid motion: move the ground truth into
  // the reconstruction's frame, where the volume's box is axis-aligned.
  const bool move = !T_truth_reconstruction.isApprox(Pose::Identity());
  const Pose T_rec_truth = T_truth_reconstruction.inverse();
  const TriangleMesh subject = move ? transformed(subject_in, T_rec_truth) : TriangleMesh{};
  const TriangleMesh visible = move ? transformed(visible_in, T_rec_truth) : TriangleMesh{};
  const TriangleMesh& S = move ? subject : subject_in;
  const TriangleMesh& V = move ? visible : visible_in;
  // Both sides where the volume could hold a surface: 1 cm inside its faces,
  // so that the volume's own border (where the TSDF is cut) and seen
  // surface that lies outside it count on neither side.
  AxisBox inner = region;
  inner.min += Eigen::Vector3d::Constant(0.01);
  inner.max -= Eigen::Vector3d::Constant(0.01);
  // The support's cut is a height in the ground truth's world: 5 mm above
  // the table top clears its noise (about 1 mm at 1 m) and the
  // alignment's tilt over the base (under 1 mm), and takes the same slice of
  // the subject off both sides.
  const double min_truth_z = support_z_m + 0.005;
  const bool cut_support = std::isfinite(min_truth_z);
  const compare::TriangleIndex subject_index(S, "groundtruth/subject.ply");
  std::vector<char> keep(reconstruction.vertices.size(), 0);
  for (std::size_t i = 0; i < keep.size(); ++i) {
    const Eigen::Vector3d v = reconstruction.vertices[i].cast<double>();
    keep[i] = inside(inner, reconstruction.vertices[i]) &&
              (!cut_support || (T_truth_reconstruction * v).z() >= min_truth_z) &&
              subject_index.closest(v, near_m).face >= 0;
  }
  const TriangleMesh near = cutMesh(reconstruction, keep);
  std::vector<char> keep_v(V.vertices.size(), 0);
  for (std::size_t i = 0; i < keep_v.size(); ++i)
    keep_v[i] =
        inside(inner, V.vertices[i]) && (!cut_support || visible_in.vertices[i].z() >= min_truth_z);
  const TriangleMesh seen = cutMesh(V, keep_v);
  if (near.empty())
    throw InputError(std::string("reconstruction"), "nothing of it lies near the subject");
  if (seen.empty())
    throw InputError(std::string("groundtruth/visible.ply"), "nothing of it lies in the volume");
  // Mean and RMS over area-uniform samples, each direction weighted by its
  // samples; the largest distances searched exactly (hausdorff.h): the
  // largest of the samples fell short of them by up to 0.8 mm. One index a
  // side serves both.
  const compare::TriangleIndex near_index(near, "reconstruction");
  const compare::TriangleIndex seen_index(seen, "groundtruth/visible.ply");
  compare::SamplingParams sp;
  sp.method = compare::Sampling::Face;
  sp.samples = 200000;
  const double all = std::numeric_limits<double>::infinity();
  const compare::DistanceStats ab =
      compare::sampleDistances(compare::sampleSurface(near, sp).points, seen_index, all, 1).stats;
  const compare::DistanceStats ba =
      compare::sampleDistances(compare::sampleSurface(seen, sp).points, near_index, all, 1).stats;
  SurfaceAccuracy acc;
  acc.samples = ab.samples + ba.samples;
  if (acc.samples == 0) return acc;
  acc.mean_m = (ab.mean * ab.samples + ba.mean * ba.samples) / acc.samples;
  acc.rms_m =
      std::sqrt((ab.rms * ab.rms * ab.samples + ba.rms * ba.rms * ba.samples) / acc.samples);
  acc.mean_reconstruction_to_truth_m = ab.mean;
  acc.mean_truth_to_reconstruction_m = ba.mean;
  const compare::DirectedHausdorff to_truth =
      compare::directedHausdorff(near, seen, seen_index, kMaxTolerance);
  const compare::DirectedHausdorff to_reconstruction =
      compare::directedHausdorff(seen, near, near_index, kMaxTolerance);
  acc.max_reconstruction_to_truth_m = to_truth.distance;
  acc.max_truth_to_reconstruction_m = to_reconstruction.distance;
  const bool worst_ab = to_truth.distance >= to_reconstruction.distance;
  acc.max_m = worst_ab ? to_truth.distance : to_reconstruction.distance;
  acc.worst_point_m = worst_ab ? to_truth.where : to_reconstruction.where;
  return acc;
}

double groundTruthSupportZ(const Session& session) {
  const nlohmann::json& scene = session.manifest().scene;
  if (scene.is_object() && scene.contains("support_z_m") && scene["support_z_m"].is_number()) {
    const double z = scene["support_z_m"].get<double>();
    if (std::isfinite(z)) return z;
  }
  return -std::numeric_limits<double>::infinity();
}

}  // namespace headscan::fusion
