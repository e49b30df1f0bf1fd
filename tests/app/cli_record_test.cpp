// `headscan record` and `headscan devices` end to end through the built
// executable: a simulated scan, a recording killed with SIGKILL mid-scan that
// still opens and reconstructs, what `devices` says on this machine, and
// clear errors for bad arguments.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include "engine/session/session.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Complete data lines of frames.csv: each is an acknowledged frame.
int acknowledgedLines(const std::filesystem::path& session) {
  const std::string text = slurp(session / "frames.csv");
  int lines = 0;
  for (const char c : text)
    lines += c == '\n';
  return lines > 0 ? lines - 1 : 0;  // minus the header
}

/// The largest "N acknowledged" the recorder printed on stderr.
int lastPrintedAcknowledged(const std::string& err) {
  static const std::regex re("record: ([0-9]+) acknowledged");
  int best = -1;
  for (auto it = std::sregex_iterator(err.begin(), err.end(), re); it != std::sregex_iterator();
       ++it)
    best = std::max(best, std::stoi((*it)[1].str()));
  return best;
}

/// Starts `headscan ARGS...` in a child process with stdin on /dev/null and
/// stdout / stderr into the given files (empty: /dev/null), so a test can
/// signal it mid-scan. Returns the child's pid (-1 when fork fails).
pid_t spawnCli(const std::vector<std::string>& args, const std::filesystem::path& out_file,
               const std::filesystem::path& err_file) {
  const std::string cli = test::cliPath().string();
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(cli.c_str()));
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int null = ::open("/dev/null", O_RDWR);
  const auto sink = [null](const std::filesystem::path& f) {
    return f.empty() ? null : ::open(f.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  };
  ::dup2(null, 0);
  ::dup2(sink(out_file), 1);
  ::dup2(sink(err_file), 2);
  ::execv(cli.c_str(), argv.data());
  ::_exit(127);
}

TEST(CliRecord, SimulatedScanWithJsonResult) {
  const auto dir = test::scratchDir("cli-record-sim");
  const auto out = dir / "scan";
  const auto r = test::runCli("record --camera sim --robot sim --frames 20 --out '" + out.string() +
                              "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames_captured"], 20);
  EXPECT_EQ(j["stop_reason"], "frame limit");
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_NEAR(j["clock_offset_s"].get<double>(), -1000.25, 0.2);
  const Session s = Session::open(out);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
  EXPECT_EQ(s.frameCount(), j["frames_acknowledged"].get<int>());
  EXPECT_EQ(s.manifest().device, "sim-kinect2");
  EXPECT_GT(s.imu().size(), 0u);
  EXPECT_NE(r.err.find("acknowledged"), std::string::npos) << r.err;  // the counters
}

