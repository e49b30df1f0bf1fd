// The TSDF of analytic surfaces is right within a voxel; the raycast finds them.
#include "engine/fusion/tsdf_volume.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/kinect_fusion.h"
#include "synthetic_scene.h"

namespace headscan::fusion {
namespace {

VolumeParams smallVolume(const Eigen::Vector3d& centre, int res = 128, double voxel = 0.003) {
  VolumeParams v;
  v.resolution = res;
  v.voxel_size_m = voxel;
  v.truncation_m = 4 * voxel;
  v.origin_m = volumeOriginForCentre(v, centre);
  return v;
}

void integrateView(TsdfVolume& vol, const test::Scene& scene, const CameraIntrinsics& K,
                   const Pose& T) {
  DepthMap d;
  depthToMetres(scene.render(K, T), d);
  vol.integrate(d, PinholeF::from(K), T);
}

TEST(TsdfVolume, RejectsAnUnplacedVolume) {
  VolumeParams v;  // origin NaN
  EXPECT_THROW(TsdfVolume{v}, InputError);
  v = smallVolume(Eigen::Vector3d::Zero());
  v.resolution = 100;  // not a multiple of the brick
  EXPECT_THROW(TsdfVolume{v}, InputError);
}

TEST(TsdfVolume, PlaneFacingTheCameraIsRightWithinAVoxel) {
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.6});
  const CameraIntrinsics K = test::testCamera();
  TsdfVolume vol(smallVolume({0, 0, 0.6}));
  integrateView(vol, scene, K, Pose::Identity());

  const float vs = vol.voxelSize(), mu = vol.truncation();
  int checked = 0, behind_observed = 0;
  for (int z = 0; z < vol.resolution(); ++z)
    for (int y = 0; y < vol.resolution(); y += 7)
      for (int x = 0; x < vol.resolution(); x += 7) {
        const Voxel& vx = vol.voxel(x, y, z);
        const Eigen::Vector3f p = vol.origin() + vs * Eigen::Vector3f(x, y, z);
        const float sdf = 0.6f - p.z();
        if (vx.weight == 0) continue;
        if (sdf < -mu - vs) ++behind_observed;
        if (std::fabs(sdf) > mu) continue;  // clipped part: only the sign matters
        EXPECT_NEAR(decodeTsdf(vx.tsdf) * mu, sdf, vs) << x << " " << y << " " << z;
        ++checked;
      }
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(behind_observed, 0) << "voxels far behind the surface must stay unobserved";
  // Only bricks near the surface were visited: a band, not the volume.
  const int total = (vol.resolution() / TsdfVolume::kBrick) *
                    (vol.resolution() / TsdfVolume::kBrick) *
                    (vol.resolution() / TsdfVolume::kBrick);
  EXPECT_LT(vol.lastIntegratedBricks(), total / 5);
  EXPECT_GT(vol.lastIntegratedBricks(), 0);
}

TEST(TsdfVolume, TiltedPlaneRaycastLiesOnThePlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.4, -0.3, -1).normalized();
  test::Scene scene;
  scene.planes.push_back({n, n.dot(Eigen::Vector3d(0, 0, 0.7))});
  const CameraIntrinsics K = test::testCamera();
  TsdfVolume vol(smallVolume({0, 0, 0.7}));
  integrateView(vol, scene, K, Pose::Identity());
  PointMap V, N;
  vol.raycast(Pose::Identity(), PinholeF::from(K), nullptr, V, N);
  int hits = 0;
  for (std::size_t i = 0; i < V.data.size(); ++i) {
    if (!isValid(V.data[i])) continue;
    ++hits;
    EXPECT_NEAR(n.dot(V.data[i].cast<double>()), scene.planes[0].offset, vol.voxelSize());
    // The model's normals face the camera, as n does.
    EXPECT_GT(N.data[i].cast<double>().dot(n), 0.99);
  }
  EXPECT_GT(hits, 20000);
}

