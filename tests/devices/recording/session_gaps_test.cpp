// gaps.csv: the stretches of a stream a session lost, written by
// SessionWriter::addGap and read back by Session::open (docs/session-format.md).

#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "engine/session/session.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

SessionManifest smallManifest() {
  SessionManifest m;
  m.device = "test";
  m.intrinsics.width = 8;
  m.intrinsics.height = 6;
  m.intrinsics.cx = 3.5;
  m.intrinsics.cy = 2.5;
  return m;
}

TEST(SessionGaps, WrittenGapsReadBackMergedAndSorted) {
  const auto dir = test::scratchDir("session_gaps_roundtrip") / "s";
  {
    SessionWriter w(dir, smallManifest());
    w.addGap({"odometry", 12.5, 12.5, "stall"});            // reported open ...
    w.addGap({"imu", 10.25, 10.75, "crc, then sequence"});  // commas in the reason
    w.addGap({"odometry", 12.5, 13.0, "stall"});            // ... and again once resumed
    w.close();
  }
  const Session s = Session::open(dir);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
  ASSERT_EQ(s.gaps().size(), 2u);
  EXPECT_EQ(s.gaps()[0].stream, "imu");
  EXPECT_DOUBLE_EQ(s.gaps()[0].t_start, 10.25);
  EXPECT_DOUBLE_EQ(s.gaps()[0].t_end, 10.75);
  EXPECT_EQ(s.gaps()[0].reason, "crc, then sequence");
  EXPECT_EQ(s.gaps()[1].stream, "odometry");
  EXPECT_DOUBLE_EQ(s.gaps()[1].t_end, 13.0);  // the later report of the same gap wins
}

TEST(SessionGaps, SessionWithoutGapsFileHasNoGapsAndNoWarning) {
  const auto dir = test::scratchDir("session_gaps_none") / "s";
  {
    SessionWriter w(dir, smallManifest());
    w.addImu({});
    w.close();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "gaps.csv"));
  const Session s = Session::open(dir);
  EXPECT_TRUE(s.gaps().empty());
  EXPECT_TRUE(s.warnings().empty());
}

TEST(SessionGaps, WriterRefusesBadGaps) {
  const auto dir = test::scratchDir("session_gaps_bad") / "s";
  SessionWriter w(dir, smallManifest());
  EXPECT_THROW(w.addGap({"", 1, 2, "x"}), InputError);
  EXPECT_THROW(w.addGap({"imu,odometry", 1, 2, "x"}), InputError);
  EXPECT_THROW(w.addGap({"imu", 2, 1, "ends before it starts"}), InputError);
  EXPECT_THROW(w.addGap({"imu", std::nan(""), 1, "x"}), InputError);
  try {
    w.addGap({"imu", 5, 4, "x"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gaps.csv"), std::string::npos) << e.what();
  }
}

TEST(SessionGaps, BrokenLinesAreWarningsNotErrors) {
  const auto dir = test::scratchDir("session_gaps_broken") / "s";
  {
    SessionWriter w(dir, smallManifest());
    w.close();
  }
  {
    std::ofstream f(dir / "gaps.csv");
    f << "stream,t_start_s,t_end_s,reason\n"
         "imu,1,2,crc\n"
         "imu,3,x,bad number\n"
         "imu,5,4,ends first\n"
         "odometry,7,8,cut off";  // no newline: the writer was killed mid-line
  }
  const Session s = Session::open(dir);
  ASSERT_EQ(s.gaps().size(), 1u);
  EXPECT_EQ(s.gaps()[0].reason, "crc");
  int gapWarnings = 0;
  for (const std::string& w : s.warnings())
    gapWarnings += w.find("gaps.csv") != std::string::npos;
  EXPECT_EQ(gapWarnings, 3);
}

TEST(SessionGaps, WrongHeaderIsAnError) {
  const auto dir = test::scratchDir("session_gaps_header") / "s";
  {
    SessionWriter w(dir, smallManifest());
    w.close();
  }
  std::ofstream(dir / "gaps.csv") << "t,stream\n";
  EXPECT_THROW(Session::open(dir), InputError);
}

}  // namespace
}  // namespace headscan
