#pragma once
// The scan simulator: a scene, the robot circling it, the Kinect v2 on its
// tripod and the composite sensor on the camera, recorded as a session in
// the format a live scan writes (engine/session), plus ground truth.
//
// Timing (docs/simulator.md): the run lasts one loop of the robot plus
// `overlap_deg`, the loop period following from the wheel speeds and
// geometry (127 s for the defaults, slip included). The camera runs at
// 30 Hz for the whole run; `frames` = N keeps N of those 30 Hz frames evenly
// spread over the run (their timestamps stay on the camera's 30 Hz clock),
// while the IMU (100 Hz) and encoders (50 Hz) record the whole run, so the
// samples between two kept frames are exactly those a real scan would have.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "devices/depth_source.h"
#include "devices/sim/depth_renderer.h"
#include "devices/sim/hair.h"
#include "devices/sim/imu_sim.h"
#include "devices/sim/kinect_noise.h"
#include "devices/sim/robot_sim.h"
#include "devices/sim/scene.h"
#include "engine/core/progress.h"

namespace headscan::sim {

struct SimulationOptions {
  SceneKind scene = SceneKind::Table;
  std::optional<std::filesystem::path> subject_file;  // default: the procedural bust
  /// Procedural bust: chin-to-crown height. A file: the mesh's full height.
  std::optional<double> subject_height_m;
  /// Procedural bust only: false gives the head and neck alone (a head
  /// model on a stand, as the paper's table case), the base cut through the neck.
  bool bust_shoulders = true;
  /// A file only: true when it is +Z up with its front towards +y
  /// (`--subject-up z`, e.g. mannequin.ply); false: +Y up, front +z.
  bool subject_z_up = false;
  int frames = 0;  // 0: every 30 Hz frame of the run; N: N of them, evenly spread
  std::uint64_t seed = 1;
  KinectNoiseParams noise = KinectNoiseParams::kinect2();
  HairParams hair;  // off by default (hair.h): the drift case of the ablation
  RobotParams robot;
  ImuParams imu;
  CameraIntrinsics intrinsics = CameraIntrinsics::kinectV2();
  double frame_rate_hz = 30.0;
  double overlap_deg = 15.0;              // driven past the full circle
  std::optional<double> sensor_height_m;  // default: the scene's (a little above the head centre)
  std::optional<double> duration_s;       // default: one loop plus the overlap

  /// @throws InputError naming the option that is out of range.
  void validate() const;
};

/// A prepared run: scene, robot trajectory, frame schedule and renderer.
class ScanSimulation {
 public:
  /// Builds the run round a subject already upright in the subject frame
  /// (z up, base at z = 0, axis on x = y = 0). @throws InputError.
  ScanSimulation(const SimulationOptions& options, TriangleMesh subject, double head_height_m,
                 std::string subject_source);
  ~ScanSimulation();

  const SimulationOptions& options() const { return options_; }
  const Scene& scene() const { return scene_; }
  const RobotTrajectory& trajectory() const { return trajectory_; }
  const ImuRun& imu() const { return imu_; }
  const DepthRenderer& renderer() const { return *renderer_; }
  const Pose& mount() const { return mount_; }
  const std::string& subjectSource() const { return subjectSource_; }
  double duration() const { return duration_; }
  /// Nominal loop period (s) from wheel speeds, geometry and mean slip.
  double loopPeriod() const { return loopPeriod_; }
  /// The hair cap applyHair made (radius 0 when options().hair is off).
  const HairCap& hairCap() const { return hairCap_; }

  int frameCount() const { return static_cast<int>(frameTimes_.size()); }
  /// The 30 Hz camera tick of kept frame i, and its time (tick / frame rate).
  std::int64_t frameTick(int i) const { return frameTicks_.at(i); }
  double frameTime(int i) const { return frameTimes_.at(i); }
  /// True T_world_camera at time t.
  Pose cameraPose(double t) const;

  /// Renders kept frame i (seeded by the camera tick, so a frame's noise
  /// does not depend on how many frames are kept).
  void renderFrame(int i, RenderBuffers& buffers) const;

  /// The manifest of the session this run records (robot, sensor, scene).
  SessionManifest manifest() const;

 private:
  SimulationOptions options_;
  Scene scene_;
  RobotTrajectory trajectory_;
  ImuRun imu_;
  Pose mount_;
  std::unique_ptr<DepthRenderer> renderer_;
  std::vector<std::int64_t> frameTicks_;
  std::vector<double> frameTimes_;
  double duration_ = 0;
  double loopPeriod_ = 0;
  HairCap hairCap_;
  std::string subjectSource_;
};

/// The simulator as a depth camera: frames in order, with ground truth.
class SimulatedKinect final : public DepthSource {
 public:
  explicit SimulatedKinect(const ScanSimulation& sim) : sim_(sim) {}
  CameraIntrinsics intrinsics() const override { return sim_.options().intrinsics; }
  std::string serial() const override;
  double frameRate() const override { return sim_.options().frame_rate_hz; }
  double unitsPerMetre() const override { return 1000.0; }
  std::optional<int> frameCount() const override { return sim_.frameCount(); }
  std::optional<DepthFrame> next() override;
  /// The buffers of the last frame next() rendered (hit parts and faces).
  const RenderBuffers& lastBuffers() const { return buffers_; }

 private:
  const ScanSimulation& sim_;
  RenderBuffers buffers_;
  int next_ = 0;
};

struct SimulationSummary {
  std::filesystem::path session;
  int frames = 0;
  std::size_t imu_samples = 0;
  std::size_t odometry_samples = 0;
  double duration_s = 0;
  double loop_period_s = 0;
  std::size_t subject_triangles = 0;
  std::size_t visible_triangles = 0;
  std::size_t scene_triangles = 0;
};

/// Records the run as a session in `dir` (which must not exist or be
/// empty): frames, IMU, odometry, ground-truth poses, groundtruth/subject.ply
/// and groundtruth/visible.ply (the subject's faces that a kept frame
/// measured cleanly: markCleanlySeenFaces). @throws InputError, Cancelled.
SimulationSummary writeSimulatedSession(const ScanSimulation& sim, const std::filesystem::path& dir,
                                        const Progress& progress = Progress());

/// The faces f of `subject` with keep[f] != 0 (faces beyond keep's size are
/// left out), with their vertices (and normals) renumbered: how visible.ply
/// is made from the faces seen.
TriangleMesh keptFaces(const TriangleMesh& subject, const std::vector<std::uint8_t>& keep);

/// The subject for `options`: the procedural bust, or the mesh file made
/// upright and scaled. Returns the mesh, its head height (for aiming) and a
/// description of where it came from. @throws InputError for a bad file.
struct SubjectChoice {
  TriangleMesh mesh;
  double head_height_m = 0.23;
  std::string source;
};
SubjectChoice loadSubject(const SimulationOptions& options, const Progress& progress = Progress());

/// loadSubject + ScanSimulation + writeSimulatedSession.
SimulationSummary simulateSession(const SimulationOptions& options,
                                  const std::filesystem::path& dir,
                                  const Progress& progress = Progress());

}  // namespace headscan::sim
