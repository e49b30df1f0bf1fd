#include "devices/recording/sim_rig.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "engine/core/error.h"

namespace headscan::recording {

namespace {

/// The simulator's camera paced like a live one.
class SimCamera final : public DepthSource {
 public:
  explicit SimCamera(SimRig& rig) : rig_(rig), sim_(rig.simulation()) {}
  CameraIntrinsics intrinsics() const override { return sim_.options().intrinsics; }
  std::string serial() const override {
    return "sim-" + sim::toString(sim_.options().scene) + "-seed" +
           std::to_string(sim_.options().seed);
  }
  double frameRate() const override { return sim_.options().frame_rate_hz; }
  double unitsPerMetre() const override { return 1000.0; }

  std::optional<DepthFrame> next() override {
    const double fps = sim_.options().frame_rate_hz;
    // A live camera exposes on its own clock and delivers each frame a fixed
    // latency later; a frame whose time passed while we were busy is gone.
    // Rendering takes time (15 ms idle, far more on a loaded machine), so the
    // frame rendered is the first whose exposure comes after the render is
    // expected to end: then it is handed out on time, as a camera's would be.
    const double start = rig_.runTime();
    const auto due = static_cast<std::int64_t>(std::ceil((start + 1.25 * renderS_) * fps - 1e-9));
    const std::int64_t tick = std::max(last_ + 1, due);
    if (tick >= sim_.frameCount()) return std::nullopt;
    sim_.renderFrame(static_cast<int>(tick), buffers_);
    DepthFrame f;
    f.index = count_++;
    f.t = sim_.frameTime(static_cast<int>(tick));
    f.ground_truth = sim_.cameraPose(f.t);
    sim_.renderer().toDepthImage(buffers_, f.depth);
    // The estimate follows slow-downs at once and speed-ups gradually.
    const double took = rig_.runTime() - start;
    renderS_ = took > renderS_ ? took : 0.9 * renderS_ + 0.1 * took;
    // Rendered ahead of its exposure time: hold it until then, so it arrives
    // when a live camera's would.
    const double wait = f.t - rig_.runTime();
    if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    last_ = tick;
    return f;
  }

 private:
  SimRig& rig_;
  const sim::ScanSimulation& sim_;
  sim::RenderBuffers buffers_;
  std::int64_t last_ = -1;
  int count_ = 0;
  double renderS_ = 0.02;  // expected render time of a frame, seconds
};

/// Releases samples of one stream up to the run time, withholding those in
/// dropouts and reporting each dropout as a gap: once when it opens (end =
/// start) and again with its end when the stream resumes.
template <typename Sample>
class StreamFeed {
 public:
  StreamFeed(std::string stream, const std::vector<Sample>& samples,
             std::vector<SimDropout> dropouts, double ahead_s)
      : stream_(std::move(stream)), samples_(samples), ahead_(ahead_s) {
    for (SimDropout& d : dropouts)
      if (d.stream == stream_) dropouts_.push_back(std::move(d));
  }

  void take(double run_time, std::vector<Sample>& out, std::vector<StreamGap>& gaps) {
    while (next_ < samples_.size() && samples_[next_].t <= run_time) {
      Sample s = samples_[next_++];
      const SimDropout* d = dropoutAt(s.t);
      if (d) {
        if (!open_) {
          open_ = d;
          gaps.push_back({stream_, lastGood_, lastGood_, d->reason});
        }
        continue;
      }
      s.t += ahead_;
      if (open_) {
        gaps.push_back({stream_, lastGood_, s.t, open_->reason});
        open_ = nullptr;
      }
      lastGood_ = s.t;
      out.push_back(s);
    }
  }

 private:
  const SimDropout* dropoutAt(double t) const {
    for (const SimDropout& d : dropouts_)
      if (t >= d.t_start_s && t < d.t_end_s) return &d;
    return nullptr;
  }

