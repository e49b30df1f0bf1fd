// The host driver against the emulated board, through a real pseudo-terminal:
// the handshake and version check, streams that equal what the board sent,
// every injected fault detected and reported as a gap with nothing invented,
// the stream resuming, and the board's motors halting on an emergency stop
// and when the host goes silent.

#include "devices/arduino/serial_robot.h"

#include <gtest/gtest.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "devices/arduino/protocol.h"
#include "devices/emulated_board/emulated_board.h"
#include "engine/core/error.h"
#include "engine/fusion/hardware_pose.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

using emulated::EmulatedBoard;
using emulated::EmulatedBoardOptions;
using Clock = std::chrono::steady_clock;

EmulatedBoardOptions boardOptions(const std::string& test) {
  EmulatedBoardOptions o;
  o.link_path = (test::scratchDir(test) / "ttyEMU0").string();
  o.run_s = 20;  // seconds of motion simulated per start: plenty for these tests, quick to make
  return o;
}

void sleepS(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

/// Everything a robot delivered, polled every 20 ms for `seconds`.
void collect(RobotSource& robot, RobotSamples& all, double seconds) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(seconds));
  while (Clock::now() < end) {
    RobotSamples s = robot.poll();
    all.imu.insert(all.imu.end(), s.imu.begin(), s.imu.end());
    all.odometry.insert(all.odometry.end(), s.odometry.begin(), s.odometry.end());
    all.gaps.insert(all.gaps.end(), s.gaps.begin(), s.gaps.end());
    sleepS(0.02);
  }
}

long long usOf(double t) {
  return std::llround(t * 1e6);
}

bool insideGap(const std::vector<StreamGap>& gaps, const std::string& stream, double t) {
  for (const StreamGap& g : gaps)
    if (g.stream == stream && g.t_start < t && t < g.t_end) return true;
  return false;
}

/// Checks the central promises: every received sample is one the board
/// sent, unchanged; every sent sample that did not arrive lies inside a gap
/// of its stream; times increase.
void expectNothingInventedNothingUnmarked(const EmulatedBoard& board, const RobotSamples& got) {
  std::map<long long, ImuSample> sentImu;
  for (const auto& s : board.sentImu())
    sentImu[usOf(s.sample.t)] = s.sample;
  std::map<long long, OdometrySample> sentOdo;
  for (const auto& s : board.sentOdometry())
    sentOdo[usOf(s.sample.t)] = s.sample;

  std::set<long long> gotImu, gotOdo;
  for (std::size_t i = 0; i < got.imu.size(); ++i) {
    const ImuSample& r = got.imu[i];
    if (i > 0) {
      ASSERT_GT(r.t, got.imu[i - 1].t);
    }
    const auto it = sentImu.find(usOf(r.t));
    ASSERT_NE(it, sentImu.end()) << "IMU sample at " << r.t << " s was never sent";
    EXPECT_EQ(r.gyro, it->second.gyro);
    EXPECT_EQ(r.accel, it->second.accel);
    EXPECT_EQ(r.mag, it->second.mag);
    gotImu.insert(usOf(r.t));
  }
  for (std::size_t i = 0; i < got.odometry.size(); ++i) {
    const OdometrySample& r = got.odometry[i];
    if (i > 0) {
      ASSERT_GT(r.t, got.odometry[i - 1].t);
    }
    const auto it = sentOdo.find(usOf(r.t));
    ASSERT_NE(it, sentOdo.end()) << "odometry sample at " << r.t << " s was never sent";
    EXPECT_EQ(r.left_ticks, it->second.left_ticks);
    EXPECT_EQ(r.right_ticks, it->second.right_ticks);
    gotOdo.insert(usOf(r.t));
  }
  ASSERT_FALSE(got.imu.empty());
  ASSERT_FALSE(got.odometry.empty());
  // Samples sent after the last one received were cut off by the stop, not lost.
  const double lastImu = got.imu.back().t, lastOdo = got.odometry.back().t;
  int missing = 0;
  for (const auto& [us, s] : sentImu)
    if (!gotImu.count(us) && s.t < lastImu) {
      ++missing;
      EXPECT_TRUE(insideGap(got.gaps, "imu", s.t)) << "IMU sample at " << s.t << " lost unmarked";
    }
  for (const auto& [us, s] : sentOdo)
    if (!gotOdo.count(us) && s.t < lastOdo) {
      ++missing;
      EXPECT_TRUE(insideGap(got.gaps, "odometry", s.t))
          << "odometry sample at " << s.t << " lost unmarked";
    }
  // Gaps are real: each covers at least one sample that did not arrive.
  for (const StreamGap& g : got.gaps) {
    EXPECT_LT(g.t_start, g.t_end) << g.stream << " " << g.reason;
    bool covers = false;
    if (g.stream == "imu") {
      for (auto it = sentImu.upper_bound(usOf(g.t_start));
           it != sentImu.end() && it->second.t < g.t_end; ++it)
        covers |= !gotImu.count(it->first);
    } else {
      for (auto it = sentOdo.upper_bound(usOf(g.t_start));
           it != sentOdo.end() && it->second.t < g.t_end; ++it)
        covers |= !gotOdo.count(it->first);
    }
    EXPECT_TRUE(covers) << g.stream << " gap " << g.t_start << ".." << g.t_end << " (" << g.reason
                        << ") covers no lost sample";
  }
  if (!got.gaps.empty()) {
    EXPECT_GT(missing, 0);
  }
}

