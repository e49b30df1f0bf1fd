#include "devices/sim/simulator.h"

#include <cmath>
#include <functional>
#include <future>
#include <sstream>

#include "devices/sim/random.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/session/session.h"

namespace headscan::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

nlohmann::json poseJson(const Pose& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}
}  // namespace

void SimulationOptions::validate() const {
  if (frames < 0 || frames > 200000)
    throw InputError(
        std::string("--frames"),
        "must be 0 (all) or a positive count up to 200000, got " + std::to_string(frames));
  if (frames == 1)
    throw InputError(std::string("--frames"), "needs at least 2 frames to spread over the loop");
  if (subject_height_m &&
      (!std::isfinite(*subject_height_m) || *subject_height_m <= 0.05 || *subject_height_m > 3.0))
    throw InputError(std::string("--subject-height"), "must be in (0.05, 3] m");
  if (!(frame_rate_hz > 0) || frame_rate_hz > 1000)
    throw InputError(std::string("frame_rate_hz"), "must be in (0, 1000]");
  if (!(overlap_deg >= 0) || overlap_deg > 360)
    throw InputError(std::string("overlap_deg"), "must be in [0, 360]");
  if (sensor_height_m && (!(*sensor_height_m > 0.1) || *sensor_height_m > 3.0))
    throw InputError(std::string("sensor_height_m"), "must be in (0.1, 3] m");
  if (duration_s && (!(*duration_s > 0) || *duration_s > 3600))
    throw InputError(std::string("duration_s"), "must be in (0, 3600] s");
  if (const std::string why = intrinsics.validate(); !why.empty())
    throw InputError(std::string("intrinsics"), why);
  if (const std::string why = robot.validate(); !why.empty())
    throw InputError(std::string("robot"), why);
  if (const std::string why = imu.validate(); !why.empty())
    throw InputError(std::string("imu"), why);
  if (hair.enabled) hair.validate();
}

ScanSimulation::ScanSimulation(const SimulationOptions& options, TriangleMesh subject,
                               double head_height_m, std::string subject_source)
    : options_(options), subjectSource_(std::move(subject_source)) {
  options_.validate();
  scene_ = buildScene(options_.scene, std::move(subject), head_height_m);
  if (options_.hair.enabled) {
    // After buildScene, so the camera aims where it would without hair.
    hairCap_ = applyHair(scene_, options_.hair, head_height_m);
    options_.noise.min_relative_amplitude = options_.hair.min_relative_amplitude;
  }
  if (options_.sensor_height_m) scene_.sensor_height_m = *options_.sensor_height_m;
  // The slip shortens every wheel's floor travel alike, so the circle keeps
  // its radius and the loop takes 1 / (1 - slip) longer.
  const RobotParams& rp = options_.robot;
  loopPeriod_ = headscan::loopPeriod(rp.wheels, rp.left_rpm, rp.right_rpm) / (1.0 - rp.slip_mean);
  duration_ = options_.duration_s ? *options_.duration_s
                                  : loopPeriod_ * (1.0 + options_.overlap_deg / 360.0);
  trajectory_ = simulateRobot(rp, duration_, options_.seed);
  mount_ = cameraMount(rp, scene_.sensor_height_m, scene_.look_target);
  imu_ = simulateImu(options_.imu, trajectory_, mount_, options_.seed);

  const auto ticks = static_cast<std::int64_t>(std::floor(duration_ * options_.frame_rate_hz));
  const std::int64_t total = ticks + 1;  // ticks 0 .. ticks
  const std::int64_t keep =
      options_.frames == 0 ? total : std::min<std::int64_t>(options_.frames, total);
  for (std::int64_t i = 0; i < keep; ++i) {
    const std::int64_t tick =
        keep == 1
            ? 0
            : static_cast<std::int64_t>(std::llround(static_cast<double>(i) * ticks / (keep - 1)));
    frameTicks_.push_back(tick);
    frameTimes_.push_back(static_cast<double>(tick) / options_.frame_rate_hz);
  }
  renderer_ = std::make_unique<DepthRenderer>(scene_, options_.intrinsics, options_.noise);
}

