// The recorder with the simulated camera and robot (real time, real disk),
// and with small hand-made sources for the queue policy and failures.

#include "devices/recording/recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "devices/recording/sim_rig.h"
#include "engine/core/error.h"
#include "engine/session/session.h"
#include "tests/support/test_support.h"

namespace headscan::recording {
namespace {

/// A camera that hands out `count` frames as fast as asked, then ends, or
/// fails after `fail_after` frames as an unplugged camera does.
class FastCamera final : public DepthSource {
 public:
  explicit FastCamera(int count, int fail_after = -1) : count_(count), failAfter_(fail_after) {
    in_.width = 64;
    in_.height = 48;
    in_.cx = 31.5;
    in_.cy = 23.5;
    in_.fx = in_.fy = 50;
  }
  CameraIntrinsics intrinsics() const override { return in_; }
  std::string serial() const override { return "fast-1"; }
  double frameRate() const override { return 30; }
  double unitsPerMetre() const override { return 1000; }
  std::optional<DepthFrame> next() override {
    if (next_ == failAfter_) throw InputError(std::string("fake camera"), "cable pulled out");
    if (next_ >= count_) return std::nullopt;
    DepthFrame f;
    f.index = next_;
    f.t = 5.0 + next_ / 30.0;
    f.depth = DepthImage::zeros(in_);
    for (std::size_t i = 0; i < f.depth.data.size(); ++i)
      f.depth.data[i] = static_cast<std::uint16_t>(800 + (i + next_) % 500);
    ++next_;
    return f;
  }

 private:
  CameraIntrinsics in_;
  int count_, failAfter_, next_ = 0;
};

SimRigOptions quickRig(double seconds) {
  SimRigOptions o;
  o.simulation.duration_s = seconds;
  // The IMU drops out for 0.3 s a third of a second in.
  o.dropouts.push_back({"imu", 0.35, 0.65, "injected"});
  return o;
}

TEST(Recorder, SimulatedScanEveryAcknowledgedFrameIsReadableWithGapsAndClockOffset) {
  // Two seconds of the loop (the rig takes a few seconds to prepare, so one
  // rig serves every check that needs the simulator).
  SimRig rig(quickRig(2.0));
  EXPECT_THROW(rig.robot()->start(10, 12), InputError);  // not the simulated speeds
  auto camera = rig.camera();
  auto robot = rig.robot();
  const auto dir = test::scratchDir("recorder_sim") / "session";
  RecorderOptions o;
  o.max_frames = 1000;
  o.device = "sim-kinect2";
  o.scene = rig.sceneJson();
  Recorder rec(*camera, robot.get(), dir, o);
  int statusCalls = 0;
  const RecordingResult r = rec.run(
      Progress(), [&](const RecorderStatus&) { ++statusCalls; }, 0.2);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.stop_reason, "end of stream");  // the 2 s run ended
  EXPECT_TRUE(r.error.empty()) << r.error;
  // 61 frame ticks in 2 s; a loaded machine renders fewer, skipping ticks as a camera would.
  EXPECT_GE(r.status.captured, 3);
  EXPECT_LE(r.status.captured, 61);
  EXPECT_EQ(r.status.acknowledged + r.status.dropped, r.status.captured);
  EXPECT_GT(statusCalls, 0);

  const Session s = Session::open(dir);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
  EXPECT_EQ(s.frameCount(), r.status.acknowledged);
  for (int i = 0; i < s.frameCount(); ++i) {
    const DepthImage d = s.loadDepth(i);
    EXPECT_EQ(d.width(), 512);
    if (i > 0) {
      EXPECT_GT(s.frame(i).t, s.frame(i - 1).t);
    }
  }
  EXPECT_EQ(s.groundTruthPoses().size(), static_cast<std::size_t>(s.frameCount()));

  // Device information from the sources.
  const SessionManifest& m = s.manifest();
  EXPECT_TRUE(m.complete);
  EXPECT_EQ(m.device, "sim-kinect2");
  EXPECT_EQ(m.serial, "sim-table-seed1");
  EXPECT_EQ(m.frame_rate_hz, 30);
  EXPECT_EQ(m.depth_units_per_metre, 1000);
  EXPECT_DOUBLE_EQ(m.intrinsics.fx, 365.5);
  EXPECT_TRUE(m.robot.contains("T_base_camera"));
  ASSERT_TRUE(m.stages.contains("record"));
  EXPECT_EQ(m.stages["record"]["frames_acknowledged"], r.status.acknowledged);
  EXPECT_EQ(m.stages["record"]["stop_reason"], "end of stream");

  // The clock offset, measured: the simulated board runs 1000.25 s ahead;
  // the measurement is off by the delivery latency of the best frame (a few
  // ms: the simulated camera renders ahead of each exposure time, as a camera
  // delivers on its clock; a render that overruns shows up as latency).
  EXPECT_NEAR(m.clock_offset_s, rig.trueClockOffset(), 0.1);
  EXPECT_TRUE(m.stages["record"]["clock_sync"].contains("method"));
  EXPECT_GT(m.stages["record"]["clock_sync"]["board_reads"].get<int>(), 0);

