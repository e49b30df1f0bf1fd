// The whole loop on analytic frames: tracking an orbit, garbage frames
// rejected with a reason while tracking goes on, a deliberate jump detected
// as a loss and recovered from.
#include "engine/fusion/kinect_fusion.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <memory>

#include "engine/fusion/depth_pyramid.h"
#include "synthetic_scene.h"

namespace headscan::fusion {
namespace {

FusionParams testParams() {
  FusionParams p;
  p.volume.resolution = 128;
  p.volume.voxel_size_m = 0.003;
  p.volume.truncation_m = 0.012;
  p.volume.origin_m = volumeOriginForCentre(p.volume, {0, 0, 0.1});
  return p;
}

TEST(KinectFusion, TracksAnOrbitWithoutHardwarePose) {
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  KinectFusion kf(testParams(), K);
  kf.setInitialPose(test::orbitPose(0));
  double worst_t = 0, worst_r = 0;
  for (int i = 0; i < 12; ++i) {
    const Pose truth = test::orbitPose(i * 0.03);  // 1.7 degrees (2 cm) a frame
    const FrameResult r = kf.processFrame(scene.render(K, truth), std::nullopt, i);
    EXPECT_EQ(r.record.state, TrackingState::Good) << i << ": " << r.record.reason;
    EXPECT_TRUE(r.integrated);
    worst_t = std::max(worst_t, translationDistanceBetween(r.pose, truth));
    worst_r = std::max(worst_r, rotationAngleBetween(r.pose, truth));
  }
  EXPECT_LT(worst_t, 0.002);
  EXPECT_LT(worst_r * 180 / M_PI, 0.2);
}

TEST(KinectFusion, GarbageFramesAreRejectedWithAReasonAndTrackingGoesOn) {
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  KinectFusion kf(testParams(), K);
  kf.setInitialPose(test::orbitPose(0));
  ASSERT_EQ(kf.processFrame(scene.render(K, test::orbitPose(0)), std::nullopt, 0).record.state,
            TrackingState::Good);

  DepthImage zeros = DepthImage::zeros(K);
  DepthImage saturated = DepthImage::zeros(K);
  std::fill(saturated.data.begin(), saturated.data.end(), 65535);
  DepthImage nan_intrinsics = scene.render(K, test::orbitPose(0.02));
  nan_intrinsics.intrinsics.fx = std::numeric_limits<double>::quiet_NaN();
  DepthImage wrong_size = DepthImage::zeros(CameraIntrinsics::tumFreiburg3());
  wrong_size.data.assign(wrong_size.data.size(), 1000);

  int frame = 1;
  for (const DepthImage* bad : {&zeros, &saturated, &nan_intrinsics, &wrong_size}) {
    const FrameResult r = kf.processFrame(*bad, std::nullopt, frame++);
    EXPECT_EQ(r.record.state, TrackingState::Rejected);
    EXPECT_FALSE(r.integrated);
    EXPECT_FALSE(r.record.reason.empty());
  }
  EXPECT_NE(frameRejectionReason(zeros, K, 0.02).find("every pixel is 0"), std::string::npos);
  EXPECT_NE(frameRejectionReason(saturated, K, 0.02).find("out of range"), std::string::npos);
  EXPECT_NE(frameRejectionReason(nan_intrinsics, K, 0.02).find("intrinsics"), std::string::npos);

  // Good frames again: tracking goes on from where it was.
  for (int i = 1; i <= 3; ++i) {
    const Pose truth = test::orbitPose(i * 0.02);
    const FrameResult r = kf.processFrame(scene.render(K, truth), std::nullopt, frame++);
    EXPECT_NE(r.record.state, TrackingState::Rejected);
    EXPECT_NE(r.record.state, TrackingState::Lost) << r.record.reason;
    EXPECT_LT(translationDistanceBetween(r.pose, truth), 0.002);
  }
}

TEST(KinectFusion, DeliberateJumpIsDetectedAsLossAndRecovered) {
  // The camera orbits smoothly and the hardware pose follows it; for three
  // frames the depth comes from a camera knocked away (the sensor looks
  // elsewhere); ICP must not follow, the hardware pose carries the loop, and
  // tracking resumes when the model agrees again.
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  KinectFusion kf(testParams(), K);
  std::vector<TrackingState> states;
  double worst_after = 0;
  for (int i = 0; i < 14; ++i) {
    const Pose truth = test::orbitPose(i * 0.03);
    Pose seen = truth;
    if (i >= 6 && i < 9) {
      Pose knock = Pose::Identity();
      knock.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 0.3, 0).normalized()).matrix();
      knock.translation() = Eigen::Vector3d(0.1, -0.05, 0.05);
      seen = truth * knock;
    }
    const FrameResult r = kf.processFrame(scene.render(K, seen), truth, i);
    states.push_back(r.record.state);
    if (i >= 6 && i < 9) {
      EXPECT_EQ(r.record.state, TrackingState::Lost) << "frame " << i;
      EXPECT_FALSE(r.record.reason.empty());
      EXPECT_FALSE(r.integrated) << "a lost frame must not corrupt the model";
      EXPECT_LT(translationDistanceBetween(r.pose, truth), 0.003) << "fallback: hardware pose";
    }
    if (i >= 10) worst_after = std::max(worst_after, translationDistanceBetween(r.pose, truth));
  }
  EXPECT_EQ(states[9], TrackingState::Recovered);
  for (int i = 10; i < 14; ++i)
    EXPECT_EQ(states[i], TrackingState::Good) << i;
  EXPECT_LT(worst_after, 0.002);
}

