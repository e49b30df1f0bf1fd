// headscan reconstruct SESSION --out MESH: KinectFusion with the IMU and
// odometry pose over a session; writes the mesh, the estimated poses and the
// per-frame tracking status into the session, and (with ground truth) the
// trajectory and surface errors. The work is engine/fusion; this file maps
// options and prints.

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/fusion/reconstruction.h"
#include "engine/io/mesh_io.h"
#include "engine/session/session.h"

namespace headscan::cli {

namespace {

namespace fs = std::filesystem;

// Forwards progress to the console with the live frame rate in the stage
// name (refreshed once a second), and the console's cancel flag back.
class RateProgress final : public ProgressSink {
 public:
  explicit RateProgress(Console& console) : console_(console) {}
  void setRate(std::string rate) { rate_ = std::move(rate); }
  void report(double fraction, std::string_view stage) override {
    console_.report(fraction,
                    rate_.empty() ? std::string(stage) : std::string(stage) + " (" + rate_ + ")");
  }
  bool cancelled() const override { return console_.cancelled(); }

 private:
  Console& console_;
  std::string rate_;
};

class ReconstructVerb : public Verb {
 public:
  std::string name() const override { return "reconstruct"; }
  std::string summary() const override {
    return "Fuse a session's depth frames into a mesh (KinectFusion with IMU and odometry poses)";
  }
  void configure(CLI::App& command) override {
    command.add_option("SESSION", session_, "Session directory (or a TUM RGB-D sequence)")
        ->required();
    command.add_option("--out", out_, "Mesh file to write (.ply, .stl, .obj, .off)")->required();
    command.add_option("--pose-weights", weights_,
                       "The paper's loop: blend the ICP and hardware poses with these weights "
                       "after ICP (the paper: 0.8,0.2), no prior inside ICP. Default: the "
                       "hardware motion as a prior inside ICP (MAP ICP), no blend");
    command.add_flag("--no-icp-prior", no_prior_,
                     "Do not use the hardware motion as a prior inside ICP (the paper's loop)");
    command
        .add_option("--blend", blend_,
                    "absolute (blend the poses, the paper) or relative (blend the motions)")
        ->default_val("absolute");
    command.add_flag("--no-imu", no_imu_,
                     "Ignore the IMU and odometry: camera tracking by ICP alone");
    command.add_option("--voxel", voxel_, "Voxel size, metres (default 0.002)");
    command.add_option("--size", size_, "Side of the cubic volume, metres (default 0.512)");
    command.add_option("--frames", frames_, "Use only the first N frames (default: all)");
    command.add_option("--fill-holes", fill_,
                       "Close holes up to this size (metres) where the frames measured surface; "
                       "0: none (default 0.12, or what the session recorded)");
    command.add_flag("--defaults", defaults_,
                     "Start from the built-in parameters, not from those the session recorded "
                     "at its last reconstruct (the options above apply on top either way)");
    command.add_option("--poses-out", poses_out_,
                       "Folder for the estimated poses, tracking and result record (default: "
                       "the session; beside the mesh as MESH-stem_reconstruct/ when the session "
                       "is a TUM sequence or not writable)");
  }