TEST(CliRecord, KilledMidScanKeepsEveryAcknowledgedFrameAndReconstructs) {
  const auto dir = test::scratchDir("cli-record-kill");
  const auto out = dir / "scan";
  const auto errFile = dir / "record.err";
  const pid_t pid = spawnCli(
      {"record", "--camera", "sim", "--robot", "sim", "--frames", "3000", "--out", out.string()},
      {}, errFile);
  ASSERT_GE(pid, 0);
  // Kill it once it has acknowledged a dozen frames and printed its counters.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int seen = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    seen = std::filesystem::exists(out / "frames.csv") ? acknowledgedLines(out) : 0;
    if (seen >= 12 && lastPrintedAcknowledged(slurp(errFile)) > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const int printed = lastPrintedAcknowledged(slurp(errFile));
  seen = acknowledgedLines(out);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the recorder ended before the kill: " << slurp(errFile);
  ASSERT_GE(seen, 12) << slurp(errFile);
  ASSERT_GT(printed, 0);

  const Session s = Session::open(out);  // no error ...
  EXPECT_FALSE(s.manifest().complete);
  bool warned = false;  // ... but a warning that it was not closed
  for (const std::string& w : s.warnings())
    warned = warned || w.find("not closed normally") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_GE(s.frameCount(), seen);
  EXPECT_GE(s.frameCount(), printed);
  for (int i = 0; i < s.frameCount(); ++i)
    EXPECT_EQ(s.frame(i).index, i);  // nothing missing in between
  EXPECT_GT(s.imu().size(), 0u);

  const auto mesh = dir / "mesh.ply";
  const auto rec = test::runCli("reconstruct '" + out.string() + "' --out '" + mesh.string() +
                                "' --voxel 0.004 --size 0.5 --frames 12 --json");
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  EXPECT_GT(nlohmann::json::parse(rec.out)["triangles"].get<int>(), 1000);
}

TEST(CliRecord, CtrlCStopsInOrderAndClosesTheSession) {
  const auto dir = test::scratchDir("cli-record-sigint");
  const auto out = dir / "scan";
  const auto json = dir / "record.json";
  const pid_t pid = spawnCli(
      {"record", "--camera", "sim", "--robot", "sim", "--out", out.string(), "--json"}, json, {});
  ASSERT_GE(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         !(std::filesystem::exists(out / "frames.csv") && acknowledgedLines(out) >= 3))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["stop_reason"], "interrupted");
  EXPECT_TRUE(j["complete"].get<bool>());
  const Session s = Session::open(out);
  EXPECT_TRUE(s.manifest().complete);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
  EXPECT_EQ(s.frameCount(), j["frames_acknowledged"].get<int>());
  EXPECT_GE(s.frameCount(), 3);
}

