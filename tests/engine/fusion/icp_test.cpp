// ICP recovers a known motion between two analytic frames.
#include "engine/fusion/icp.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "engine/fusion/depth_pyramid.h"
#include "synthetic_scene.h"

namespace headscan::fusion {
namespace {

// Model maps of frame A in the world frame, as the raycast would give them.
void worldMaps(const DepthPyramid& p, const Pose& T, PointMap& V, PointMap& N) {
  V = p.vertices[0];
  N = p.normals[0];
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (std::size_t i = 0; i < V.data.size(); ++i) {
    if (isValid(V.data[i])) V.data[i] = R * V.data[i] + t;
    if (isValid(N.data[i])) N.data[i] = R * N.data[i];
  }
}

void buildPyramid(const DepthImage& img, const FusionParams& params, DepthPyramid& pyr) {
  DepthMap raw;
  depthToMetres(img, raw);
  bilateralFilter(raw, params.filter, pyr.depth[0]);
  pyr.build(img.intrinsics, params.icp.levels, static_cast<float>(params.filter.sigma_depth_m));
}

// Two frames of the tabletop rendered from A and B, and the model seen
// from A (its vertex and normal maps in the world).
struct TwoFrames {
  DepthPyramid pa, pb;
  PointMap MV, MN;
  ModelView model;
  TwoFrames(const CameraIntrinsics& K, const Pose& A, const Pose& B, const FusionParams& params) {
    const test::Scene scene = test::tabletop();
    buildPyramid(scene.render(K, A), params, pa);
    buildPyramid(scene.render(K, B), params, pb);
    worldMaps(pa, A, MV, MN);
    model = ModelView{&MV, &MN, PinholeF::from(K), A};
  }
  TwoFrames(const TwoFrames&) = delete;  // the model points into this object
  TwoFrames& operator=(const TwoFrames&) = delete;
};

TEST(IcpSums, VectorisedRowSumsGiveTheSameBitsAsTheScalarLoop) {
  // A frame moved against the model (some points rejected, some weighted
  // by Huber): every sum, count and the error the same bits either way.
  const CameraIntrinsics K = test::testCamera();
  const Pose A = test::orbitPose(0.3), B = test::orbitPose(0.34);
  const TwoFrames f(K, A, B, FusionParams{});
  const DepthPyramid& pb = f.pb;
  const ModelView& model = f.model;
  // One thread: TBB's reduction adds the rows' double totals in an order
  // that depends on work stealing, which alone can change the last bits.
  tbb::task_arena one_thread(1);
  for (int stride : {1, 2}) {
    PointToPlaneSums fast, plain;
    one_thread.execute([&] {
      fast = pointToPlaneSums(pb.vertices[0], pb.normals[0], stride, model, A, 0.03f, 0.866f,
                              0.002f, true);
      plain = pointToPlaneSums(pb.vertices[0], pb.normals[0], stride, model, A, 0.03f, 0.866f,
                               0.002f, false);
    });
    EXPECT_EQ(std::memcmp(fast.ata, plain.ata, sizeof(plain.ata)), 0) << "stride " << stride;
    EXPECT_EQ(std::memcmp(fast.atb, plain.atb, sizeof(plain.atb)), 0) << "stride " << stride;
    EXPECT_EQ(std::memcmp(&fast.err, &plain.err, sizeof(plain.err)), 0);
    EXPECT_EQ(fast.count, plain.count);
    EXPECT_EQ(fast.valid, plain.valid);
    EXPECT_GT(plain.count, 1000);
    EXPECT_LT(plain.count, plain.valid) << "the motion must leave some points rejected";
    EXPECT_GT(plain.ata[0], 0.0);
  }
}

struct Motion {
  Eigen::Vector3d axis;
  double angle_deg;
  Eigen::Vector3d translation;
};

class IcpMotion : public ::testing::TestWithParam<Motion> {};

TEST_P(IcpMotion, RecoversKnownMotionWithinHalfMillimetreAndTenthDegree) {
  const CameraIntrinsics K = test::testCamera();
  const Pose A = test::orbitPose(0.3);
  const Motion m = GetParam();
  Pose delta = Pose::Identity();
  delta.linear() = Eigen::AngleAxisd(m.angle_deg * M_PI / 180, m.axis.normalized()).matrix();
  delta.translation() = m.translation;
  const Pose B = A * delta;  // the camera moved by `delta` in its own frame

  FusionParams params;
  params.icp.iterations[0] = 10;
  params.icp.iterations[1] = 10;
  params.icp.iterations[2] = 10;
  const TwoFrames f(K, A, B, params);

  const IcpResult r = alignFrameToModel(f.pb, f.model, A, params.icp);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(translationDistanceBetween(r.pose, B), 0.0005)
      << "started " << translationDistanceBetween(A, B) * 1000 << " mm away";
  EXPECT_LT(rotationAngleBetween(r.pose, B) * 180 / M_PI, 0.1);
  EXPECT_GT(r.inlier_ratio, 0.8);
  EXPECT_LT(r.rms_residual_m, 0.001);
}

INSTANTIATE_TEST_SUITE_P(
    Motions, IcpMotion,
    ::testing::Values(Motion{Eigen::Vector3d::UnitY(), 2.0, {0.01, 0.0, 0.0}},
                      Motion{Eigen::Vector3d(1, 1, 0), 3.0, {-0.005, 0.008, 0.012}},
                      Motion{Eigen::Vector3d(0.2, -1, 0.4), 1.0, {0.02, -0.01, 0.0}}));

// MAP ICP weighs each world axis of the prior by its own sigma. The prior is
// 5 mm off the truth along world x and along z; with a 1 um sigma on z and
// 1 m on x (one solve), z stays at the prior's and x is set by the data;
// with 1 m on both, the data set both (the truth).
TEST(Icp, PriorWeighsEachAxisByItsOwnSigma) {
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  const Pose truth = test::orbitPose(0.3);
  FusionParams params;
  for (int& it : params.icp.iterations)
    it = 10;
  DepthPyramid frame;
  buildPyramid(scene.render(K, truth), params, frame);
  PointMap MV, MN;
  worldMaps(frame, truth, MV, MN);
  const ModelView model{&MV, &MN, PinholeF::from(K), truth};

  IcpPrior prior;
  prior.pose = truth;
  prior.pose.translation() += Eigen::Vector3d(0.005, 0.0, 0.005);
  prior.sigma_rotation_rad = Eigen::Vector3d::Constant(1.0);
  prior.sigma_translation_m = Eigen::Vector3d(1.0, 1.0, 1e-6);
  const IcpResult tight = alignFrameToModel(frame, model, prior.pose, params.icp, &prior);
  ASSERT_TRUE(tight.solved);
  const Eigen::Vector3d t_tight = tight.pose.translation() - truth.translation();
  EXPECT_NEAR(t_tight.z(), 0.005, 0.0005) << "a 1 um sigma on z must hold the prior's height";
  // x is the data's: held at the wrong height, the surface is best met a few
  // millimetres along x from the prior's 5 mm (the prior would keep it there).
  EXPECT_GT(std::fabs(t_tight.x() - 0.005), 0.003) << "a 1 m sigma on x must leave x to the data";

  prior.sigma_translation_m.z() = 1.0;
  const IcpResult loose = alignFrameToModel(frame, model, prior.pose, params.icp, &prior);
  ASSERT_TRUE(loose.solved);
  EXPECT_LT(translationDistanceBetween(loose.pose, truth), 0.0005);
  std::printf("tight z: offset (%.2f, %.2f, %.2f) mm; loose: %.3f mm\n", t_tight.x() * 1000,
              t_tight.y() * 1000, t_tight.z() * 1000,
              translationDistanceBetween(loose.pose, truth) * 1000);
}

TEST(Icp, FailsCleanlyWithoutCorrespondences) {
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  FusionParams params;
  DepthPyramid pa;
  buildPyramid(scene.render(K, test::orbitPose(0.0)), params, pa);
  PointMap MV, MN;
  MV.resize(K.width, K.height);
  MN.resize(K.width, K.height);
  std::fill(MV.data.begin(), MV.data.end(), invalidPoint());
  std::fill(MN.data.begin(), MN.data.end(), invalidPoint());
  const ModelView model{&MV, &MN, PinholeF::from(K), test::orbitPose(0.0)};
  const IcpResult r = alignFrameToModel(pa, model, test::orbitPose(0.0), params.icp);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.inliers, 0);
  EXPECT_TRUE(r.pose.isApprox(test::orbitPose(0.0)));
}

}  // namespace
}  // namespace headscan::fusion