  int run(Console& console) override {
    const Session session = Session::open(session_);
    for (const std::string& w : session.warnings())
      console.warn(w);
    fusion::ReconstructionOptions o;
    // Parameters recorded by an earlier run are the base (a session
    // reconstructs the same way again); options override; --defaults skips them.
    const SessionManifest& m = session.manifest();
    const bool recorded = !defaults_ && m.stages.is_object() && m.stages.contains("reconstruct") &&
                          m.stages["reconstruct"].contains("params");
    if (recorded) {
      o.params = fusion::FusionParams::fromJson(m.stages["reconstruct"]["params"],
                                                (session.directory() / "manifest.json").string());
      o.params.volume.origin_m.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    parseWeights(o.params);
    if (blend_ == "absolute")
      o.params.pose.mode = fusion::BlendMode::Absolute;
    else if (blend_ == "relative")
      o.params.pose.mode = fusion::BlendMode::Relative;
    else
      throw InputError(std::string("--blend"), "must be absolute or relative, not " + blend_);
    o.params.pose.use_hardware = !no_imu_;
    if (no_prior_) o.params.pose.prior_in_icp = false;
    if (voxel_ > 0) o.voxel_size_m = voxel_;
    if (size_ > 0) o.size_m = size_;
    if (voxel_ < 0 || size_ < 0 || frames_ < 0)
      throw InputError(std::string("--voxel/--size/--frames"), "must not be negative");
    o.max_frames = frames_;
    if (fill_) {
      if (!(*fill_ >= 0 && *fill_ <= 1))
        throw InputError(std::string("--fill-holes"), "must be in [0, 1] m");
      o.params.fill.max_hole_m = *fill_;
    }

    const auto start = std::chrono::steady_clock::now();
    auto last = start;
    int last_frame = 0;
    RateProgress progress(console);
    const auto on_frame = [&](int i, const fusion::FrameResult&) {
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      if (dt >= 1.0) {
        progress.setRate(fixed((i - last_frame) / dt, 1) + " frames/s");
        last = now;
        last_frame = i;
      }
    };
    const fusion::ReconstructionResult r =
        fusion::reconstructSession(session, o, Progress(&progress), on_frame);
    console.finishProgress();
    if (r.mesh.empty())
      throw InputError(session.directory(),
                       "the reconstruction is empty: no frame was fused inside the volume");
    writeMesh(out_, r.mesh);

    // A TUM sequence has no manifest to record into, and shared data may be
    // read-only: then the records go beside the mesh, never into the data.
    fs::path records = poses_out_.empty() ? session.directory() : fs::path(poses_out_);
    const bool into_session =
        poses_out_.empty() && !session.isTum() && ::access(session.directory().c_str(), W_OK) == 0;
    if (poses_out_.empty() && !into_session) {
      const fs::path mesh(out_);
      records = mesh.parent_path() / (mesh.stem().string() + "_reconstruct");
    }
    if (!into_session) {
      std::error_code ec;
      fs::create_directories(records, ec);
      if (ec) throw InputError(records.string(), "cannot create the folder: " + ec.message());
    }
    writeEstimatedPoses(records, r.poses);
    writeTrackingRecords(records, r.tracking);

    nlohmann::json result;
    result["frames"] = r.tracking.size();
    result["median_ms_per_frame"] = r.median_ms_per_frame;
    result["median_cpu_ms_per_frame"] = r.median_stage_ms.cpu_ms;
    result["median_stage_ms"] = {{"filter", r.median_stage_ms.filter_ms},
                                 {"icp", r.median_stage_ms.icp_ms},
                                 {"integrate", r.median_stage_ms.integrate_ms},
                                 {"raycast", r.median_stage_ms.raycast_ms}};
    result["params_from"] = recorded ? "session" : "defaults";
    result["tracking_lost_frames"] = r.lost_frames;
    result["rejected_frames"] = r.rejected_frames;
    result["used_hardware_pose"] = r.used_hardware;
    if (r.used_hardware) {
      const fusion::HardwareCalibration& c = r.hardware_calibration;
      result["hardware_tilt"] = {{"source", c.accel_offset_source},
                                 {"camera_up_frames", c.camera_up_samples},
                                 {"residual_deg", c.camera_up_residual_rad * 180 / M_PI}};
    }
    result["fill"] = {{"holes", r.fill.holes},
                      {"filled", r.fill.filled},
                      {"faces_added", r.fill.faces_added},
                      {"faces_measured", r.fill.faces_measured}};
    result["mesh"] = out_;
    result["vertices"] = r.mesh.vertices.size();
    result["triangles"] = r.mesh.faces.size();
    result["volume_mb"] = static_cast<double>(r.volume_bytes) / 1e6;
    result["wall_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (session.hasGroundTruth()) {
      // Simulated and robot sessions share the ground truth's world frame (the
      // hardware pose starts there); TUM's is aligned as its tools do.
      // ATE as the TUM tools define it: after the rigid alignment of the
      // trajectories (the world of a reconstruction is fixed by its first
      // pose); unaligned too where the session shares the ground truth's world.
      const double ate = fusion::absoluteTrajectoryRmse(r.poses, session, true);
      if (std::isfinite(ate)) result["ate_rmse_m"] = ate;
      const double ate_world = fusion::absoluteTrajectoryRmse(r.poses, session, false);
      if (!session.isTum() && std::isfinite(ate_world)) result["ate_unaligned_rmse_m"] = ate_world;
    }
    if (std::filesystem::is_regular_file(session.groundTruthSubjectMesh()) &&
        std::filesystem::is_regular_file(session.groundTruthVisibleMesh())) {
      const TriangleMesh subject = readMesh(session.groundTruthSubjectMesh());
      const TriangleMesh visible = readMesh(session.groundTruthVisibleMesh());
      const fusion::SurfaceAccuracy acc = fusion::surfaceAccuracy(
          r.mesh, subject, visible, fusion::volumeBox(r.params.volume), 0.02,
          fusion::trajectoryAlignment(r.poses, session), fusion::groundTruthSupportZ(session));
      // Each direction's own mean and max say whether an error is missing
      // surface (truth to reconstruction) or extra surface (the reverse).
      result["accuracy_mm"] = {
          {"mean", acc.mean_m * 1000},
          {"rms", acc.rms_m * 1000},
          {"max", acc.max_m * 1000},
          {"reconstruction_to_truth",
           {{"mean", acc.mean_reconstruction_to_truth_m * 1000},
            {"max", acc.max_reconstruction_to_truth_m * 1000}}},
          {"truth_to_reconstruction",
           {{"mean", acc.mean_truth_to_reconstruction_m * 1000},
            {"max", acc.max_truth_to_reconstruction_m * 1000}}},
          {"worst_point_m", {acc.worst_point_m.x(), acc.worst_point_m.y(), acc.worst_point_m.z()}}};
    }
    nlohmann::json record = result;
    record["params"] = r.params.toJson();
    result["records"] = (records / "estimated").string();
    if (into_session) {
      writeStageRecord(session.directory(), "reconstruct", record);
    } else {
      const fs::path file = records / "reconstruct.json";
      std::ofstream f(file);
      f << record.dump(2) << "\n";
      if (!f) throw InputError(file.string(), "cannot write the result record");
    }

    console.result(result);
    if (!console.json()) {
      if (recorded)
        console.text(
            "parameters: the session's, recorded at its last reconstruct "
            "(--defaults for the built-in ones)");
      console.text("mesh: " + out_ + " (" + std::to_string(r.mesh.faces.size()) + " triangles)");
      if (r.fill.faces_added > 0)
        console.text("holes: " + std::to_string(r.fill.filled) + " of " +
                     std::to_string(r.fill.holes) + " patched where the frames measured them (" +
                     std::to_string(r.fill.faces_measured) + " of " +
                     std::to_string(r.fill.faces_added) + " patch faces kept)");
      console.text("frames: " + std::to_string(r.tracking.size()) + ", median " +
                   fixed(r.median_ms_per_frame, 1) + " ms/frame (filter " +
                   fixed(r.median_stage_ms.filter_ms, 1) + ", icp " +
                   fixed(r.median_stage_ms.icp_ms, 1) + ", integrate " +
                   fixed(r.median_stage_ms.integrate_ms, 1) + ", raycast " +
                   fixed(r.median_stage_ms.raycast_ms, 1) + "), " +
                   fixed(r.median_stage_ms.cpu_ms, 1) + " ms of processor time");
      console.text("estimated poses and tracking: " + (records / "estimated").string() +
                   (into_session ? "" : " (the session is not written to)"));
      if (r.used_hardware) {
        const fusion::HardwareCalibration& c = r.hardware_calibration;
        console.text(c.camera_up_samples > 0
                         ? "hardware tilt: from the level support seen in " +
                               std::to_string(c.camera_up_samples) + " frames (residual " +
                               fixed(c.camera_up_residual_rad * 180 / M_PI, 3) + " degree)"
                         : "hardware tilt: flat-floor calibration (no level support seen)");
      }
      console.text("tracking lost: " + std::to_string(r.lost_frames) +
                   " frames, rejected: " + std::to_string(r.rejected_frames));
      if (result.contains("ate_rmse_m"))
        console.text("trajectory error (ATE RMSE): " +
                     fixed(result["ate_rmse_m"].get<double>() * 1000, 2) + " mm");
      if (result.contains("accuracy_mm"))
        console.text(
            "surface error vs ground truth: mean " +
            fixed(result["accuracy_mm"]["mean"].get<double>(), 2) + " mm, RMS " +
            fixed(result["accuracy_mm"]["rms"].get<double>(), 2) + " mm, max " +
            fixed(result["accuracy_mm"]["max"].get<double>(), 2) + " mm (max " +
            fixed(result["accuracy_mm"]["reconstruction_to_truth"]["max"].get<double>(), 2) +
            " mm of extra surface, " +
            fixed(result["accuracy_mm"]["truth_to_reconstruction"]["max"].get<double>(), 2) +
            " mm of missing surface)");
    }
    return 0;
  }

 private:
  void parseWeights(fusion::FusionParams& p) const {
    if (weights_.empty()) return;
    std::istringstream in(weights_);
    double a = -1, b = -1;
    char comma = 0;
    in >> a >> comma >> b;
    if (!in || comma != ',' || !(a >= 0) || !(b >= 0) || !(a + b > 0) || !std::isfinite(a) ||
        !std::isfinite(b))
      throw InputError(std::string("--pose-weights"),
                       "expected two non-negative weights like 0.8,0.2, got '" + weights_ + "'");
    p.pose.icp_weight = a;
    p.pose.hardware_weight = b;
    p.pose.prior_in_icp = false;
  }

  std::string session_;
  std::string out_;
  std::string weights_;
  std::string poses_out_;
  bool defaults_ = false;
  bool no_prior_ = false;
  std::string blend_ = "absolute";
  bool no_imu_ = false;
  double voxel_ = 0;
  double size_ = 0;
  int frames_ = 0;
  std::optional<double> fill_;
};

}  // namespace

HEADSCAN_REGISTER_VERB(ReconstructVerb);

}  // namespace headscan::cli
