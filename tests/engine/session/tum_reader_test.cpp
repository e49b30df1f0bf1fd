// TUM RGB-D sequences as sessions: a synthetic sequence with known times
// (association threshold and nearest choice), and the real freiburg3 teddy
// sequence in ../shared/data (200 of 2,344 listed frames present).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "engine/core/error.h"
#include "engine/io/png16.h"
#include "engine/session/session.h"
#include "tests/engine/session/session_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

std::filesystem::path teddy() {
  return test::dataDir() / "rgbd" / "tum_fr3_teddy";
}

void writeTumFrame(const std::filesystem::path& file, std::uint16_t value) {
  writePng16(file, {640, 480, std::vector<std::uint16_t>(640 * 480, value)}, false);
}

TEST(TumReader, SyntheticSequenceAssociatesNearestPoseWithinTheLimit) {
  const auto dir = test::scratchDir("tum_synthetic");
  std::filesystem::create_directory(dir / "depth");
  writeTumFrame(dir / "depth/1.000000.png", 5000);   // 1 m
  writeTumFrame(dir / "depth/2.000000.png", 10000);  // 2 m
  writeTumFrame(dir / "depth/3.000000.png", 7500);
  std::ofstream(dir / "depth.txt") << "# depth maps\n# timestamp filename\n"
                                   << "1.000000 depth/1.000000.png\n"
                                   << "1.500000 depth/1.500000.png\n"  // listed, not present
                                   << "2.000000 depth/2.000000.png\n"
                                   << "3.000000 depth/3.000000.png\n";
  // Frame 1.0: poses at 0.995 and 1.012, nearest is 0.995. Frame 2.0: the
  // nearest pose is 0.021 s away, beyond the 0.02 s limit. Frame 3.0: exact.
  std::ofstream(dir / "groundtruth.txt") << "# timestamp tx ty tz qx qy qz qw\n"
                                         << "1.012 9 9 9 0 0 0 1\n"
                                         << "0.995 1 2 3 0 0 0.7071068 0.7071068\n"
                                         << "1.979 5 5 5 0 0 0 1\n"
                                         << "3.000 -1 0 0.5 1 0 0 0\n";
  const Session s = Session::open(dir);
  EXPECT_TRUE(s.isTum());
  EXPECT_EQ(s.manifest().depth_units_per_metre, 5000.0);
  EXPECT_EQ(s.manifest().intrinsics.fx, CameraIntrinsics::tumFreiburg3().fx);
  ASSERT_EQ(s.frameCount(), 3);
  ASSERT_EQ(s.missingListedFrames().size(), 1u);
  EXPECT_EQ(s.missingListedFrames()[0], "depth/1.500000.png");
  EXPECT_TRUE(test::anyWarningContains(s, "1 of 4 listed frames are not present"));

  const auto p0 = s.groundTruthPose(0);
  ASSERT_TRUE(p0.has_value());
  EXPECT_NEAR((p0->translation() - Eigen::Vector3d(1, 2, 3)).norm(), 0, 1e-12);
  // 90 degrees about z: the camera's x axis maps to world y.
  EXPECT_NEAR((p0->linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-6);
  EXPECT_FALSE(s.groundTruthPose(1).has_value());
  EXPECT_TRUE(test::anyWarningContains(s, "1 of 3 frames have no ground-truth pose within 0.02 s"));
  EXPECT_NEAR(s.groundTruthPose(2)->translation().x(), -1, 1e-12);

  const DepthImage d = s.loadDepth(1);
  EXPECT_DOUBLE_EQ(d.metres(320, 240), 2.0);
}

TEST(TumReader, BrokenListingLinesAreWarnings) {
  const auto dir = test::scratchDir("tum_broken_listing");
  std::filesystem::create_directory(dir / "depth");
  writeTumFrame(dir / "depth/1.png", 5000);
  std::ofstream(dir / "depth.txt") << "1.0 depth/1.png\nhello\n2.0 ../../etc/passwd\n";
  const Session s = Session::open(dir);
  EXPECT_EQ(s.frameCount(), 1);
  EXPECT_TRUE(test::anyWarningContains(s, "depth.txt:2: expected 'timestamp filename'"));
  EXPECT_TRUE(test::anyWarningContains(s, "is not a path inside the sequence"));
  EXPECT_FALSE(s.hasGroundTruth());
}

class TumTeddy : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(teddy() / "depth.txt"))
      FAIL() << "real data not found at " << teddy();
  }
};