TEST(KinectFusion, HardwarePoseIsTheInitialGuessForLargeMotions) {
  // 6 cm between frames: beyond ICP's 3 cm correspondence gate from the
  // previous pose, easy from the hardware's.
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  FusionParams p = testParams();
  p.pose.icp_weight = 1.0;
  p.pose.hardware_weight = 0.0;
  KinectFusion kf(p, K);
  for (int i = 0; i < 6; ++i) {
    const Pose truth = test::orbitPose(i * 0.09);
    const FrameResult r = kf.processFrame(scene.render(K, truth), truth, i);
    EXPECT_EQ(r.record.state, TrackingState::Good) << i << ": " << r.record.reason;
    EXPECT_LT(translationDistanceBetween(r.pose, truth), 0.002) << i;
  }
}

// A near-round "head" (a ball with a small nose) on a table, orbited as the
// robot does, with the hardware pose of the simulator's faults: the IMU's
// accelerometer bias tilts its orientation by 2 degrees (settling over 4
// frames) and wheel slip makes odometry run 1 % ahead along the circle. Our default (the hardware
// motion as a prior inside ICP) must track within 3 mm; the paper's absolute 0.8 / 0.2 blend (the
// old default) is pulled towards the biased pose every frame.
struct BiasedOrbit {
  test::Scene scene;
  CameraIntrinsics K = test::testCamera();
  BiasedOrbit() {
    scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0});
    scene.spheres.push_back({{0.0, 0.0, 0.12}, 0.1});
    scene.spheres.push_back({{0.095, 0.0, 0.13}, 0.02});
  }
  static Pose truth(int i) { return test::orbitPose(i * 0.05, 0.8, 0.3); }
  // Exact at the start (the filter starts from the mount's attitude), the
  // tilt settling to the biased gravity within a few frames.
  static Pose hardware(int i) {
    Pose hw = test::orbitPose(i * 0.05 * 1.01, 0.8, 0.3);
    const double tilt = 2.0 * M_PI / 180 * std::min(1.0, i / 4.0);
    hw.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).matrix() * hw.linear();
    return hw;
  }
  // Largest camera position error over the run, metres.
  double run(const FusionParams& p, int frames, int* lost,
             const std::optional<PoseSigma>& motion_sigma = std::nullopt) const {
    KinectFusion kf(p, K);
    kf.setInitialPose(truth(0));
    double worst = 0;
    *lost = 0;
    for (int i = 0; i < frames; ++i) {
      const FrameResult r = kf.processFrame(scene.render(K, truth(i)), hardware(i), i,
                                            i > 0 ? motion_sigma : std::nullopt);
      *lost += r.record.state == TrackingState::Lost;
      worst = std::max(worst, translationDistanceBetween(r.pose, truth(i)));
    }
    return worst;
  }
};