SerialRobotOptions fastOptions() {
  SerialRobotOptions o;
  o.hello_timeout_s = 2.0;
  return o;
}

TEST(SerialRobot, HandshakeStreamsAndManifestObjects) {
  EmulatedBoard board(boardOptions("serial_handshake"));
  auto robot = SerialRobot::open(board.devicePath(), fastOptions());
  EXPECT_NE(robot->describe().find("EMU-0001"), std::string::npos) << robot->describe();
  // A recorder writes the manifest before it starts the wheels: both objects
  // must already be complete, and the clock known from the Hello.
  const auto before = fusion::RobotRig::fromJson(robot->robotJson(), "robotJson before start");
  EXPECT_NEAR(before.circle_radius_m, 1.0, 0.01);  // 13 / 16 rpm on the emulator's wheels
  EXPECT_NEAR(robot->boardTimeNow(), 0.0, 1.0);    // the emulated board booted just now
  EXPECT_NE(robot->describe().find("protocol 1"), std::string::npos);
  robot->start(13, 16);
  EXPECT_TRUE(board.motorsRunning());
  RobotSamples got;
  collect(*robot, got, 1.0);
  robot->stop();
  collect(*robot, got, 0.1);
  EXPECT_FALSE(board.motorsRunning());
  // 100 Hz and 50 Hz for about a second, on a loaded machine.
  EXPECT_GT(got.imu.size(), 60u);
  EXPECT_GT(got.odometry.size(), 30u);
  EXPECT_TRUE(got.gaps.empty()) << got.gaps.size() << " gaps, first " << got.gaps[0].reason;
  expectNothingInventedNothingUnmarked(board, got);
  // The wheels turned forward, the right one faster (16 vs 13 rpm).
  const auto& o = got.odometry.back();
  EXPECT_GT(o.right_ticks, o.left_ticks);
  EXPECT_GT(o.left_ticks, 0);
  // The IMU sees gravity: about 9.8 m/s^2 of specific force, give or take
  // the ADXL345's offsets (40 mg per axis in the model).
  double mean_norm = 0;
  for (const auto& s : got.imu)
    mean_norm += s.accel.norm() / got.imu.size();
  EXPECT_NEAR(mean_norm, 9.8, 1.5);
  // The manifest objects are what the fusion reads.
  const auto rig = fusion::RobotRig::fromJson(robot->robotJson(), "robotJson");
  EXPECT_EQ(rig.wheels.ticks_per_rev, 663);
  EXPECT_NEAR(rig.wheels.wheel_radius_m, 0.0325, 1e-6);
  EXPECT_EQ(robot->sensorJson()["imu"]["rate_hz"], 100);
  // Board time runs with the host's, close to the newest sample.
  EXPECT_NEAR(robot->boardTimeNow(), got.imu.back().t, 0.5);
  // Heartbeats kept the watchdog quiet, and the stop was orderly.
  for (const auto& h : board.halts())
    EXPECT_NE(h.reason, "watchdog");
  EXPECT_GT(board.received(static_cast<std::uint8_t>(arduino::MessageType::Heartbeat)), 5u);
  const auto st = robot->status();
  EXPECT_EQ(st["state"], "idle");
}

