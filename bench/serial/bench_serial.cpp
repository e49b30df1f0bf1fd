// bench_serial: figures of the board link, through the emulated board on a
// pty. Prints the decoder's throughput (clean and with 1% of frames
// corrupted), the emergency-stop and watchdog latencies the emulator
// measures, the time from a replug to the first sample, and what a Start
// costs the emulator (simulating its run ahead).
//   bench_serial [trials]   (default 20)

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <thread>
#include <vector>

#include "devices/arduino/protocol.h"
#include "devices/arduino/serial_robot.h"
#include "devices/emulated_board/emulated_board.h"

using namespace headscan;
using Clock = std::chrono::steady_clock;

namespace {

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

void printStats(const char* what, std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::printf("%-44s median %7.2f ms   max %7.2f ms   (n = %zu)\n", what, v[v.size() / 2], v.back(),
              v.size());
}

void decoderThroughput(double corrupt_fraction) {
  std::mt19937 rng(1);
  std::vector<std::uint8_t> stream;
  const int frames = 200000;
  for (int i = 0; i < frames; ++i) {
    arduino::ImuRaw s;
    for (auto& v : s.gyro)
      v = static_cast<std::int16_t>(rng());
    const auto p = arduino::encode(s);
    auto f = arduino::encodeFrame(0x02, static_cast<std::uint16_t>(i),
                                  static_cast<std::uint32_t>(i) * 10000, p.data(), p.size());
    if (std::uniform_real_distribution<>(0, 1)(rng) < corrupt_fraction) f[rng() % f.size()] ^= 0x10;
    stream.insert(stream.end(), f.begin(), f.end());
  }
  arduino::Decoder d;
  std::vector<arduino::DecodeEvent> ev;
  ev.reserve(1024);
  std::size_t good = 0;
  const auto t0 = Clock::now();
  for (std::size_t at = 0; at < stream.size(); at += 64) {
    ev.clear();
    d.feed(stream.data() + at, std::min<std::size_t>(64, stream.size() - at), ev);
    for (const auto& e : ev)
      good += e.ok;
  }
  const double s = ms(Clock::now() - t0) / 1000;
  std::printf(
      "decoder, %4.1f%% corrupted frames: %7.1f MB/s, %5.2f M frames/s, %zu of %d frames kept\n",
      corrupt_fraction * 100, stream.size() / s / 1e6, frames / s / 1e6, good, frames);
}

emulated::EmulatedBoardOptions boardOptions() {
  emulated::EmulatedBoardOptions o;
  o.link_path = (std::filesystem::temp_directory_path() /
                 ("headscan-bench-serial-" + std::to_string(::getpid())))
                    .string();
  o.run_s = 20;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  decoderThroughput(0.0);
  decoderThroughput(0.01);

  std::vector<double> estop, watchdog, replug, start_cost;
  for (int i = 0; i < trials; ++i) {
    emulated::EmulatedBoard board(boardOptions());
    auto robot = SerialRobot::open(board.devicePath());
    const auto s0 = Clock::now();
    robot->start(13, 16);
    start_cost.push_back(ms(Clock::now() - s0));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto t0 = Clock::now();
    robot->emergencyStop();
    while (board.motorsRunning() && Clock::now() - t0 < std::chrono::seconds(1))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    const auto h = board.halts();
    if (!h.empty()) estop.push_back(ms(h.back().at - t0));
    // Replug: from the unplug to the first sample after it.
    robot->start(13, 16);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    robot->poll();
    const auto u0 = Clock::now();
    board.disconnect(0.0);
    for (;;) {
      const auto got = robot->poll();
      if (robot->stats().reconnects > 0 && !got.imu.empty()) break;
      if (Clock::now() - u0 > std::chrono::seconds(5)) break;
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    replug.push_back(ms(Clock::now() - u0));
  }
  for (int i = 0; i < std::max(1, trials / 4); ++i) {
    emulated::EmulatedBoard board(boardOptions());
    SerialRobotOptions o;
    o.heartbeat_period_s = 1000;  // a host that hangs after the start
    auto robot = SerialRobot::open(board.devicePath(), o);
    robot->start(13, 16);
    const auto t0 = Clock::now();
    while (board.motorsRunning() && Clock::now() - t0 < std::chrono::seconds(2))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    const auto h = board.halts();
    if (!h.empty()) watchdog.push_back(ms(h.back().at - h.back().last_host));
  }
  printStats("start command (ack; emulator simulates 20 s)", start_cost);
  printStats("emergency stop to motors halted", estop);
  printStats("host silent to watchdog halt (limit 250)", watchdog);
  printStats("unplug to first sample after replug", replug);
  return 0;
}
