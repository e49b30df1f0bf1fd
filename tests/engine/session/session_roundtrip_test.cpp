// Write a session, read it back: every frame pixel, sample and pose the
// writer was given comes back exactly, and so do the manifest's fields.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "engine/core/error.h"
#include "engine/session/session.h"
#include "tests/engine/session/session_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

using test::patternFrame;
using test::testManifest;

Pose somePose(int k) {
  const Eigen::Vector3d eye(std::cos(0.3 * k), std::sin(0.3 * k), 0.4 + 0.01 * k);
  return lookAt(eye, Eigen::Vector3d(0, 0, 0.4));
}

ImuSample someImu(int k) {
  ImuSample s;
  s.t = 0.01 * k + 1e-9;  // not a short decimal: the round trip must keep every bit
  s.gyro = {0.1 * k, -0.2 / (k + 1), std::sqrt(2.0) * k};
  s.accel = {0.05, 9.80665 + 1e-3 * k, -0.3};
  s.mag = {21.3, -4.7 * k, 43.9};
  return s;
}

TEST(SessionRoundTrip, FramesSamplesPosesAndManifestComeBackExactly) {
  const auto dir = test::scratchDir("session_roundtrip") / "s";
  const SessionManifest written = testManifest();
  {
    SessionWriter w(dir, written);
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(w.addFrame(i / 30.0, patternFrame(written.intrinsics, i)), i);
      w.addGroundTruthPose(i, somePose(i));
    }
    for (int k = 0; k < 50; ++k)
      w.addImu(someImu(k));
    for (int k = 0; k < 20; ++k)
      w.addOdometry({0.05 * k, 13 * k, -16 * k + 7});
    EXPECT_EQ(w.frameCount(), 5);
    w.close();
  }

  const Session s = Session::open(dir);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
  EXPECT_FALSE(s.isTum());
  const SessionManifest& m = s.manifest();
  EXPECT_EQ(m.format_version, kSessionFormatVersion);
  EXPECT_EQ(m.device, "test-device");
  EXPECT_EQ(m.serial, "SN-42");
  EXPECT_EQ(m.intrinsics.width, 64);
  EXPECT_EQ(m.intrinsics.height, 48);
  EXPECT_EQ(m.intrinsics.fx, 50.0);
  EXPECT_EQ(m.intrinsics.cx, 31.5);
  EXPECT_EQ(m.intrinsics.cy, 23.5);
  EXPECT_EQ(m.intrinsics.max_depth_m, written.intrinsics.max_depth_m);
  EXPECT_EQ(m.clock_offset_s, 0.0125);
  EXPECT_EQ(m.robot, written.robot);
  EXPECT_EQ(m.sensor, written.sensor);
  EXPECT_TRUE(m.complete);

  ASSERT_EQ(s.frameCount(), 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(s.frame(i).index, i);
    EXPECT_EQ(s.frame(i).t, i / 30.0);
    const DepthImage d = s.loadDepth(i);
    EXPECT_EQ(d.units_per_metre, 1000.0);
    EXPECT_EQ(d.width(), 64);
    EXPECT_EQ(d.data, patternFrame(written.intrinsics, i).data) << "frame " << i;
    const auto gt = s.groundTruthPose(i);
    ASSERT_TRUE(gt.has_value());
    EXPECT_LT((gt->matrix() - somePose(i).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_FALSE(s.groundTruthPose(5).has_value());
  EXPECT_NEAR(s.durationS(), 4 / 30.0, 1e-15);

  ASSERT_EQ(s.imu().size(), 50u);
  for (int k = 0; k < 50; ++k) {
    const ImuSample e = someImu(k);
    EXPECT_EQ(s.imu()[k].t, e.t);
    EXPECT_EQ(s.imu()[k].gyro, e.gyro);
    EXPECT_EQ(s.imu()[k].accel, e.accel);
    EXPECT_EQ(s.imu()[k].mag, e.mag);
  }
  ASSERT_EQ(s.odometry().size(), 20u);
  EXPECT_EQ(s.odometry()[19].t, 0.05 * 19);
  EXPECT_EQ(s.odometry()[19].left_ticks, 13 * 19);
  EXPECT_EQ(s.odometry()[19].right_ticks, -16 * 19 + 7);
}

TEST(SessionRoundTrip, UnclosedWriterLeavesAReadableSessionWithAWarning) {
  const auto dir = test::scratchDir("session_unclosed") / "s";
  const SessionManifest written = testManifest();
  SessionWriter w(dir, written);
  w.addFrame(0.0, patternFrame(written.intrinsics, 0));
  w.addImu(someImu(1));
  w.flush();
  // The writer is still open: a reader now sees what a crash would leave.
  const Session s = Session::open(dir);
  EXPECT_EQ(s.frameCount(), 1);
  EXPECT_EQ(s.imu().size(), 1u);
  EXPECT_FALSE(s.manifest().complete);
  EXPECT_TRUE(test::anyWarningContains(s, "not closed normally"));
}

TEST(SessionRoundTrip, UpdateManifestAndStageRecordsAreKept) {
  const auto dir = test::scratchDir("session_manifest_update") / "s";
  SessionManifest m = testManifest();
  {
    SessionWriter w(dir, m);
    m.scene = {{"subject", "procedural-bust"}, {"seed", 7}};
    w.updateManifest(m);
    EXPECT_EQ(Session::open(dir).manifest().scene, m.scene);
    w.addFrame(0.0, patternFrame(m.intrinsics, 0));
    SessionManifest bigger = m;
    bigger.intrinsics.width = 128;
    EXPECT_THROW(w.updateManifest(bigger), InputError);
    w.close();
    EXPECT_THROW(w.addFrame(1.0, patternFrame(m.intrinsics, 1)), std::logic_error);
  }
  const nlohmann::json record = {{"voxel_size_m", 0.002}, {"icp_weight", 0.8}};
  writeStageRecord(dir, "reconstruct", record);
  writeStageRecord(dir, "select", {{"mode", "bust"}});
  const Session s = Session::open(dir);
  EXPECT_EQ(s.manifest().scene["seed"], 7);
  EXPECT_EQ(s.manifest().stages["reconstruct"], record);
  EXPECT_EQ(s.manifest().stages["select"]["mode"], "bust");
  EXPECT_TRUE(s.manifest().complete);
  EXPECT_TRUE(s.warnings().empty());
}

TEST(SessionRoundTrip, EstimatedPosesAndTrackingRecordsReadBack) {
  const auto dir = test::scratchDir("session_estimates") / "s";
  const SessionManifest m = testManifest();
  {
    SessionWriter w(dir, m);
    for (int i = 0; i < 4; ++i)
      w.addFrame(i * 0.1, patternFrame(m.intrinsics, i));
  }
  std::map<int, Pose> poses;
  for (int i : {0, 1, 3})
    poses[i] = somePose(10 + i);
  writeEstimatedPoses(dir, poses);
  std::vector<TrackingRecord> records = {
      {0, TrackingState::Good, 0.0012, 0.97, ""},
      {1, TrackingState::Good, 0.0015, 0.95, ""},
      {2, TrackingState::Lost, 0.031, 0.12, "inliers 12 %, below 30 %, residual 31 mm"},
      {3, TrackingState::Recovered, 0.002, 0.9, "relocalised\nfrom IMU prior"},
  };
  writeTrackingRecords(dir, records);

  const Session s = Session::open(dir);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();
  ASSERT_EQ(s.estimatedPoses().size(), 3u);
  EXPECT_FALSE(s.estimatedPose(2).has_value());
  EXPECT_LT((s.estimatedPose(3)->matrix() - somePose(13).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  ASSERT_EQ(s.tracking().size(), 4u);
  EXPECT_EQ(s.tracking()[2].state, TrackingState::Lost);
  EXPECT_EQ(s.tracking()[2].icp_residual_m, 0.031);
  EXPECT_EQ(s.tracking()[2].inlier_ratio, 0.12);
  EXPECT_EQ(s.tracking()[2].reason, "inliers 12 %, below 30 %, residual 31 mm");  // commas kept
  EXPECT_EQ(s.tracking()[3].state, TrackingState::Recovered);
  EXPECT_EQ(s.tracking()[3].reason, "relocalised from IMU prior");  // one line per record

  // Replaced whole, not appended.
  writeEstimatedPoses(dir, {{1, somePose(1)}});
  EXPECT_EQ(Session::open(dir).estimatedPoses().size(), 1u);
}

TEST(SessionWriterChecks, RefusesBadDirectoriesFramesAndSamples) {
  const auto root = test::scratchDir("session_writer_checks");
  const SessionManifest m = testManifest();
  std::ofstream(root / "occupied.txt") << "x";
  try {
    SessionWriter w(root, m);
    FAIL() << "a non-empty directory was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::containsText(e.what(), "not empty")) << e.what();
  }
  EXPECT_THROW(SessionWriter(root / "occupied.txt", m), InputError);

  SessionManifest bad = m;
  bad.intrinsics.fx = -3;
  try {
    SessionWriter w(root / "bad", bad);
    FAIL() << "invalid intrinsics were accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::containsText(e.what(), "intrinsics")) << e.what();
  }

  SessionWriter w(root / "s", m);
  CameraIntrinsics other = m.intrinsics;
  other.width = 32;
  EXPECT_THROW(w.addFrame(0.0, patternFrame(other, 0)), InputError);
  DepthImage tum = patternFrame(m.intrinsics, 0);
  tum.units_per_metre = 5000;
  EXPECT_THROW(w.addFrame(0.0, tum), InputError);
  EXPECT_THROW(w.addFrame(std::nan(""), patternFrame(m.intrinsics, 0)), InputError);
  ImuSample nanImu;
  nanImu.gyro.x() = std::nan("");
  EXPECT_THROW(w.addImu(nanImu), InputError);
  EXPECT_EQ(w.frameCount(), 0);
}

TEST(SessionRoundTrip, SamplesAreOnDiskWithinTheFlushIntervalWithoutFlush) {
  const auto dir = test::scratchDir("session_flush_interval") / "s";
  SessionWriter w(dir, testManifest());
  w.addImu(someImu(3));
  w.addOdometry({0.5, 1, 2});
  // No flush(): the background flusher must write them within the interval.
  std::this_thread::sleep_for(std::chrono::duration<double>(kSessionFlushIntervalS * 1.6));
  const Session s = Session::open(dir);
  EXPECT_EQ(s.imu().size(), 1u);
  EXPECT_EQ(s.odometry().size(), 1u);
}

}  // namespace
}  // namespace headscan