TEST(SerialRobot, RefusesAnotherProtocolVersion) {
  auto opt = boardOptions("serial_version");
  opt.protocol_version = 2;
  EmulatedBoard board(opt);
  try {
    SerialRobot::open(board.devicePath(), fastOptions());
    FAIL() << "a version-2 board was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(board.devicePath()), std::string::npos) << m;
    EXPECT_NE(m.find("protocol version 2"), std::string::npos) << m;
    EXPECT_NE(m.find("version 1"), std::string::npos) << m;
  }
}

TEST(SerialRobot, SilentPortAndMissingPathAreClearErrors) {
  int master = -1, slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  SerialRobotOptions o;
  o.hello_timeout_s = 0.5;
  try {
    SerialRobot::open(name, o);
    FAIL() << "a silent port was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no answer"), std::string::npos) << e.what();
  }
  ::close(master);
  ::close(slave);
  EXPECT_THROW(openSerialRobot("/dev/headscan-no-such-port", o), InputError);
  EXPECT_THROW(openSerialRobot("/dev/null", o), InputError);  // not a terminal
}

enum class Fault { Corrupt, Drop, Stall, Disconnect };

void runFault(Fault fault, const std::string& name, const std::string& reason) {
  EmulatedBoard board(boardOptions(name));
  auto robot = SerialRobot::open(board.devicePath(), fastOptions());
  robot->start(13, 16);
  RobotSamples got;
  collect(*robot, got, 0.5);
  const std::size_t before = got.imu.size();
  switch (fault) {
    case Fault::Corrupt:
      board.corruptFrames(6);
      break;
    case Fault::Drop:
      board.dropFrames(5);
      break;
    case Fault::Stall:
      board.stall(0.5);
      break;
    case Fault::Disconnect:
      board.disconnect(0.5);
      break;
  }
  collect(*robot, got, fault == Fault::Disconnect ? 2.0 : 1.2);
  robot->stop();
  collect(*robot, got, 0.15);

  ASSERT_FALSE(got.gaps.empty()) << "fault not reported";
  bool right_reason = false;
  for (const StreamGap& g : got.gaps)
    right_reason |= g.reason == reason;
  EXPECT_TRUE(right_reason) << "no gap with reason " << reason << "; first: " << got.gaps[0].reason;
  // The stream resumed: well over half a second of samples after the fault.
  EXPECT_GT(got.imu.size(), before + 40);
  double last_gap_end = 0;
  for (const StreamGap& g : got.gaps)
    last_gap_end = std::max(last_gap_end, g.t_end);
  EXPECT_GT(got.imu.back().t, last_gap_end + 0.3);
  expectNothingInventedNothingUnmarked(board, got);

  const SerialLinkStats st = robot->stats();
  switch (fault) {
    case Fault::Corrupt:
      EXPECT_GT(st.crc_errors + st.length_errors + st.skipped_bytes, 0u);
      break;
    case Fault::Drop:
      EXPECT_EQ(st.lost_imu + st.lost_odometry, 5u);
      break;
    case Fault::Stall:
      EXPECT_GT(st.stalls, 0u);
      break;
    case Fault::Disconnect:
      EXPECT_EQ(st.disconnects, 1u);
      EXPECT_EQ(st.reconnects, 1u);
      EXPECT_EQ(board.connections(), 2);
      break;
  }
}

TEST(SerialRobotFaults, CorruptedBytes) {
  runFault(Fault::Corrupt, "serial_corrupt", "crc");
}
TEST(SerialRobotFaults, DroppedFrames) {
  runFault(Fault::Drop, "serial_drop", "sequence");
}
TEST(SerialRobotFaults, StalledStream) {
  runFault(Fault::Stall, "serial_stall", "stall");
}
TEST(SerialRobotFaults, UnplugAndReplug) {
  runFault(Fault::Disconnect, "serial_unplug", "disconnect");
}