  // Samples on the board clock, mapped by the offset onto the frames' clock.
  ASSERT_FALSE(s.imu().empty());
  EXPECT_EQ(s.imu().size(), r.status.imu_samples);
  const double firstImuSessionT = s.imu().front().t + m.clock_offset_s;
  EXPECT_NEAR(firstImuSessionT, 0.0037, 0.1);
  EXPECT_FALSE(s.odometry().empty());

  // The dropout: one gap, closed, and no sample invented inside it.
  ASSERT_EQ(s.gaps().size(), 1u);
  const GapRecord& g = s.gaps()[0];
  EXPECT_EQ(g.stream, "imu");
  EXPECT_EQ(g.reason, "injected");
  EXPECT_NEAR(g.t_start, 1000.25 + 0.35, 0.011);
  EXPECT_NEAR(g.t_end, 1000.25 + 0.65, 0.011);
  for (const ImuSample& x : s.imu())
    EXPECT_FALSE(x.t > g.t_start && x.t < g.t_end) << x.t;
}

TEST(Recorder, FullQueueDropsArrivingFramesBeforeAcknowledgingThem) {
  FastCamera camera(120);
  const auto dir = test::scratchDir("recorder_queue") / "session";
  RecorderOptions o;
  o.queue_frames = 2;  // the disk is far slower than this camera
  Recorder rec(camera, nullptr, dir, o);
  const RecordingResult r = rec.run();
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.stop_reason, "end of stream");
  EXPECT_EQ(r.status.captured, 120);
  EXPECT_GT(r.status.dropped, 0);
  EXPECT_EQ(r.status.acknowledged + r.status.dropped, 120);

  const Session s = Session::open(dir);
  EXPECT_EQ(s.frameCount(), r.status.acknowledged);
  // The frames kept are whole and in order; the drops are gaps of the depth stream.
  for (int i = 1; i < s.frameCount(); ++i)
    EXPECT_GT(s.frame(i).t, s.frame(i - 1).t);
  const DepthImage last = s.loadDepth(s.frameCount() - 1);
  const int frameNo = static_cast<int>(std::lround((s.frame(s.frameCount() - 1).t - 5.0) * 30));
  EXPECT_EQ(last.data[0], 800 + frameNo % 500);
  ASSERT_FALSE(s.gaps().empty());
  int droppedInGaps = 0;
  for (const GapRecord& g : s.gaps()) {
    EXPECT_EQ(g.stream, "depth");
    EXPECT_NE(g.reason.find("writer queue full"), std::string::npos);
    droppedInGaps += std::stoi(g.reason.substr(g.reason.find(':') + 1));
  }
  EXPECT_EQ(droppedInGaps, r.status.dropped);
  EXPECT_DOUBLE_EQ(s.manifest().clock_offset_s, 0.0);  // no robot: nothing to offset
  EXPECT_EQ(s.manifest().stages["record"]["robot"], "none");
}

TEST(Recorder, CameraFailureKeepsWhatWasAcknowledgedAndClosesTheSession) {
  FastCamera camera(100, 12);
  const auto dir = test::scratchDir("recorder_unplug") / "session";
  Recorder rec(camera, nullptr, dir, {});
  const RecordingResult r = rec.run();
  EXPECT_EQ(r.stop_reason, "camera error");
  EXPECT_NE(r.error.find("fake camera: cable pulled out"), std::string::npos) << r.error;
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.status.acknowledged, 12);  // the queue of 60 never filled
  const Session s = Session::open(dir);
  EXPECT_EQ(s.frameCount(), 12);
  EXPECT_TRUE(s.manifest().complete);
  EXPECT_EQ(s.manifest().stages["record"]["error"], r.error);
}

TEST(Recorder, StopFromAnotherThreadAndTimeLimit) {
  FastCamera camera(1000000);
  const auto dir = test::scratchDir("recorder_stop") / "session";
  RecorderOptions small;
  small.queue_frames = 4;  // little to drain after the stop
  Recorder rec(camera, nullptr, dir, small);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    rec.stop();
  });
  const RecordingResult r = rec.run();
  stopper.join();
  EXPECT_EQ(r.stop_reason, "stopped");
  EXPECT_GT(r.status.captured, 0);
  EXPECT_EQ(Session::open(dir).frameCount(), r.status.acknowledged);

  FastCamera endless(1000000);
  RecorderOptions o;
  o.max_seconds = 0.3;
  o.queue_frames = 4;
  Recorder timed(endless, nullptr, test::scratchDir("recorder_timed") / "s", o);
  const RecordingResult t = timed.run();
  EXPECT_EQ(t.stop_reason, "time limit");
  EXPECT_LT(t.status.elapsed_s, 2.0);
}

TEST(Recorder, BadOptionsAndUsedDirectoriesAreRefused) {
  FastCamera camera(3);
  RecorderOptions o;
  o.queue_frames = 0;
  EXPECT_THROW(Recorder(camera, nullptr, test::scratchDir("recorder_bad") / "s", o), InputError);
  o = {};
  o.left_rpm = std::nan("");
  EXPECT_THROW(Recorder(camera, nullptr, test::scratchDir("recorder_bad") / "s", o), InputError);
  const auto used = test::scratchDir("recorder_used");
  std::ofstream(used / "something") << "x";
  Recorder rec(camera, nullptr, used, {});
  EXPECT_THROW(rec.run(), InputError);
}

}  // namespace
}  // namespace headscan::recording