  std::string stream_;
  const std::vector<Sample>& samples_;
  std::vector<SimDropout> dropouts_;
  double ahead_;
  std::size_t next_ = 0;
  double lastGood_ = 0;
  const SimDropout* open_ = nullptr;
};

class SimRobot final : public RobotSource {
 public:
  explicit SimRobot(SimRig& rig)
      : rig_(rig),
        manifest_(rig.simulation().manifest()),
        imu_("imu", rig.simulation().imu().samples, rig.options().dropouts,
             rig.options().board_clock_ahead_s),
        odo_("odometry", rig.simulation().trajectory().odometry(), rig.options().dropouts,
             rig.options().board_clock_ahead_s) {}

  std::string describe() const override {
    const sim::RobotParams& p = rig_.simulation().options().robot;
    return "simulated robot (two-wheel drive at " + std::to_string(p.left_rpm).substr(0, 5) +
           " and " + std::to_string(p.right_rpm).substr(0, 5) +
           " rpm, composite IMU at 100 Hz, encoders at 50 Hz)";
  }
  nlohmann::json robotJson() const override { return manifest_.robot; }
  nlohmann::json sensorJson() const override { return manifest_.sensor; }

  void start(double left_rpm, double right_rpm) override {
    const sim::RobotParams& p = rig_.simulation().options().robot;
    if (std::abs(left_rpm - p.left_rpm) > 1e-9 || std::abs(right_rpm - p.right_rpm) > 1e-9)
      throw InputError(std::string("sim robot"), "was simulated at " + std::to_string(p.left_rpm) +
                                                     "," + std::to_string(p.right_rpm) +
                                                     " rpm; asked for " + std::to_string(left_rpm) +
                                                     "," + std::to_string(right_rpm));
    rig_.runTime();  // the run starts now
    running_ = true;
  }
  void stop() override { running_ = false; }
  void emergencyStop() noexcept override { running_ = false; }

  RobotSamples poll() override {
    RobotSamples r;
    if (!running_) return r;
    const double now = rig_.runTime();
    imu_.take(now, r.imu, r.gaps);
    odo_.take(now, r.odometry, r.gaps);
    return r;
  }
  double boardTimeNow() const override {
    return rig_.runTimeIfStarted() + rig_.options().board_clock_ahead_s;
  }

 private:
  SimRig& rig_;
  SessionManifest manifest_;
  StreamFeed<ImuSample> imu_;
  StreamFeed<OdometrySample> odo_;
  bool running_ = false;
};

}  // namespace

SimRig::SimRig(const SimRigOptions& options, const Progress& progress) : options_(options) {
  options_.simulation.frames = 0;
  if (!std::isfinite(options_.board_clock_ahead_s) || std::abs(options_.board_clock_ahead_s) > 1e7)
    throw InputError(std::string("sim rig"), "board clock offset must be finite and below 1e7 s");
  for (const SimDropout& d : options_.dropouts) {
    if ((d.stream != "imu" && d.stream != "odometry") || !(d.t_end_s > d.t_start_s))
      throw InputError(std::string("sim rig"),
                       "a dropout needs stream imu or odometry and t_end_s > t_start_s");
  }
  sim::SubjectChoice subject = sim::loadSubject(options_.simulation, progress);
  sim_ = std::make_unique<sim::ScanSimulation>(options_.simulation, std::move(subject.mesh),
                                               subject.head_height_m, subject.source);
}

SimRig::~SimRig() = default;

std::unique_ptr<DepthSource> SimRig::camera() {
  return std::make_unique<SimCamera>(*this);
}

std::unique_ptr<RobotSource> SimRig::robot() {
  return std::make_unique<SimRobot>(*this);
}

nlohmann::json SimRig::sceneJson() const {
  nlohmann::json scene = sim_->manifest().scene;
  scene["recorded_live"] = true;  // frames on the wall clock, not the simulator's schedule
  scene.erase("frames_kept");
  return scene;
}

double SimRig::runTime() {
  std::lock_guard lock(clockMutex_);
  const auto now = std::chrono::steady_clock::now();
  if (!start_) start_ = now;
  return std::chrono::duration<double>(now - *start_).count();
}

double SimRig::runTimeIfStarted() const {
  std::lock_guard lock(clockMutex_);
  if (!start_) return 0.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - *start_).count();
}

}  // namespace headscan::recording
