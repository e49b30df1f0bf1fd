// bench_record [DIR] [FRAMES]: a camera paced at 30 Hz handing out Kinect v2
// sized frames (512 x 424, a head in front of a wall, with holes) recorded by
// devices/recording's Recorder (writer thread, bounded queue, every frame
// fsync'd before it is acknowledged). Prints how long the capture loop keeps
// the camera waiting per frame (from next() returning to the next call: the
// queue hand-off and the robot poll), the frames dropped, and, in the same
// run, what a synchronous SessionWriter::addFrame per frame would block it.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bench/support/bench_frames.h"
#include "devices/recording/recorder.h"
#include "engine/session/session.h"

using namespace headscan;
using bench::Clock;
using bench::ms;
using bench::percentile;
using bench::syntheticFrame;

namespace {

/// 30 Hz on the wall clock; records how long the consumer held it between frames.
class PacedCamera final : public DepthSource {
 public:
  PacedCamera(int frames, const std::vector<DepthImage>& images)
      : frames_(frames), images_(images) {}
  CameraIntrinsics intrinsics() const override { return CameraIntrinsics::kinectV2(); }
  std::string serial() const override { return "bench"; }
  double frameRate() const override { return 30; }
  double unitsPerMetre() const override { return 1000; }
  std::optional<DepthFrame> next() override {
    const auto now = Clock::now();
    if (returned_) heldMs.push_back(ms(now - *returned_));
    if (next_ >= frames_) return std::nullopt;
    if (!start_) start_ = now;
    const auto due = *start_ + std::chrono::microseconds(static_cast<long>(next_ * 1e6 / 30));
    std::this_thread::sleep_until(due);
    DepthFrame f;
    f.index = next_;
    f.t = next_ / 30.0;
    f.depth = images_[next_ % images_.size()];
    ++next_;
    returned_ = Clock::now();
    return f;
  }
  std::vector<double> heldMs;

 private:
  int frames_;
  const std::vector<DepthImage>& images_;
  int next_ = 0;
  std::optional<Clock::time_point> start_, returned_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir =
      argc > 1 ? std::filesystem::path(argv[1])
               : std::filesystem::temp_directory_path() / "headscan-bench-record";
  const int frames = argc > 2 ? std::stoi(argv[2]) : 150;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<DepthImage> images;
  for (int i = 0; i < 8; ++i)
    images.push_back(syntheticFrame(CameraIntrinsics::kinectV2(), i));

  PacedCamera camera(frames, images);
  recording::Recorder rec(camera, nullptr, dir / "recorded", {});
  const auto t0 = Clock::now();
  const recording::RecordingResult r = rec.run();
  const double wall = ms(Clock::now() - t0) / 1000.0;

  // The same frames written synchronously: what the camera would wait for
  // without the writer thread.
  std::vector<double> syncMs;
  {
    SessionManifest m;
    m.device = "bench";
    SessionWriter w(dir / "synchronous", m);
    for (int i = 0; i < std::min(frames, 60); ++i) {
      const auto a = Clock::now();
      w.addFrame(i / 30.0, images[i % images.size()]);
      syncMs.push_back(ms(Clock::now() - a));
    }
    w.close();
  }

  std::printf("bench_record: %d frames at 30 Hz, 512 x 424, queue %d, wall %.1f s\n", frames, 60,
              wall);
  std::printf("  captured %d, acknowledged %d, dropped %d (%s)\n", r.status.captured,
              r.status.acknowledged, r.status.dropped, r.stop_reason.c_str());
  std::printf("  camera held by the recorder per frame: median %.3f ms, p99 %.3f ms, max %.3f ms\n",
              percentile(camera.heldMs, 0.5), percentile(camera.heldMs, 0.99),
              percentile(camera.heldMs, 1.0));
  std::printf(
      "  synchronous addFrame per frame (same run): median %.1f ms, p99 %.1f ms, max %.1f ms\n",
      percentile(syncMs, 0.5), percentile(syncMs, 0.99), percentile(syncMs, 1.0));
  std::filesystem::remove_all(dir);
  return r.status.acknowledged + r.status.dropped == r.status.captured ? 0 : 1;
}