#ifdef HEADSCAN_EMULATED_BOARD_EXE
/// Waits for a child with a deadline; false when it did not end in time.
bool waitFor(pid_t pid, int& status, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(CliRecord, SerialBoardOnAPtyWithInjectedFaultsGivesGapsNotInventedSamples) {
  // The emulated board (devices/emulated_board) on a pseudo-terminal: the
  // real serial driver, the real protocol, faults typed on its stdin.
  int toBoard[2], fromBoard[2];
  ASSERT_EQ(::pipe(toBoard), 0);
  ASSERT_EQ(::pipe(fromBoard), 0);
  const pid_t board = ::fork();
  ASSERT_GE(board, 0);
  if (board == 0) {
    ::dup2(toBoard[0], 0);
    ::dup2(fromBoard[1], 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 2);
    ::close(toBoard[1]);
    ::close(fromBoard[0]);
    ::execl(HEADSCAN_EMULATED_BOARD_EXE, HEADSCAN_EMULATED_BOARD_EXE, static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(toBoard[0]);
  ::close(fromBoard[1]);
  std::string path;
  char c = 0;
  while (::read(fromBoard[0], &c, 1) == 1 && c != '\n')
    path += c;
  ASSERT_EQ(path.rfind("/dev/", 0), 0u) << "emulated board printed '" << path << "'";
  const auto send = [&](const std::string& command) {
    const std::string line = command + "\n";
    ASSERT_EQ(::write(toBoard[1], line.data(), line.size()), static_cast<ssize_t>(line.size()));
  };

  const auto dir = test::scratchDir("cli-record-board");
  const auto out = dir / "scan";
  const auto json = dir / "record.json";
  const pid_t rec = spawnCli({"record", "--camera", "sim", "--robot", path, "--seconds", "4",
                              "--out", out.string(), "--json"},
                             json, {});
  ASSERT_GE(rec, 0);
  // Faults once frames are being recorded: lost frames, then a stall.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         !(std::filesystem::exists(out / "frames.csv") && acknowledgedLines(out) >= 2))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  send("drop 30");
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  send("stall 0.6");
  int status = 0;
  const bool ended = waitFor(rec, status, 90);
  if (!ended) ::kill(rec, SIGKILL);
  send("quit");
  int boardStatus = 0;
  if (!waitFor(board, boardStatus, 10)) ::kill(board, SIGKILL);
  ::close(toBoard[1]);
  ::close(fromBoard[0]);
  ASSERT_TRUE(ended) << "headscan record did not end";
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(json);

  const auto j = nlohmann::json::parse(slurp(json));
  EXPECT_TRUE(j["complete"].get<bool>());
  const Session s = Session::open(out);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
  EXPECT_EQ(s.frameCount(), j["frames_acknowledged"].get<int>());
  EXPECT_FALSE(s.imu().empty());
  EXPECT_FALSE(s.odometry().empty());
  EXPECT_FALSE(s.manifest().robot.empty());  // the board's geometry from its Hello
  EXPECT_TRUE(std::isfinite(s.manifest().clock_offset_s));
  ASSERT_FALSE(s.gaps().empty());
  int imuGaps = 0;
  for (const GapRecord& g : s.gaps()) {
    if (g.stream != "imu") continue;
    ++imuGaps;
    for (const ImuSample& x : s.imu())
      EXPECT_FALSE(x.t > g.t_start && x.t < g.t_end) << "sample at " << x.t << " inside a gap";
  }
  EXPECT_GE(imuGaps, 1);
}
#endif

TEST(CliDevices, SaysWhatIsAttachedAndThatTheSimulatorIsAvailable) {
  const auto r = test::runCli("devices --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["simulated"]["available"].get<bool>());
  EXPECT_TRUE(j["usb"].contains("devices"));
  ASSERT_EQ(j["cameras"].size(), 2u);
  EXPECT_EQ(j["cameras"][0]["driver"], "openni2");
  EXPECT_EQ(j["cameras"][1]["driver"], "kinect2");
  const auto text = test::runCli("devices");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("The simulated camera and robot are available"), std::string::npos);
  if (!std::filesystem::exists("/dev/bus/usb")) {
    // This machine (a container): nothing can be attached, and it says so.
    EXPECT_FALSE(j["summary"]["camera_attached"].get<bool>());
    EXPECT_FALSE(j["summary"]["board_attached"].get<bool>());
    EXPECT_TRUE(j["usb"].contains("error"));
    EXPECT_NE(text.out.find("No depth camera is attached."), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("No robot board is attached."), std::string::npos) << text.out;
  }
}

TEST(CliRecord, BadArgumentsGiveClearErrors) {
  const auto dir = test::scratchDir("cli-record-bad");
  const std::string out = " --out '" + (dir / "s").string() + "'";
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"--camera realsense --robot sim" + out, "--camera: unknown camera 'realsense'"},
      {"--camera sim --robot ttyACM0" + out, "--robot: 'ttyACM0' is not a device path"},
      {"--camera sim --robot sim --rpm 13" + out, "--rpm: expected two wheel speeds"},
      {"--camera sim --robot sim --frames -3" + out, "--frames: must not be negative"},
      {"--camera sim --robot sim --queue 0" + out, "--queue: must be 1 to 10000"},
      {"--camera sim --robot /dev/headscan-no-such-board" + out, "/dev/headscan-no-such-board"},
  };
  for (const Case& c : cases) {
    const auto r = test::runCli("record " + c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "s" / "manifest.json")) << c.args;
  }
  // A used directory is refused before any device is opened.
  std::ofstream(dir / "notes.txt") << "keep me";
  const auto used = test::runCli("record --camera sim --robot sim --out '" + dir.string() + "'");
  EXPECT_EQ(used.exit_code, 1);
  EXPECT_NE(used.err.find("not an empty directory"), std::string::npos) << used.err;
  // Required options.
  EXPECT_NE(test::runCli("record --camera sim" + out).exit_code, 0);
  if (!std::filesystem::exists("/dev/bus/usb")) {
    const auto r = test::runCli("record --camera openni2 --robot none" + out);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("openni2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no OpenNI2 depth camera is attached"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace headscan