TEST(SerialRobotFaults, ReplugOfARebootedBoardKeepsTimeAndTicksRunning) {
  auto opt = boardOptions("serial_reboot");
  opt.reset_on_reconnect = true;
  EmulatedBoard board(opt);
  auto robot = SerialRobot::open(board.devicePath(), fastOptions());
  robot->start(13, 16);
  RobotSamples got;
  collect(*robot, got, 0.5);
  const std::size_t before = got.odometry.size();
  const double t_before = got.odometry.back().t;
  board.disconnect(0.3);
  collect(*robot, got, 1.5);
  robot->stop();
  EXPECT_EQ(robot->stats().board_resets, 1u);
  EXPECT_GT(got.odometry.size(), before + 20);
  for (std::size_t i = 1; i < got.odometry.size(); ++i) {
    ASSERT_GT(got.odometry[i].t, got.odometry[i - 1].t);
    ASSERT_GE(got.odometry[i].left_ticks, got.odometry[i - 1].left_ticks);
  }
  // The board's clock restarted at zero; the session's board time went on.
  EXPECT_GT(got.odometry.back().t, t_before + 0.5);
  bool marked = false;
  for (const StreamGap& g : got.gaps)
    marked |= g.stream == "odometry" && g.reason == "disconnect";
  EXPECT_TRUE(marked);
}

TEST(SerialRobotFaults, ReplugOfAnotherVersionIsRefusedAndTheGapClosed) {
  EmulatedBoard board(boardOptions("serial_replug_version"));
  auto robot = SerialRobot::open(board.devicePath(), fastOptions());
  robot->start(13, 16);
  RobotSamples got;
  collect(*robot, got, 0.3);
  board.setProtocolVersion(2);  // someone flashed other firmware while it was out
  board.disconnect(0.2);
  collect(*robot, got, 0.8);
  const SerialLinkStats st = robot->stats();
  EXPECT_FALSE(st.connected);
  EXPECT_NE(st.last_error.find("protocol version 2"), std::string::npos) << st.last_error;
  // The driver gave up: the open gap is reported, still open (t_end = t_start).
  bool open_gap = false;
  for (const StreamGap& g : got.gaps)
    open_gap |= g.reason == "disconnect" && g.t_end == g.t_start && g.stream == "imu";
  EXPECT_TRUE(open_gap);
  EXPECT_NE(robot->describe().find("disconnected"), std::string::npos);
  EXPECT_THROW(robot->start(13, 16), InputError);
}

TEST(EmulatedBoardExe, PrintsItsPathAndServesTheProtocol) {
  const std::string link = (test::scratchDir("serial_exe") / "ttyEMU0").string();
  int out[2], in[2];
  ASSERT_EQ(::pipe(out), 0);
  ASSERT_EQ(::pipe(in), 0);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, in[0], 0);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  posix_spawn_file_actions_addclose(&fa, in[1]);
  std::string exe = HEADSCAN_EMULATED_BOARD_EXE;
  std::vector<std::string> args = {exe, "--link", link, "--run-s", "5"};
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  ::close(out[1]);
  ::close(in[0]);
  FILE* child_out = ::fdopen(out[0], "r");
  char line[512] = {};
  ASSERT_NE(std::fgets(line, sizeof line, child_out), nullptr);
  EXPECT_EQ(std::string(line), link + "\n");
  {
    auto robot = SerialRobot::open(link, fastOptions());
    robot->start(13, 16);
    RobotSamples got;
    collect(*robot, got, 0.4);
    EXPECT_GT(got.imu.size(), 15u);
    // A fault typed on its stdin reaches the stream.
    const std::string cmd = "drop 3\n";
    ASSERT_EQ(::write(in[1], cmd.data(), cmd.size()), static_cast<ssize_t>(cmd.size()));
    collect(*robot, got, 0.4);
    EXPECT_EQ(robot->stats().lost_imu + robot->stats().lost_odometry, 3u);
    robot->stop();
  }
  const std::string quit = "quit\n";
  ASSERT_EQ(::write(in[1], quit.data(), quit.size()), static_cast<ssize_t>(quit.size()));
  ::close(in[1]);
  int status = 0;
  const auto t0 = Clock::now();
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() - t0 > std::chrono::seconds(3)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      FAIL() << "headscan-emulated-board did not quit";
    }
    sleepS(0.01);
  }
  std::fclose(child_out);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST(SerialRobotSafety, EmergencyStopHaltsTheMotorsWithin100ms) {
  EmulatedBoard board(boardOptions("serial_estop"));
  auto robot = SerialRobot::open(board.devicePath(), fastOptions());
  robot->start(13, 16);
  sleepS(0.3);
  ASSERT_TRUE(board.motorsRunning());
  const auto t0 = Clock::now();
  robot->emergencyStop();
  while (board.motorsRunning() && Clock::now() - t0 < std::chrono::seconds(1))
    sleepS(0.001);
  const auto halts = board.halts();
  ASSERT_FALSE(halts.empty());
  EXPECT_EQ(halts.back().reason, "emergency-stop");
  EXPECT_LT(std::chrono::duration<double>(halts.back().at - t0).count(), 0.1);
  EXPECT_EQ(robot->status()["state"], "emergency-stopped");
}

