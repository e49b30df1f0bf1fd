// A writer SIGKILLed mid-stream: every frame it acknowledged (addFrame
// returned) must be found by the reader, whole, and the reader warns
// instead of failing. The child reports acknowledgements through a pipe.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <set>
#include <thread>

#include "engine/session/session.h"
#include "tests/engine/session/session_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

constexpr int kImuSamples = 200;

/// The child: records frames forever, writing "F <index>\n" after each
/// acknowledged frame and "I\n" after it has handed over all IMU samples.
[[noreturn]] void recordUntilKilled(const std::filesystem::path& dir, int ackFd) {
  try {
    const SessionManifest m = test::testManifest();
    SessionWriter w(dir, m);
    for (int k = 0; k < kImuSamples; ++k) {
      ImuSample s;
      s.t = 0.005 * k;
      s.gyro = {0.001 * k, 0, 0};
      w.addImu(s);
    }
    if (::write(ackFd, "I\n", 2) != 2) ::_exit(3);
    for (int i = 0;; ++i) {
      const int index = w.addFrame(i / 30.0, test::patternFrame(m.intrinsics, i));
      w.addOdometry({i / 30.0, i, 2 * i});
      char line[32];
      const int n = std::snprintf(line, sizeof line, "F %d\n", index);
      if (::write(ackFd, line, static_cast<std::size_t>(n)) != n) ::_exit(3);
    }
  } catch (...) {
    ::_exit(2);
  }
}

struct KillResult {
  std::set<int> acknowledged;
  bool imuHandedOver = false;
  double secondsSinceImu = 0;
};

/// Starts the child, lets it run until `framesBeforeKill` frames are
/// acknowledged and at least `minRunS` seconds passed, then SIGKILLs it.
KillResult runAndKill(const std::filesystem::path& dir, int framesBeforeKill, double minRunS) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    recordUntilKilled(dir, fds[1]);
  }
  ::close(fds[1]);
  KillResult r;
  const auto start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point imuAt{};
  std::string pending;
  char buf[256];
  const auto consume = [&] {
    std::size_t nl;
    while ((nl = pending.find('\n')) != std::string::npos) {
      const std::string line = pending.substr(0, nl);
      pending.erase(0, nl + 1);
      if (line == "I") {
        r.imuHandedOver = true;
        imuAt = std::chrono::steady_clock::now();
      } else if (line.size() > 2 && line[0] == 'F') {
        r.acknowledged.insert(std::stoi(line.substr(2)));
      }
    }
  };
  while (true) {
    const double ran =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (static_cast<int>(r.acknowledged.size()) >= framesBeforeKill && ran >= minRunS) break;
    if (ran > 60) break;  // never hang the suite
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;  // the child died on its own: the assertions below say so
    pending.append(buf, static_cast<std::size_t>(n));
    consume();
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  // Acknowledgements the child sent before it died but we had not read yet.
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0)
    pending.append(buf, static_cast<std::size_t>(n));
  consume();
  ::close(fds[0]);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the child stopped by itself (exit status " << status << ")";
  r.secondsSinceImu =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - imuAt).count();
  return r;
}

TEST(SessionCrash, EveryAcknowledgedFrameSurvivesSigkill) {
  // Several kills at different moments, so some land inside a PNG write or
  // an index line.
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const auto dir = test::scratchDir("session_crash_" + std::to_string(trial)) / "s";
    const KillResult r = runAndKill(dir, 5 + 7 * trial, trial == 0 ? 2.5 : 0.0);
    ASSERT_FALSE(r.acknowledged.empty());

    const Session s = Session::open(dir);  // never throws for a killed writer
    EXPECT_FALSE(s.manifest().complete);
    EXPECT_TRUE(test::anyWarningContains(s, "not closed normally"));
    std::set<int> found;
    for (int i = 0; i < s.frameCount(); ++i)
      found.insert(s.frame(i).index);
    for (int a : r.acknowledged) {
      EXPECT_TRUE(found.count(a)) << "acknowledged frame " << a << " was lost";
    }
    // Frames are whole: each decodes to exactly what the child wrote.
    for (int i = 0; i < s.frameCount(); ++i) {
      const DepthImage d = s.loadDepth(i);
      EXPECT_EQ(d.data, test::patternFrame(s.manifest().intrinsics, s.frame(i).index).data);
    }
    // A frame may have been written after the last acknowledgement was read,
    // never more than one.
    EXPECT_LE(s.frameCount(), static_cast<int>(r.acknowledged.size()) + 1);
    if (trial == 0) {
      // The child handed all IMU samples over more than the flush interval
      // before it was killed and never called flush(): the flusher wrote them.
      ASSERT_TRUE(r.imuHandedOver);
      ASSERT_GT(r.secondsSinceImu, kSessionFlushIntervalS);
      EXPECT_EQ(s.imu().size(), static_cast<std::size_t>(kImuSamples));
    }
  }
}

}  // namespace
}  // namespace headscan