TEST(TsdfVolume, SphereFromEightViewsIsRightWithinAVoxel) {
  test::Scene scene;
  const Eigen::Vector3d c(0, 0, 0.1);
  const double r = 0.1;
  scene.spheres.push_back({c, r});
  const CameraIntrinsics K = test::testCamera();
  TsdfVolume vol(smallVolume(c));
  for (int i = 0; i < 8; ++i) {
    const double a = i * M_PI / 4;
    integrateView(vol, scene, K,
                  lookAt(c + Eigen::Vector3d(0.6 * std::cos(a), 0.6 * std::sin(a), 0.3), c));
  }
  // Zero crossings along radial lines, for directions on a Fibonacci sphere.
  const double vs = vol.voxelSize(), mu = vol.truncation();
  int checked = 0;
  const int kDirs = 400;
  for (int k = 0; k < kDirs; ++k) {
    const double zc = 1 - 2 * (k + 0.5) / kDirs;
    const double phi = k * M_PI * (3 - std::sqrt(5.0));
    const Eigen::Vector3d dir(std::sqrt(1 - zc * zc) * std::cos(phi),
                              std::sqrt(1 - zc * zc) * std::sin(phi), zc);
    double prev_f = 0, prev_s = 0;
    bool have = false, found = false;
    for (double s = r - 0.8 * mu; s <= r + 0.8 * mu; s += 0.2 * vs) {
      float f;
      if (!vol.sample((c + s * dir).cast<float>(), f)) {
        have = false;
        continue;
      }
      if (have && prev_f < 0 && f >= 0) {
        const double s0 = refineZeroCrossing(
            static_cast<float>(prev_s), -static_cast<float>(prev_f), static_cast<float>(s), -f);
        EXPECT_NEAR(s0, r, vs) << "direction " << dir.transpose();
        found = true;
        break;
      }
      prev_f = f;
      prev_s = s;
      have = true;
    }
    checked += found;
  }
  // The views see the sphere from above its equator: most of it is observed.
  EXPECT_GT(checked, kDirs / 2);

  // A new view between the integrated ones: the raycast lies on the sphere.
  const Pose T = lookAt(c + Eigen::Vector3d(0.6 * std::cos(0.4), 0.6 * std::sin(0.4), 0.3), c);
  PointMap V, N;
  vol.raycast(T, PinholeF::from(K), nullptr, V, N);
  int hits = 0, good_normals = 0;
  for (std::size_t i = 0; i < V.data.size(); ++i) {
    if (!isValid(V.data[i])) continue;
    const Eigen::Vector3d p = V.data[i].cast<double>();
    ++hits;
    EXPECT_NEAR((p - c).norm(), r, vs);
    // Near the silhouettes the projective TSDF bends the gradient; most
    // normals are within 10 degrees, all within 30.
    const double cosine = N.data[i].cast<double>().dot((p - c).normalized());
    EXPECT_GT(cosine, std::cos(30 * M_PI / 180));
    good_normals += cosine > std::cos(10 * M_PI / 180);
  }
  EXPECT_GT(hits, 8000);
  EXPECT_GT(good_normals, hits * 9 / 10);

  // With the depth of that view as a hint the result is the same surface.
  DepthMap hint;
  depthToMetres(scene.render(K, T), hint);
  PointMap Vh, Nh;
  vol.raycast(T, PinholeF::from(K), &hint, Vh, Nh);
  int same = 0, both = 0;
  for (std::size_t i = 0; i < V.data.size(); ++i) {
    if (!isValid(V.data[i]) || !isValid(Vh.data[i])) continue;
    ++both;
    same += (V.data[i] - Vh.data[i]).norm() < 0.2f * vol.voxelSize();
  }
  EXPECT_GT(both, hits * 9 / 10);
  EXPECT_GT(same, both * 99 / 100);
}

TEST(TsdfVolume, WeightIsCappedAtWAlpha) {
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.6});
  const CameraIntrinsics K = test::testCamera();
  VolumeParams vp = smallVolume({0, 0, 0.6});
  vp.max_weight = 5;
  TsdfVolume vol(vp);
  for (int i = 0; i < 9; ++i)
    integrateView(vol, scene, K, Pose::Identity());
  const int mid = vol.resolution() / 2;
  EXPECT_EQ(vol.voxel(mid, mid, mid).weight, 5);
  // Then the surface moves 6 mm closer: a moving average of 5 frames follows it.
  test::Scene moved;
  moved.planes.push_back({Eigen::Vector3d::UnitZ(), 0.594});
  for (int i = 0; i < 20; ++i)
    integrateView(vol, moved, K, Pose::Identity());
  const Eigen::Vector3f p = vol.origin() + vol.voxelSize() * Eigen::Vector3f(mid, mid, mid);
  EXPECT_NEAR(decodeTsdf(vol.voxel(mid, mid, mid).tsdf) * vol.truncation(), 0.594f - p.z(), 0.001f);
}

TEST(TsdfKernels, UpdateIsTheRunningAverage) {
  Voxel v;
  v = updateVoxel(v, 0.5f, 10);
  EXPECT_NEAR(decodeTsdf(v.tsdf), 0.5f, 1e-4f);
  EXPECT_EQ(v.weight, 1);
  v = updateVoxel(v, -0.5f, 10);
  EXPECT_NEAR(decodeTsdf(v.tsdf), 0.0f, 1e-4f);
  EXPECT_EQ(v.weight, 2);
  float f;
  EXPECT_FALSE(tsdfSample(-0.02f, 1 / 0.01f, f));  // more than mu behind: unknown
  EXPECT_TRUE(tsdfSample(0.05f, 1 / 0.01f, f));
  EXPECT_EQ(f, 1.0f);
  EXPECT_FLOAT_EQ(refineZeroCrossing(0, 0.5f, 1, -0.5f), 0.5f);
}

}  // namespace
}  // namespace headscan::fusion
