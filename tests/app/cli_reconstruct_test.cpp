// `headscan reconstruct` on the real TUM fr3/teddy frames through the built
// executable: the shared data stays untouched (the records go beside the
// mesh), the ATE against the motion capture is printed, and bad options are
// named.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace headscan {
namespace {

namespace fs = std::filesystem;

TEST(CliReconstruct, TumSequenceWritesRecordsBesideTheMeshAndPrintsTheAte) {
  const fs::path tum = test::dataDir() / "rgbd" / "tum_fr3_teddy";
  ASSERT_TRUE(fs::is_directory(tum)) << tum;
  const auto before = fs::last_write_time(tum);
  const fs::path dir = test::scratchDir("cli_reconstruct_tum");
  const fs::path mesh = dir / "teddy.ply";
  const test::CommandResult r =
      test::runCli("reconstruct '" + tum.string() + "' --out '" + mesh.string() +
                   "' --frames 8 --voxel 0.006 --size 0.768 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"].get<int>(), 8);
  EXPECT_EQ(j["tracking_lost_frames"].get<int>(), 0);
  ASSERT_TRUE(j.contains("ate_rmse_m"));
  // Eight frames (a quarter of a second) tracked: millimetres, not centimetres.
  EXPECT_LT(j["ate_rmse_m"].get<double>(), 0.01);
  EXPECT_TRUE(fs::is_regular_file(mesh));
  EXPECT_TRUE(fs::is_regular_file(dir / "teddy_reconstruct" / "estimated" / "poses.txt"));
  EXPECT_TRUE(fs::is_regular_file(dir / "teddy_reconstruct" / "estimated" / "tracking.csv"));
  EXPECT_TRUE(fs::is_regular_file(dir / "teddy_reconstruct" / "reconstruct.json"));
  EXPECT_FALSE(fs::exists(tum / "estimated"));
  EXPECT_EQ(fs::last_write_time(tum), before);
}

TEST(CliReconstruct, BadPoseWeightsAreNamed) {
  const fs::path tum = test::dataDir() / "rgbd" / "tum_fr3_teddy";
  const fs::path dir = test::scratchDir("cli_reconstruct_bad");
  const test::CommandResult r = test::runCli("reconstruct '" + tum.string() + "' --out '" +
                                             (dir / "x.ply").string() + "' --pose-weights 0.8 -q");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--pose-weights"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace headscan
