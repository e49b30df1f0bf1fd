// `headscan reconstruct` on the real TUM fr3/teddy frames through the built
// executable: the shared data stays untouched (the records go beside the
// mesh), the ATE against the motion capture is printed, and bad options are
// named; on a simulated session the accuracy is printed per direction.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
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

TEST(CliReconstruct, SimulatedSessionPrintsEachDirectionOfTheAccuracy) {
  const fs::path dir = test::scratchDir("cli_reconstruct_sim");
  const fs::path session = dir / "session";
  const test::CommandResult sim = test::runCli(
      "simulate --scene table --frames 12 --seed 3 --out '" + session.string() + "' -q");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const test::CommandResult r = test::runCli("reconstruct '" + session.string() + "' --out '" +
                                             (dir / "bust.ply").string() + "' --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = nlohmann::json::parse(r.out).at("accuracy_mm");
  const double to_truth = a.at("reconstruction_to_truth").at("max").get<double>();
  const double to_rec = a.at("truth_to_reconstruction").at("max").get<double>();
  // The two-sided max is the larger direction's; the two-sided mean lies
  // between the directions' means (it weighs them by their samples).
  EXPECT_DOUBLE_EQ(a.at("max").get<double>(), std::max(to_truth, to_rec));
  const double m1 = a.at("reconstruction_to_truth").at("mean").get<double>();
  const double m2 = a.at("truth_to_reconstruction").at("mean").get<double>();
  EXPECT_GE(a.at("mean").get<double>(), std::min(m1, m2) - 1e-9);
  EXPECT_LE(a.at("mean").get<double>(), std::max(m1, m2) + 1e-9);
  EXPECT_GT(m1, 0.0);
  // Twelve frames round the loop leave most of the seen surface unfused:
  // what is missing dominates, and its worst point lies on the bust.
  EXPECT_GT(m2, m1);
  const auto& w = a.at("worst_point_m");
  ASSERT_EQ(w.size(), 3u);
  EXPECT_LT(std::hypot(w[0].get<double>(), w[1].get<double>()), 0.3);
  EXPECT_GT(w[2].get<double>(), 0.7);
}

TEST(CliReconstruct, RecordedParametersAreTheBaseUnlessDefaultsIsGiven) {
  const fs::path dir = test::scratchDir("cli_reconstruct_recorded");
  const fs::path session = dir / "session";
  ASSERT_EQ(
      test::runCli("simulate --scene table --frames 6 --seed 4 --out '" + session.string() + "' -q")
          .exit_code,
      0);
  auto reconstruct = [&](const std::string& options) {
    const test::CommandResult r = test::runCli("reconstruct '" + session.string() + "' --out '" +
                                               (dir / "bust.ply").string() + "' " + options);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r;
  };
  auto recordedFill = [&] {
    std::ifstream f(session / "manifest.json");
    return nlohmann::json::parse(f)
        .at("stages")
        .at("reconstruct")
        .at("params")
        .at("fill")
        .at("max_hole_m")
        .get<double>();
  };
  // A first run with the fill off records it ...
  EXPECT_EQ(nlohmann::json::parse(reconstruct("--fill-holes 0 --json -q").out)["params_from"],
            "defaults");
  EXPECT_EQ(recordedFill(), 0.0);
  // ... and the next run starts from it, and says so.
  const test::CommandResult again = reconstruct("--json -q");
  EXPECT_EQ(nlohmann::json::parse(again.out)["params_from"], "session");
  EXPECT_EQ(recordedFill(), 0.0);
  EXPECT_NE(reconstruct("").out.find("parameters: the session's"), std::string::npos);
  // --defaults starts from the built-in parameters again.
  EXPECT_EQ(nlohmann::json::parse(reconstruct("--defaults --json -q").out)["params_from"],
            "defaults");
  EXPECT_DOUBLE_EQ(recordedFill(), 0.12);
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