TEST(KinectFusion, DefaultTracksANearRoundHeadDespiteABiasedHardwarePose) {
  const BiasedOrbit orbit;
  FusionParams ours = testParams();
  ours.volume.origin_m = volumeOriginForCentre(ours.volume, {0, 0, 0.12});
  int lost = 0;
  const double ours_err = orbit.run(ours, 20, &lost);
  EXPECT_EQ(lost, 0);
  EXPECT_LT(ours_err, 0.004);

  FusionParams paper = ours;
  paper.pose.prior_in_icp = false;
  paper.pose.icp_weight = 0.8;
  paper.pose.hardware_weight = 0.2;
  const double paper_err = orbit.run(paper, 20, &lost);
  EXPECT_GT(paper_err, 0.004) << "the old default met the bound: the guard would not catch it";
  std::printf("largest position error: ours %.2f mm, the paper's blend %.2f mm\n", ours_err * 1000,
              paper_err * 1000);
}

// The hardware's own motion sigmas (as reconstruct passes them from
// HardwarePoseEstimator::motionBetween) set the prior's weight: a model that
// claims this orbit's faulty hardware is exact (1 um, 0.06 millidegree a
// frame) makes ICP follow its settling 2 degree tilt and its 1 % slip (about
// 7.6 mm off after 20 frames), while
// prior_sigma_scale 0 keeps the fixed sigmas whatever the hardware says
// (within 4 mm, as the default test).
TEST(KinectFusion, HardwareMotionSigmasSetThePriorsWeight) {
  const BiasedOrbit orbit;
  FusionParams p = testParams();
  p.volume.origin_m = volumeOriginForCentre(p.volume, {0, 0, 0.12});
  PoseSigma exact;
  exact.rotation_rad = Eigen::Vector3d::Constant(1e-6);
  exact.translation_m = Eigen::Vector3d::Constant(1e-6);
  int lost = 0;
  const double exact_err = orbit.run(p, 20, &lost, exact);
  EXPECT_GT(exact_err, 0.006) << "the sigmas did not reach the prior";

  FusionParams fixed = p;
  fixed.pose.prior_sigma_scale = 0;
  const double fixed_err = orbit.run(fixed, 20, &lost, exact);
  EXPECT_EQ(lost, 0);
  EXPECT_LT(fixed_err, 0.004);
  std::printf("largest position error: sigmas claimed exact %.2f mm, fixed sigmas %.2f mm\n",
              exact_err * 1000, fixed_err * 1000);
}

// The hardware motion as ICP's only prior lets that motion's bias
// accumulate where the surface says nothing. A ball on a plane, orbited
// about its axis, is blind to the orbit itself (rotation about the axis);
// the hardware's heading is right but its odometry 1 % short (the circle
// 1 % smaller: the slip the scale calibration leaves), so every frame
// the motion prior's translation says "1 % less" while its rotation says
// "all of it", and the estimate slides along the circle. The absolute
// hardware pose as a second term (absolute_prior_scale, with the absolute
// sigmas sigmaAt gives: heading 0.3 degree, tilt 0.1, position 1 cm) bounds
// the slide (2.6 mm after 30 frames, levelling off); without it the slide
// grows every frame (7.9 mm, linear).
TEST(KinectFusion, AbsoluteHardwarePriorBoundsTheMotionPriorsDrift) {
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0});
  scene.spheres.push_back({{0.0, 0.0, 0.12}, 0.1});
  const CameraIntrinsics K = test::testCamera();
  auto truth = [](int i) { return test::orbitPose(i * 0.05, 0.8, 0.3); };
  // Odometry 1 % short with the right heading: a circle 1 % smaller
  // through the same start.
  auto hardware = [&](int i) {
    Pose hw = truth(i);
    const Eigen::Vector3d start = truth(0).translation();
    hw.translation() = start + 0.99 * (hw.translation() - start);
    return hw;
  };
  PoseSigma motion;
  motion.rotation_rad = Eigen::Vector3d::Constant(0.05 * M_PI / 180);
  motion.translation_m = Eigen::Vector3d::Constant(0.0005);
  PoseSigma absolute;
  absolute.rotation_rad = Eigen::Vector3d(0.1, 0.1, 0.3) * M_PI / 180;
  absolute.translation_m = Eigen::Vector3d(0.02, 0.02, 0.003);
  // The largest error along the orbit (the camera's position error along
  // the circle's tangent) over the run, metres.
  auto run = [&](const FusionParams& p, int frames, int* lost) {
    KinectFusion kf(p, K);
    kf.setInitialPose(truth(0));
    double worst = 0;
    *lost = 0;
    for (int i = 0; i < frames; ++i) {
      const FrameResult r =
          kf.processFrame(scene.render(K, truth(i)), hardware(i), i,
                          i > 0 ? std::optional<PoseSigma>(motion) : std::nullopt, absolute);
      *lost += r.record.state == TrackingState::Lost;
      const Eigen::Vector3d c = truth(i).translation();
      const Eigen::Vector3d tangent = Eigen::Vector3d(-c.y(), c.x(), 0).normalized();
      worst = std::max(worst, std::fabs((r.pose.translation() - c).dot(tangent)));
    }
    return worst;
  };
  FusionParams p = testParams();
  p.volume.origin_m = volumeOriginForCentre(p.volume, {0, 0, 0.12});
  FusionParams motion_only = p;
  motion_only.pose.absolute_prior_scale = 0;
  int lost = 0;
  const int frames = 30;
  const double drift = run(motion_only, frames, &lost);
  EXPECT_EQ(lost, 0);
  EXPECT_GT(drift, 0.005) << "the motion prior alone did not slide: the scene does not test it";
  const double anchored = run(p, frames, &lost);
  EXPECT_EQ(lost, 0);
  EXPECT_GT(p.pose.absolute_prior_scale, 0) << "the default has no absolute prior";
  EXPECT_LT(anchored, 0.5 * drift);
  EXPECT_LT(anchored, 0.0035);
  std::printf(
      "largest error along the orbit: motion prior only %.2f mm, with the absolute prior "
      "%.2f mm\n",
      drift * 1000, anchored * 1000);
}