TEST(SerialRobotSafety, BoardHaltsWhenTheHostGoesSilent) {
  auto opt = boardOptions("serial_watchdog");
  EmulatedBoard board(opt);
  SerialRobotOptions o = fastOptions();
  o.heartbeat_period_s = 1000;  // a host that hangs after the start command
  auto robot = SerialRobot::open(board.devicePath(), o);
  robot->start(13, 16);
  const auto t0 = Clock::now();
  while (board.motorsRunning() && Clock::now() - t0 < std::chrono::seconds(2))
    sleepS(0.002);
  const auto halts = board.halts();
  ASSERT_EQ(halts.size(), 1u);
  EXPECT_EQ(halts[0].reason, "watchdog");
  const double after = std::chrono::duration<double>(halts[0].at - halts[0].last_host).count();
  EXPECT_GE(after, opt.watchdog_s);
  EXPECT_LE(after, opt.watchdog_s + 0.1);
}

TEST(SerialRobotSafety, ClosingTheDriverStopsTheMotors) {
  EmulatedBoard board(boardOptions("serial_close"));
  auto robot = openSerialRobot(board.devicePath(), fastOptions());
  robot->start(13, 16);
  sleepS(0.2);
  ASSERT_TRUE(board.motorsRunning());
  const auto t0 = Clock::now();
  robot.reset();
  while (board.motorsRunning() && Clock::now() - t0 < std::chrono::seconds(1))
    sleepS(0.001);
  const auto halts = board.halts();
  ASSERT_FALSE(halts.empty());
  EXPECT_EQ(halts.back().reason, "emergency-stop");
  EXPECT_LT(std::chrono::duration<double>(halts.back().at - t0).count(), 0.1);
}

TEST(SerialRobot, FindArduinoPortsFiltersByUsbVendor) {
  namespace fs = std::filesystem;
  const fs::path root = test::scratchDir("serial_find_ports");
  const fs::path dev = root / "dev", sys = root / "sys" / "class" / "tty", usb = root / "usb";
  fs::create_directories(dev);
  fs::create_directories(sys);
  // As sysfs lays them out: an ACM port's `device` is the USB interface, one
  // level below the device's idVendor; a USB-serial adapter's is its port,
  // two levels below.
  auto usbDevice = [&](const std::string& name, const std::string& vid, int depth) {
    fs::path d = usb / name;
    fs::create_directories(d);
    std::ofstream(d / "idVendor") << vid << "\n";
    for (int i = 0; i < depth; ++i)
      d /= "sub" + std::to_string(i);
    fs::create_directories(d);
    return d;
  };
  auto port = [&](const std::string& name, const fs::path* device) {
    std::ofstream(dev / name).put('\n');  // stands for the device node
    fs::create_directories(sys / name);
    if (device) fs::create_directory_symlink(*device, sys / name / "device");
  };
  const fs::path mega = usbDevice("mega", "2341", 1), ch340 = usbDevice("ch340", "1a86", 2),
                 cp210x = usbDevice("cp210x", "10c4", 2), ftdi = usbDevice("ftdi", "0403", 2);
  port("ttyACM0", &mega);
  port("ttyUSB0", &ch340);
  port("ttyUSB1", &cp210x);  // not a vendor Arduino boards use
  port("ttyUSB2", &ftdi);
  port("ttyUSB3", nullptr);  // vendor unreadable: still a candidate
  port("ttyS0", nullptr);    // not USB
  const auto found = findArduinoPorts(dev, sys);
  const std::vector<std::string> want = {(dev / "ttyACM0").string(), (dev / "ttyUSB0").string(),
                                         (dev / "ttyUSB2").string(), (dev / "ttyUSB3").string()};
  EXPECT_EQ(found, want);
  EXPECT_TRUE(findArduinoPorts(root / "nowhere", sys).empty());
  for (const auto& p : findArduinoPorts())  // this machine's: whatever is attached
    EXPECT_TRUE(p.rfind("/dev/ttyACM", 0) == 0 || p.rfind("/dev/ttyUSB", 0) == 0) << p;
}

}  // namespace
}  // namespace headscan