ScanSimulation::~ScanSimulation() = default;

Pose ScanSimulation::cameraPose(double t) const {
  return trajectory_.basePose(t) * mount_;
}

void ScanSimulation::renderFrame(int i, RenderBuffers& buffers) const {
  renderer_->render(cameraPose(frameTime(i)), options_.seed,
                    static_cast<std::uint64_t>(frameTick(i)), buffers);
}

SessionManifest ScanSimulation::manifest() const {
  SessionManifest m;
  m.device = "sim-kinect2";
  m.serial = "sim-" + toString(options_.scene) + "-seed" + std::to_string(options_.seed);
  m.intrinsics = options_.intrinsics;
  m.depth_units_per_metre = 1000.0;
  m.frame_rate_hz = options_.frame_rate_hz;
  m.clock_offset_s = 0.0;
  m.robot = options_.robot.toJson();
  m.robot["sensor_height_m"] = scene_.sensor_height_m;
  m.robot["T_base_camera"] = poseJson(mount_);
  m.sensor = {{"depth", options_.noise.toJson()},
              {"imu", options_.imu.toJson()},
              {"odometry",
               {{"rate_hz", options_.robot.control_rate_hz},
                {"ticks", "cumulative encoder pulses of each wheel"}}}};
  m.sensor["depth"]["camera"] = "Kinect v2 (simulated, Embree ray casting)";
  m.scene = scene_.describe();
  m.scene["subject_source"] = subjectSource_;
  if (options_.subject_z_up) m.scene["subject_up"] = "z";
  if (options_.hair.enabled) {
    nlohmann::json h = options_.hair.toJson();
    const Eigen::Vector3d& c = hairCap_.centre_m;
    h["cap_centre_m"] = {c.x(), c.y(), c.z()};
    h["cap_radius_m"] = hairCap_.radius_m;
    h["hair_faces"] = hairCap_.hair_faces;
    m.scene["hair"] = h;
    m.sensor["depth"]["min_relative_amplitude"] = options_.noise.min_relative_amplitude;
  }
  m.scene["seed"] = options_.seed;
  m.scene["duration_s"] = duration_;
  m.scene["loop_period_s"] = loopPeriod_;
  m.scene["overlap_deg"] = options_.overlap_deg;
  m.scene["camera_ticks"] =
      static_cast<std::int64_t>(std::floor(duration_ * options_.frame_rate_hz)) + 1;
  m.scene["frames_kept"] = frameCount();
  m.scene["timing"] =
      "frame i has timestamp tick_i / frame_rate_hz on the camera's 30 Hz clock; kept frames are "
      "evenly spread over the run; IMU and odometry cover the whole run on the same session clock";
  return m;
}

std::string SimulatedKinect::serial() const {
  return "sim-" + toString(sim_.options().scene) + "-seed" + std::to_string(sim_.options().seed);
}

std::optional<DepthFrame> SimulatedKinect::next() {
  if (next_ >= sim_.frameCount()) return std::nullopt;
  DepthFrame f;
  f.index = next_;
  f.t = sim_.frameTime(next_);
  f.ground_truth = sim_.cameraPose(f.t);
  sim_.renderFrame(next_, buffers_);
  sim_.renderer().toDepthImage(buffers_, f.depth);
  ++next_;
  return f;
}

TriangleMesh keptFaces(const TriangleMesh& subject, const std::vector<std::uint8_t>& keep) {
  TriangleMesh out;
  std::vector<int> remap(subject.vertices.size(), -1);
  for (std::size_t f = 0; f < subject.faces.size() && f < keep.size(); ++f) {
    if (!keep[f]) continue;
    Vec3i face;
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(subject.faces[f][k]);
      int& r = remap[v];
      if (r < 0) {
        r = static_cast<int>(out.vertices.size());
        out.vertices.push_back(subject.vertices[v]);
        if (subject.hasNormals()) out.normals.push_back(subject.normals[v]);
      }
      face[k] = r;
    }
    out.faces.push_back(face);
  }
  return out;
}