// With the near-side edge rule the rim pixels (kept by the rule, dropped by
// the two-sided one) go into the volume only: the tracked depth (level 0 of
// the pyramid, the bilateral filter of the strict map) and the model raycast
// for the next ICP leave them out, so tracking sees what it saw without the
// rule.
TEST(KinectFusion, NearSideRimsAreIntegratedButNotTracked) {
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  const auto run = [&](double keep_near) {
    FusionParams p = testParams();
    p.filter.edge_keep_near = keep_near;
    auto kf = std::make_unique<KinectFusion>(p, K);
    kf->setInitialPose(test::orbitPose(0));
    for (int i = 0; i < 3; ++i) {
      const FrameResult r =
          kf->processFrame(scene.render(K, test::orbitPose(i * 0.03)), std::nullopt, i);
      EXPECT_EQ(r.record.state, TrackingState::Good) << i << ": " << r.record.reason;
    }
    return kf;
  };
  const auto with_rims = run(1.0);
  const auto without = run(0.0);
  // The last frame's rim pixels.
  DepthMap metres, near, strict;
  depthToMetres(scene.render(K, test::orbitPose(0.06)), metres);
  const FilterParams& f = with_rims->params().filter;
  removeDepthEdges(metres, static_cast<float>(f.edge_jump_per_m), near,
                   static_cast<float>(f.edge_keep_near), true,
                   static_cast<float>(f.edge_near_min_gap), &strict);
  int rims = 0, tracked = 0, modelled = 0;
  for (std::size_t i = 0; i < near.data.size(); ++i) {
    if (!(near.data[i] > 0) || strict.data[i] > 0) continue;
    ++rims;
    tracked += with_rims->pyramid().depth[0].data[i] > 0;
    modelled += isValid(with_rims->modelVertices().data[i]);
  }
  ASSERT_GT(rims, 200) << "the scene must have rims before a far background";
  EXPECT_EQ(tracked, 0);
  EXPECT_EQ(modelled, 0);
  // ... but the volume has them: more observed weight than without the rule.
  const auto totalWeight = [](const TsdfVolume& v) {
    double w = 0;
    for (int z = 0; z < v.resolution(); ++z)
      for (int y = 0; y < v.resolution(); ++y)
        for (int x = 0; x < v.resolution(); ++x)
          w += TsdfVolume::weightFrames(v.voxel(x, y, z));
    return w;
  };
  EXPECT_GT(totalWeight(with_rims->volume()), totalWeight(without->volume()) + 100.0);
}

}  // namespace
}  // namespace headscan::fusion
