// `headscan simulate` end to end: a short table scan with its JSON result,
// a session that `Session::open` reads with ground truth, the same bytes for
// the same seed, and clear errors for bad options.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

TEST(CliSimulate, WritesASessionWithGroundTruthAndJson) {
  const auto dir = test::scratchDir("cli-simulate");
  const auto out = dir / "scan";
  const auto r = test::runCli("simulate --scene seated --frames 4 --seed 3 --out '" + out.string() +
                              "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(std::filesystem::path(j["session"].get<std::string>()), std::filesystem::absolute(out));
  EXPECT_GT(j["imu_samples"].get<int>(), 12000);  // the whole ~134 s loop at 100 Hz
  EXPECT_GT(j["visible_triangles"].get<int>(), 0);
  const Session s = Session::open(out);
  EXPECT_EQ(s.frameCount(), 4);
  EXPECT_TRUE(s.hasGroundTruth());
  EXPECT_EQ(s.manifest().scene["kind"], "seated");
  EXPECT_TRUE(std::filesystem::exists(s.groundTruthSubjectMesh()));
  EXPECT_TRUE(std::filesystem::exists(s.groundTruthVisibleMesh()));
  // The last frame closes the loop: it is taken after one full turn.
  EXPECT_GT(s.frame(3).t, j["loop_period_s"].get<double>());
  EXPECT_TRUE(r.err.find("simulate") != std::string::npos);  // progress on stderr
}

TEST(CliSimulate, SameSeedSameBytes) {
  const auto dir = test::scratchDir("cli-simulate-seed");
  for (const char* name : {"a", "b"}) {
    const auto r = test::runCli("simulate --frames 2 --seed 5 --noise kinect2 --out '" +
                                (dir / name).string() + "' -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* f : {"manifest.json", "frames.csv", "imu.csv", "odometry.csv",
                        "depth/000001.png", "groundtruth/poses.txt", "groundtruth/visible.ply"})
    EXPECT_EQ(slurp(dir / "a" / f), slurp(dir / "b" / f)) << f;
}

TEST(CliSimulate, BadOptionsAreClearErrors) {
  const auto dir = test::scratchDir("cli-simulate-bad");
  auto r = test::runCli("simulate --scene garden --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("garden"), std::string::npos) << r.err;
  r = test::runCli("simulate --noise loud --out '" + (dir / "y").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--noise"), std::string::npos) << r.err;
  r = test::runCli("simulate --subject '" + (dir / "none.ply").string() + "' --out '" +
                   (dir / "z").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("none.ply"), std::string::npos) << r.err;
  r = test::runCli("simulate --frames 1 --out '" + (dir / "w").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "w" / "frames.csv"));
}

}  // namespace
}  // namespace headscan