SimulationSummary writeSimulatedSession(const ScanSimulation& sim, const std::filesystem::path& dir,
                                        const Progress& progress) {
  SessionWriter writer(dir, sim.manifest());
  const auto& imu = sim.imu().samples;
  const auto& odo = sim.trajectory().odometry();
  std::size_t nextImu = 0, nextOdo = 0;
  const TriangleMesh& subject = sim.scene().subject();
  std::vector<std::uint8_t> seen(subject.faces.size(), 0);
  const int n = sim.frameCount();
  // Two slots: frame i+1 is rendered (on the TBB threads) while frame i is
  // encoded and made durable here, so the disk and the ray caster overlap.
  struct Slot {
    RenderBuffers buffers;
    DepthImage depth;
  };
  Slot slots[2];
  auto render = [&sim](int i, Slot& slot) {
    sim.renderFrame(i, slot.buffers);
    sim.renderer().toDepthImage(slot.buffers, slot.depth);
  };
  std::future<void> pending;
  if (n > 0) pending = std::async(std::launch::async, render, 0, std::ref(slots[0]));
  for (int i = 0; i < n; ++i) {
    pending.get();  // rethrows a render failure
    Slot& slot = slots[i % 2];
    if (i + 1 < n)
      pending = std::async(std::launch::async, render, i + 1, std::ref(slots[(i + 1) % 2]));
    try {
      progress.checkCancelled();
      const double t = sim.frameTime(i);
      // Samples up to the frame's time first, as a live recorder interleaves them.
      while (nextImu < imu.size() && imu[nextImu].t <= t)
        writer.addImu(imu[nextImu++]);
      while (nextOdo < odo.size() && odo[nextOdo].t <= t)
        writer.addOdometry(odo[nextOdo++]);
      const int index = writer.addFrame(t, slot.depth);
      writer.addGroundTruthPose(index, sim.cameraPose(t));
      const RenderBuffers& b = slot.buffers;
      markCleanlySeenFaces(b, 0, seen);
      progress.report(static_cast<double>(i + 1) / n, "simulate");
    } catch (...) {
      // Never leave the renderer writing into a slot that is going away.
      if (pending.valid()) pending.wait();
      throw;
    }
  }
  while (nextImu < imu.size())
    writer.addImu(imu[nextImu++]);
  while (nextOdo < odo.size())
    writer.addOdometry(odo[nextOdo++]);

  const auto gt = dir / "groundtruth";
  std::filesystem::create_directories(gt);
  MeshWriteOptions wo;
  wo.comment = "headscan simulator ground truth, world frame, metres";
  writeMesh(gt / "subject.ply", subject, wo);
  // The rest of the seated person (torso, thighs, shins): a selection that
  // keeps the person's chest under a head-only subject keeps the person, not
  // the chair or the room, and its scoring must be able to tell them apart.
  for (const auto& part : sim.scene().parts)
    if (part.name == "person") {
      wo.comment =
          "headscan simulator ground truth: the seated person below the subject, world "
          "frame, metres";
      writeMesh(gt / "person.ply", part.mesh, wo);
    }
  const TriangleMesh visible = keptFaces(subject, seen);
  wo.comment =
      "headscan simulator: subject faces measured cleanly (a return, not a flying-pixel mix) in at "
      "least one frame, world frame, metres";
  writeMesh(gt / "visible.ply", visible, wo);
  writer.close();

  SimulationSummary s;
  s.session = dir;
  s.frames = n;
  s.imu_samples = imu.size();
  s.odometry_samples = odo.size();
  s.duration_s = sim.duration();
  s.loop_period_s = sim.loopPeriod();
  s.subject_triangles = subject.faces.size();
  s.visible_triangles = visible.faces.size();
  s.scene_triangles = sim.scene().triangleCount();
  return s;
}

}  // namespace headscan::sim