TEST_F(TumTeddy, PresentsThe200PresentFramesAndReportsTheMissingOnes) {
  const Session s = Session::open(teddy());
  EXPECT_TRUE(s.isTum());
  EXPECT_EQ(s.manifest().device, "tum-rgbd");
  ASSERT_EQ(s.frameCount(), 200);
  EXPECT_EQ(s.manifest().intrinsics.width, 640);
  EXPECT_EQ(s.manifest().intrinsics.height, 480);
  EXPECT_EQ(s.missingListedFrames().size(), 2344u - 200u);
  // One summarising warning for the missing frames, not two thousand.
  const auto missingWarnings =
      std::count_if(s.warnings().begin(), s.warnings().end(), [](const std::string& w) {
        return w.find("listed frames are not present") != std::string::npos;
      });
  EXPECT_EQ(missingWarnings, 1);
  EXPECT_TRUE(test::anyWarningContains(s, "2144 of 2344 listed frames are not present"));
  EXPECT_LT(s.warnings().size(), 5u);
  // Frames are in time order; the sequence spans about 6.9 s.
  for (int i = 1; i < s.frameCount(); ++i)
    EXPECT_LT(s.frame(i - 1).t, s.frame(i).t);
  EXPECT_NEAR(s.durationS(), 1341841880.138866 - 1341841873.273820, 1e-5);
}

TEST_F(TumTeddy, GroundTruthMatchesAHandPickedLine) {
  const Session s = Session::open(teddy());
  // groundtruth.txt starts at 1341841873.4151, after the first 4 present
  // frames (0.14 s earlier and more): those have none, all others do.
  EXPECT_EQ(s.groundTruthPoses().size(), 196u);
  EXPECT_FALSE(s.groundTruthPose(0).has_value());
  EXPECT_TRUE(test::anyWarningContains(s, "4 of 200 frames have no ground-truth pose"));

  // Frame depth/1341841874.917785.png; groundtruth.txt's nearest line (by hand):
  // "1341841874.9152 -1.5061 0.7050 1.5132 -0.0056 0.8447 -0.5347 -0.0209"
  // (0.0026 s away; the next, 1341841874.9251, is 0.0073 s away).
  int index = -1;
  for (int i = 0; i < s.frameCount(); ++i) {
    if (s.frame(i).file == "depth/1341841874.917785.png") index = i;
  }
  ASSERT_GE(index, 0);
  EXPECT_NEAR(s.frame(index).t, 1341841874.917785, 1e-6);
  const auto pose = s.groundTruthPose(index);
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR((pose->translation() - Eigen::Vector3d(-1.5061, 0.7050, 1.5132)).norm(), 0, 1e-9);
  const Eigen::Quaterniond expected =
      Eigen::Quaterniond(-0.0209, -0.0056, 0.8447, -0.5347).normalized();
  EXPECT_LT(Eigen::Quaterniond(pose->linear()).angularDistance(expected), 1e-6);
}

TEST_F(TumTeddy, DepthIsInPlausibleMetres) {
  const Session s = Session::open(teddy());
  for (int i : {0, 99, 199}) {
    const DepthImage d = s.loadDepth(i);
    ASSERT_EQ(d.width(), 640);
    ASSERT_EQ(d.height(), 480);
    EXPECT_EQ(d.units_per_metre, 5000.0);
    std::vector<double> metres;
    for (int v = 0; v < d.height(); ++v) {
      for (int u = 0; u < d.width(); ++u) {
        if (d.at(u, v) != 0) metres.push_back(d.metres(u, v));
      }
    }
    // A teddy on a box, about 1 to 2 m away, in front of a hall whose far
    // side fills much of the view; a Kinect measures 0.3 to about 8 m. Read
    // at the wrong scale (1000 per metre) the median would be 5x larger.
    EXPECT_GT(metres.size(), d.data.size() / 2) << "frame " << i;
    std::sort(metres.begin(), metres.end());
    const double median = metres[metres.size() / 2];
    const double p05 = metres[metres.size() / 20];
    EXPECT_GT(p05, 0.3) << "frame " << i;
    EXPECT_LT(p05, 2.5) << "frame " << i;
    EXPECT_GT(median, 0.5) << "frame " << i;
    EXPECT_LT(median, 6.0) << "frame " << i;
    EXPECT_LT(metres.back(), 10.0) << "frame " << i;
  }
}

}  // namespace
}  // namespace headscan
