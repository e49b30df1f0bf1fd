// bench_session [DIR] [FRAMES]: writes FRAMES Kinect v2 sized frames (512 x
// 424, a head-like surface in front of a wall, with holes) through
// SessionWriter with 100 Hz IMU and odometry, then reads the session back.
// Prints per-frame addFrame latency (every frame is fsync'd: PNG, its
// directory and frames.csv) and read figures. A 30 Hz stream needs addFrame
// under 33 ms.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/support/bench_frames.h"
#include "engine/session/session.h"

using namespace headscan;
using bench::Clock;
using bench::ms;
using bench::percentile;
using bench::syntheticFrame;

int main(int argc, char** argv) {
  const std::filesystem::path dir =
      argc > 1 ? std::filesystem::path(argv[1])
               : std::filesystem::temp_directory_path() / "headscan-bench-session";
  const int frames = argc > 2 ? std::stoi(argv[2]) : 150;
  std::filesystem::remove_all(dir);

  SessionManifest m;
  m.device = "bench";
  std::vector<DepthImage> images;
  for (int i = 0; i < 8; ++i)
    images.push_back(syntheticFrame(m.intrinsics, i));

  std::vector<double> frameMs;
  double frameCpuMs =
      0;  // this process's CPU time in addFrame: what a loaded machine inflates less
  const auto start = Clock::now();
  {
    SessionWriter w(dir, m);
    for (int i = 0; i < frames; ++i) {
      const double t = i / 30.0;
      for (int k = 0; k < 3; ++k) {
        ImuSample s;
        s.t = t + k / 100.0;
        s.accel = {0, 9.81, 0};
        w.addImu(s);
        w.addOdometry({s.t, i * 22, i * 27});
      }
      const auto a = Clock::now();
      const std::clock_t c = std::clock();
      w.addFrame(t, images[static_cast<std::size_t>(i) % images.size()]);
      frameCpuMs += (std::clock() - c) * 1000.0 / CLOCKS_PER_SEC;
      frameMs.push_back(ms(Clock::now() - a));
    }
    w.close();
  }
  const double totalMs = ms(Clock::now() - start);
  std::uintmax_t bytes = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "depth"))
    bytes += e.file_size();

  const auto o = Clock::now();
  const Session s = Session::open(dir);
  const double openMs = ms(Clock::now() - o);
  const auto l = Clock::now();
  std::size_t valid = 0;
  for (int i = 0; i < s.frameCount(); ++i) {
    const DepthImage d = s.loadDepth(i);
    valid += static_cast<std::size_t>(
        std::count_if(d.data.begin(), d.data.end(), [](auto x) { return x != 0; }));
  }
  const double loadMs = ms(Clock::now() - l);

  std::printf("session bench: %d frames of %d x %d in %s\n", frames, m.intrinsics.width,
              m.intrinsics.height, dir.c_str());
  std::printf("addFrame ms: mean %.2f  median %.2f  p95 %.2f  max %.2f\n", totalMs / frames,
              percentile(frameMs, 0.5), percentile(frameMs, 0.95),
              *std::max_element(frameMs.begin(), frameMs.end()));
  std::printf(
      "addFrame CPU ms: %.2f per frame (the rest of its wall time waits for fsync or CPU)\n",
      frameCpuMs / frames);
  std::printf("sustained write rate: %.1f frames/s (30 Hz needs 30)\n",
              frames / (totalMs / 1000.0));
  std::printf("PNG size: %.1f KiB per frame (raw %.1f KiB)\n", bytes / 1024.0 / frames,
              m.intrinsics.width * m.intrinsics.height * 2 / 1024.0);
  std::printf("Session::open: %.1f ms (%d frames, %zu IMU samples, %zu warnings)\n", openMs,
              s.frameCount(), s.imu().size(), s.warnings().size());
  std::printf("loadDepth: %.2f ms per frame (%zu measured pixels in all)\n",
              loadMs / s.frameCount(), valid);
  std::filesystem::remove_all(dir);
  return s.frameCount() == frames ? 0 : 1;
}
