// `headscan session-info`: JSON and text output for our sessions and TUM
// sequences, and a one-line error with a non-zero exit for bad input.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/session/session.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

std::filesystem::path writeSession(const std::string& name, bool close) {
  const auto dir = test::scratchDir(name) / "s";
  SessionManifest m;
  m.device = "cli-test";
  m.intrinsics.width = 32;
  m.intrinsics.height = 24;
  m.intrinsics.cx = 15.5;
  m.intrinsics.cy = 11.5;
  SessionWriter w(dir, m);
  for (int i = 0; i < 4; ++i) {
    DepthImage d = DepthImage::zeros(m.intrinsics);
    std::fill(d.data.begin(), d.data.end(), static_cast<std::uint16_t>(800 + 100 * i));
    w.addFrame(0.5 * i, d);
    w.addGroundTruthPose(i, Pose::Identity());
  }
  for (int k = 0; k < 10; ++k)
    w.addImu({0.1 * k, {}, {0, 9.81, 0}, {}});
  for (int k = 0; k < 3; ++k)
    w.addOdometry({0.2 * k, k, k});
  if (close) {
    w.close();
  } else {
    w.flush();
    // Leave it as a killed writer would: manifest still says complete: false.
    std::filesystem::copy(dir, dir.parent_path() / "copy",
                          std::filesystem::copy_options::recursive);
  }
  return close ? dir : dir.parent_path() / "copy";
}

TEST(CliSessionInfo, JsonDescribesAWrittenSession) {
  const auto dir = writeSession("cli_session_json", true);
  const auto r = test::runCli("session-info '" + dir.string() + "' --json --decode");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["width"], 32);
  EXPECT_EQ(j["height"], 24);
  EXPECT_EQ(j["imu_samples"], 10);
  EXPECT_EQ(j["odometry_samples"], 3);
  EXPECT_EQ(j["has_groundtruth"], true);
  EXPECT_EQ(j["device"], "cli-test");
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 1.5);
  EXPECT_EQ(j["complete"], true);
  EXPECT_TRUE(j["warnings"].empty());
  EXPECT_DOUBLE_EQ(j["depth_m"]["min"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(j["depth_m"]["max"].get<double>(), 1.1);
}

TEST(CliSessionInfo, UnclosedSessionIsDescribedWithAWarning) {
  const auto dir = writeSession("cli_session_unclosed", false);
  const auto r = test::runCli("session-info '" + dir.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["complete"], false);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("not closed normally"), std::string::npos);
  EXPECT_NE(r.err.find("warning:"), std::string::npos);
}

TEST(CliSessionInfo, TextModeIsReadable) {
  const auto dir = writeSession("cli_session_text", true);
  const auto r = test::runCli("session-info '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames     4 of 32 x 24"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("imu        10 samples"), std::string::npos) << r.out;
}

TEST(CliSessionInfo, TumTeddyReportsMissingListedFrames) {
  const auto dir = test::dataDir() / "rgbd" / "tum_fr3_teddy";
  if (!std::filesystem::exists(dir / "depth.txt")) FAIL() << "no real data at " << dir;
  const auto r = test::runCli("session-info '" + dir.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "tum-rgbd");
  EXPECT_EQ(j["frames"], 200);
  EXPECT_EQ(j["width"], 640);
  EXPECT_EQ(j["height"], 480);
  EXPECT_EQ(j["missing_listed_frames"], 2144);
  EXPECT_EQ(j["listed_frames"], 2344);
  EXPECT_EQ(j["has_groundtruth"], true);
  EXPECT_EQ(j["groundtruth_frames"], 196);
  EXPECT_EQ(j["depth_units_per_metre"], 5000.0);
  EXPECT_EQ(j["imu_samples"], 0);
}

TEST(CliSessionInfo, BadInputGivesOneLineAndNonZeroExit) {
  const auto root = test::scratchDir("cli_session_bad");
  const auto dir = writeSession("cli_session_bad_newer", true);
  auto j = nlohmann::json::parse(std::ifstream(dir / "manifest.json"));
  j["format_version"] = kSessionFormatVersion + 1;
  std::ofstream(dir / "manifest.json") << j.dump();
  for (const std::string& target : {dir.string(), root.string(), (root / "absent").string()}) {
    const auto r = test::runCli("session-info '" + target + "' --json");
    EXPECT_NE(r.exit_code, 0) << target;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(target), std::string::npos) << r.err;
  }
  const auto newer = test::runCli("session-info '" + dir.string() + "'");
  EXPECT_NE(newer.err.find("format version 2 is newer"), std::string::npos) << newer.err;
}

TEST(CliSessionInfo, HelpDescribesTheVerb) {
  const auto r = test::runCli("session-info --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--decode"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DIR"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace headscan
