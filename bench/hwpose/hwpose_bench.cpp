// bench_hwpose [--seeds N] [--frames N] [--scene table|seated|both] [--mode M ...]
//              [--zbins N] [--scale-prior S]
// bench_hwpose --session DIR --live SCALE [--live SCALE ...]: the live scan's
//              tracking (causal stream) with those anchor scales (0 = none),
//              and the offline hardware pose's for reference.
// The hardware-only pose (IMU + wheel odometry, engine/fusion/hardware_pose.h)
// against the simulator's ground truth, on exactly the samples that
// `headscan simulate --frames N --seed S` records (same robot, IMU and
// frame schedule), without rendering any depth frame: per seed, the
// trajectory error (unaligned, as `headscan reconstruct` reports it for
// simulated sessions), the orientation error, and the error of the motion
// between consecutive frames against the estimator's own sigmas.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "devices/sim/simulator.h"
#include "engine/fusion/hardware_pose.h"
#include "engine/fusion/hardware_pose_stream.h"
#include "engine/fusion/kinect_fusion.h"
#include "engine/fusion/reconstruction.h"
#include "engine/fusion/tsdf_volume.h"
#include "engine/io/mesh_io.h"
#include "engine/session/session.h"

using namespace headscan;

namespace {

struct Figures {
  double ate_mm = 0, max_mm = 0, rot_deg = 0, rel_t_mm = 0, rel_r_deg = 0, nees_t = 0, nees_r = 0;
  double abs_zt = 0, abs_zr = 0;  // RMS of the absolute error / sigmaAt
};

bool g_dump = false;
int g_zbins = 0;

// RMS of error / sigma per component group over bins of the frames: where
// in the loop the error model is too confident or too loose.
struct ZBins {
  // abs: tilt (world x, y), heading (world z), horizontal position, up; the
  // same four for the motion between consecutive frames.
  std::vector<std::array<double, 8>> sum;
  std::vector<std::array<int, 8>> n;
  explicit ZBins(int bins)
      : sum(std::size_t(bins), std::array<double, 8>{}),
        n(std::size_t(bins), std::array<int, 8>{}) {}
  void add(int bin, int k, double z2, int count = 1) {
    sum[bin][k] += z2;
    n[bin][k] += count;
  }
  void print(const char* mode, int seed) const {
    for (std::size_t b = 0; b < sum.size(); ++b) {
      std::printf("| %s | %d | %zu/%zu |", mode, seed, b + 1, sum.size());
      for (int k = 0; k < 8; ++k)
        std::printf(" %.2f |", n[b][k] ? std::sqrt(sum[b][k] / n[b][k]) : 0.0);
      std::printf("\n");
    }
  }
};
double g_tau = -1, g_kp_mag = -1, g_scale_prior = -1;

Figures evaluate(const sim::ScanSimulation& sim, const fusion::HardwarePoseOptions& o,
                 ZBins* zb = nullptr) {
  const SessionManifest m = sim.manifest();
  const auto binOf = [&](int i) { return std::min(g_zbins - 1, i * g_zbins / sim.frameCount()); };
  const fusion::HardwarePoseEstimator hw(m, sim.imu().samples, sim.trajectory().odometry(), o);
  if (g_dump) {
    const auto& c = hw.calibration();
    std::printf("# scale %.5f accel_bias %.4f %.4f %.4f turns %.3f hard_iron %s %.2f %.2f %.2f\n",
                c.odometry_scale, c.accel_bias_mps2.x(), c.accel_bias_mps2.y(),
                c.accel_bias_mps2.z(), c.turns, c.hard_iron_source.c_str(), c.hard_iron_ut.x(),
                c.hard_iron_ut.y(), c.hard_iron_ut.z());
    // Truth: the offset is the mean of accel - R^T g over the run; the
    // floor's mean tilt in the camera frame against the mount's up.
    Eigen::Vector3d res = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::Zero();
    const auto& imu = sim.imu().samples;
    for (const auto& smp : imu) {
      const Eigen::Matrix3d R = sim.cameraPose(smp.t).linear();
      res += smp.accel - R.transpose() * Eigen::Vector3d(0, 0, 9.80665);
      up += R.transpose() * Eigen::Vector3d::UnitZ();
    }
    res /= imu.size();
    up /= imu.size();
    const Eigen::Vector3d up0 = sim.mount().linear().transpose() * Eigen::Vector3d::UnitZ();
    std::printf("# true accel bias %.4f %.4f %.4f; mean floor tilt in camera %.4f deg\n", res.x(),
                res.y(), res.z(), std::acos(std::min(1.0, up.normalized().dot(up0))) * 180 / M_PI);
  }
  Figures f;
  int n = 0, nr = 0;
  for (int i = 0; i < sim.frameCount(); ++i) {
    const double t = sim.frameTime(i);
    const auto p = hw.poseAt(t);
    if (!p) continue;
    const Pose g = sim.cameraPose(t);
    const double e = translationDistanceBetween(*p, g);
    f.ate_mm += e * e;
    f.max_mm = std::max(f.max_mm, e);
    const double r = rotationAngleBetween(*p, g);
    if (const auto sg = hw.sigmaAt(t)) {
      const Eigen::AngleAxisd ea(g.linear() * p->linear().transpose());
      f.abs_zt +=
          (p->translation() - g.translation()).cwiseQuotient(sg->translation_m).squaredNorm() / 3;
      f.abs_zr += (ea.angle() * ea.axis()).cwiseQuotient(sg->rotation_rad).squaredNorm() / 3;
      if (zb) {
        const Eigen::Vector3d zr = (ea.angle() * ea.axis()).cwiseQuotient(sg->rotation_rad);
        const Eigen::Vector3d zt =
            (p->translation() - g.translation()).cwiseQuotient(sg->translation_m);
        zb->add(binOf(i), 0, zr.head<2>().squaredNorm(), 2);
        zb->add(binOf(i), 1, zr.z() * zr.z());
        zb->add(binOf(i), 2, zt.head<2>().squaredNorm(), 2);
        zb->add(binOf(i), 3, zt.z() * zt.z());
      }
    }
    if (g_dump && i % 10 == 0) {
      const Eigen::Matrix3d Rb = g.linear() * sim.mount().linear().transpose();
      const Eigen::Vector3d d = Rb.transpose() * (p->translation() - g.translation());
      const Eigen::AngleAxisd ea(p->linear() * g.linear().transpose());
      const Eigen::Vector3d er = ea.angle() * ea.axis() * 180 / M_PI;
      const Eigen::Vector3d ue = p->linear().transpose() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d ut = g.linear().transpose() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d du = (ue - ut) * 180 / M_PI;
      std::printf("# up-camera err %.3f %.3f %.3f deg\n", du.x(), du.y(), du.z());
      std::printf("# t %.2f err along %.2f left %.2f up %.2f mm rot world %.3f %.3f %.3f deg\n", t,
                  1000 * d.x(), 1000 * d.y(), 1000 * d.z(), er.x(), er.y(), er.z());
    }
    f.rot_deg += r * r;
    ++n;
    if (i == 0) continue;
    const double t0 = sim.frameTime(i - 1);
    const auto mo = hw.motionBetween(t0, t);
    if (!mo) continue;
    const Pose gd = sim.cameraPose(t0).inverse() * g;
    // Error of the motion, in world axes at the first camera (as the sigmas).
    const Eigen::Matrix3d R0 = sim.cameraPose(t0).linear();
    const Eigen::Vector3d et = R0 * (mo->delta.translation() - gd.translation());
    const Eigen::AngleAxisd ea(gd.linear().transpose() * mo->delta.linear());
    const Eigen::Vector3d er = R0 * (ea.angle() * ea.axis());
    f.rel_t_mm += et.squaredNorm();
    f.rel_r_deg += er.squaredNorm();
    f.nees_t += et.cwiseQuotient(mo->sigma.translation_m).squaredNorm() / 3;
    f.nees_r += er.cwiseQuotient(mo->sigma.rotation_rad).squaredNorm() / 3;
    if (zb) {
      const Eigen::Vector3d zr = er.cwiseQuotient(mo->sigma.rotation_rad);
      const Eigen::Vector3d zt = et.cwiseQuotient(mo->sigma.translation_m);
      zb->add(binOf(i), 4, zr.head<2>().squaredNorm(), 2);
      zb->add(binOf(i), 5, zr.z() * zr.z());
      zb->add(binOf(i), 6, zt.head<2>().squaredNorm(), 2);
      zb->add(binOf(i), 7, zt.z() * zt.z());
    }
    ++nr;
  }
  f.ate_mm = 1000 * std::sqrt(f.ate_mm / std::max(1, n));
  f.max_mm *= 1000;
  f.rot_deg = std::sqrt(f.rot_deg / std::max(1, n)) * 180 / M_PI;
  f.abs_zt = std::sqrt(f.abs_zt / std::max(1, n));
  f.abs_zr = std::sqrt(f.abs_zr / std::max(1, n));
  f.rel_t_mm = 1000 * std::sqrt(f.rel_t_mm / std::max(1, nr));
  f.rel_r_deg = std::sqrt(f.rel_r_deg / std::max(1, nr)) * 180 / M_PI;
  f.nees_t = std::sqrt(f.nees_t / std::max(1, nr));
  f.nees_r = std::sqrt(f.nees_r / std::max(1, nr));
  return f;
}

// The fusion loop over a recorded session with the hardware pose of `mode`,
// the paper's absolute 0.8 / 0.2 blend (or `weights`): ATE against the
// session's ground truth, frames lost.
void blendedRun(const std::string& dir, const std::vector<std::string>& modes, double icp_w,
                int max_frames) {
  const Session session = Session::open(dir);
  std::printf(
      "\nsession %s, KinectFusion with the %.1f/%.1f absolute blend (FusionParams "
      "defaults otherwise)\n\n",
      dir.c_str(), icp_w, 1 - icp_w);
  std::printf("| hardware pose | frames | lost | ATE mm (fused) | ATE mm (hardware only) |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const auto& mode : modes) {
    fusion::HardwarePoseOptions o;
    o.mode = fusion::hardwarePoseModeFromString(mode);
    if (g_tau >= 0) o.heading_odometry_tau_s = g_tau;
    const fusion::HardwarePoseEstimator hw(session.manifest(), session.imu(), session.odometry(),
                                           o);
    fusion::FusionParams params;
    params.pose.icp_weight = icp_w;
    params.pose.hardware_weight = 1 - icp_w;
    params.pose.mode = fusion::BlendMode::Absolute;
    const Pose first = hw.poseAt(session.frame(0).t).value_or(Pose::Identity());
    params = fusion::placeVolume(session, params, first);
    fusion::KinectFusion kf(params, session.manifest().intrinsics);
    kf.setInitialPose(first);
    std::map<int, Pose> fused, hw_only;
    int lost = 0;
    const int n =
        max_frames > 0 ? std::min(max_frames, session.frameCount()) : session.frameCount();
    for (int i = 0; i < n; ++i) {
      const auto& rec = session.frame(i);
      const auto p = hw.poseAt(rec.t);
      const fusion::FrameResult r = kf.processFrame(session.loadDepth(i), p, rec.index);
      fused[rec.index] = r.pose;
      if (p) hw_only[rec.index] = *p;
      lost += r.record.state == TrackingState::Lost;
    }
    std::printf("| %s | %d | %d | %.2f | %.2f |\n", mode.c_str(), n, lost,
                1000 * fusion::absoluteTrajectoryRmse(fused, session, false),
                1000 * fusion::absoluteTrajectoryRmse(hw_only, session, false));
    std::fflush(stdout);
  }
}

// The live scan's loop over a recorded session: each frame's IMU and
// encoder samples fed to a HardwarePoseStream as they arrive, then
// processFrame with the stream's pose, motion sigma and absolute sigma (as
// the studio's live-scan wizard does), FusionParams defaults but the
// anchor's scale; the same with the offline estimator (what `reconstruct`
// does) for reference. ATE after alignment and the surface against the
// session's ground truth, as `reconstruct --json` reports them.
void liveRun(const std::string& dir, const std::vector<double>& scales, int max_frames) {
  const Session session = Session::open(dir);
  const SessionManifest& m = session.manifest();
  const int n = max_frames > 0 ? std::min(max_frames, session.frameCount()) : session.frameCount();
  std::printf("\nsession %s, %d frames: tracking with the causal (live) hardware pose\n\n",
              dir.c_str(), n);
  std::printf(
      "| hardware pose | anchor scale | lost | ATE mm | surface mean / RMS / max mm | CPU ms/frame "
      "|\n|---|---|---|---|---|---|\n");
  const TriangleMesh subject = readMesh(session.groundTruthSubjectMesh());
  const TriangleMesh visible = readMesh(session.groundTruthVisibleMesh());
  const std::vector<ImuSample>& imu = session.imu();
  const std::vector<OdometrySample>& odo = session.odometry();
  struct Row {
    bool live;
    double scale;
  };
  std::vector<Row> rows;
  for (double s : scales)
    rows.push_back({true, s});
  rows.push_back({false, fusion::PoseFusionParams{}.absolute_prior_scale});
  for (const Row& row : rows) {
    fusion::HardwarePoseOptions o;
    o.mode = row.live ? fusion::HardwarePoseMode::Causal : fusion::HardwarePoseMode::Offline;
    const fusion::HardwarePoseEstimator offline(m, imu, odo, o);
    fusion::HardwarePoseStream stream(m, o);
    fusion::FusionParams params;
    params.pose.absolute_prior_scale = row.scale;
    std::size_t imu_in = 0, odo_in = 0;
    // The board's samples up to a frame's time (its IMU clock).
    const auto feed = [&](double t_frame) {
      const double t_board = t_frame - m.clock_offset_s;
      for (; imu_in < imu.size() && imu[imu_in].t <= t_board; ++imu_in)
        stream.addImu(imu[imu_in]);
      for (; odo_in < odo.size() && odo[odo_in].t <= t_board; ++odo_in)
        stream.addOdometry(odo[odo_in]);
    };
    // The first pose: the hardware's at the first frame, as `reconstruct`.
    const double t0 = session.frame(0).t;
    feed(t0);
    const fusion::RobotRig rig = fusion::RobotRig::fromJson(m.robot, dir + " manifest robot");
    const Pose first = (row.live ? stream.poseAt(t0) : offline.poseAt(t0))
                           .value_or(fusion::cameraPoseOfBase(rig, rig.startPose()));
    params = fusion::placeVolume(session, params, first);
    fusion::KinectFusion kf(params, m.intrinsics);
    kf.setInitialPose(first);
    std::map<int, Pose> poses;
    int lost = 0;
    double cpu = 0;
    std::optional<double> prev_t;
    for (int i = 0; i < n; ++i) {
      const FrameRecord& rec = session.frame(i);
      feed(rec.t);
      fusion::HardwarePoseStream::FrameHardware hw;
      if (row.live) {
        hw = stream.frameAt(rec.t, prev_t);
      } else {
        hw.pose = offline.poseAt(rec.t);
        hw.sigma = offline.sigmaAt(rec.t);
        if (prev_t)
          if (auto mo = offline.motionBetween(*prev_t, rec.t)) hw.motion_sigma = mo->sigma;
      }
      const fusion::FrameResult r =
          kf.processFrame(session.loadDepth(i), hw.pose, rec.index, hw.motion_sigma, hw.sigma);
      prev_t = rec.t;
      poses[rec.index] = r.pose;
      lost += r.record.state == TrackingState::Lost;
      cpu += r.timings.cpu_ms;
    }
    const TriangleMesh mesh = fusion::extractMesh(kf.volume());
    const fusion::SurfaceAccuracy acc = fusion::surfaceAccuracy(
        mesh, subject, visible, fusion::volumeBox(params.volume), 0.02,
        fusion::trajectoryAlignment(poses, session), fusion::groundTruthSupportZ(session));
    std::printf("| %s | %.2f | %d | %.2f | %.2f / %.2f / %.2f | %.1f |\n",
                row.live ? "causal (live stream)" : "offline (reconstruct)", row.scale, lost,
                1000 * fusion::absoluteTrajectoryRmse(poses, session, true), acc.mean_m * 1000,
                acc.rms_m * 1000, acc.max_m * 1000, cpu / std::max(1, n));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5, frames = 300;
  std::vector<sim::SceneKind> scenes{sim::SceneKind::Table, sim::SceneKind::Seated};
  std::vector<std::string> modes{"legacy", "causal", "offline"};
  bool modes_given = false;
  std::string session_dir;
  double icp_weight = 0.8;
  std::vector<double> live_scales;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) {
      seeds = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--frames" && i + 1 < argc) {
      frames = std::max(2, std::atoi(argv[++i]));
    } else if (a == "--scene" && i + 1 < argc) {
      const std::string s = argv[++i];
      if (s != "both") scenes = {sim::sceneKindFromString(s)};
    } else if (a == "--tau" && i + 1 < argc) {
      g_tau = std::atof(argv[++i]);
    } else if (a == "--scale-prior" && i + 1 < argc) {
      g_scale_prior = std::atof(argv[++i]);
    } else if (a == "--kp-mag" && i + 1 < argc) {
      g_kp_mag = std::atof(argv[++i]);
    } else if (a == "--session" && i + 1 < argc) {
      session_dir = argv[++i];
    } else if (a == "--live" && i + 1 < argc) {
      live_scales.push_back(std::atof(argv[++i]));
    } else if (a == "--icp-weight" && i + 1 < argc) {
      icp_weight = std::atof(argv[++i]);
    } else if (a == "--zbins" && i + 1 < argc) {
      g_zbins = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--dump") {
      g_dump = true;
    } else if (a == "--mode" && i + 1 < argc) {
      if (!modes_given) modes.clear();
      modes_given = true;
      modes.push_back(argv[++i]);
    } else {
      std::fprintf(
          stderr,
          "usage: bench_hwpose [--seeds N] [--frames N] [--scene table|seated|both] "
          "[--mode legacy|causal|offline]... [--session DIR [--icp-weight W | --live SCALE...]] "
          "[--tau S] "
          "[--scale-prior S] [--zbins N] [--dump]\n");
      return 2;
    }
  }
  if (!session_dir.empty() && !live_scales.empty()) {
    liveRun(session_dir, live_scales, frames == 300 ? 0 : frames);
    return 0;
  }
  if (!session_dir.empty()) {
    blendedRun(session_dir, modes, icp_weight, frames == 300 ? 0 : frames);
    return 0;
  }
  std::printf(
      "hardware-only pose vs ground truth, %d frames a session (headscan simulate "
      "--frames %d --seed S)\n",
      frames, frames);
  std::printf(
      "ATE: unaligned RMSE of camera positions; rot: RMS orientation error; rel: RMS "
      "error of the motion between consecutive frames; z: RMS of that error / the "
      "estimator's sigma (1 = calibrated)\n\n");
  std::printf(
      "| scene | seed | mode | ATE mm | max mm | rot deg | rel mm | rel deg | z t | z r | abs z t "
      "| abs z r |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto scene : scenes) {
    for (const auto& mode : modes) {
      fusion::HardwarePoseOptions o;
      o.mode = fusion::hardwarePoseModeFromString(mode);
      if (g_tau >= 0) o.heading_odometry_tau_s = g_tau;
      if (g_kp_mag >= 0) o.filter.kp_mag = g_kp_mag;
      if (g_scale_prior > 0) o.odometry_scale_prior = g_scale_prior;
      std::vector<double> ates;
      std::vector<std::pair<int, ZBins>> zbins;
      for (int s = 1; s <= seeds; ++s) {
        sim::SimulationOptions so;
        so.scene = scene;
        so.frames = frames;
        so.seed = static_cast<std::uint64_t>(s);
        so.noise = sim::KinectNoiseParams{};
        const sim::SubjectChoice subject = sim::loadSubject(so);
        const sim::ScanSimulation run(so, subject.mesh, subject.head_height_m, subject.source);
        ZBins zb(std::max(1, g_zbins));
        const Figures f = evaluate(run, o, g_zbins > 0 ? &zb : nullptr);
        if (g_zbins > 0) zbins.push_back({s, zb});
        ates.push_back(f.ate_mm);
        std::printf(
            "| %s | %d | %s | %.2f | %.2f | %.3f | %.3f | %.4f | %.2f | %.2f | %.2f | %.2f |\n",
            sim::toString(scene).c_str(), s, mode.c_str(), f.ate_mm, f.max_mm, f.rot_deg,
            f.rel_t_mm, f.rel_r_deg, f.nees_t, f.nees_r, f.abs_zt, f.abs_zr);
        std::fflush(stdout);
      }
      double mean = 0;
      for (double a : ates)
        mean += a;
      std::printf("| %s | mean | %s | %.2f | | | | | | | | |\n", sim::toString(scene).c_str(),
                  mode.c_str(), mean / ates.size());
      if (!zbins.empty()) {
        std::printf(
            "\nz (RMS of error / sigma) by part of the loop, %s: absolute tilt, heading, "
            "horizontal position, up; motion between frames the same\n\n",
            mode.c_str());
        std::printf(
            "| mode | seed | part | abs tilt | abs heading | abs horiz | abs up | rel tilt | rel "
            "yaw | rel horiz | rel up |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (const auto& [seed, zb] : zbins)
          zb.print(mode.c_str(), seed);
        std::printf("\n");
      }
    }
  }
  return 0;
}
