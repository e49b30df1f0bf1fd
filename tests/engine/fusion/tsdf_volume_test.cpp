// The TSDF of analytic surfaces is right within a voxel; the raycast finds them.
#include "engine/fusion/tsdf_volume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(TsdfVolume, SampleIsTheTrilinearOfItsEightVoxelsAlsoAcrossBricks) {
  // Voxels are stored brick after brick: a cell whose corners lie in two,
  // four or eight bricks must read the same voxels as voxel(x, y, z).
  test::Scene scene;
  const Eigen::Vector3d c(0, 0, 0.1);
  scene.spheres.push_back({c, 0.1});
  const CameraIntrinsics K = test::testCamera();
  TsdfVolume vol(smallVolume(c, 64, 0.005));
  for (int i = 0; i < 4; ++i) {
    const double a = i * M_PI / 2;
    integrateView(vol, scene, K,
                  lookAt(c + Eigen::Vector3d(0.6 * std::cos(a), 0.6 * std::sin(a), 0.3), c));
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> at(0.0f, static_cast<float>(vol.resolution() - 1));
  int compared = 0, across = 0, missing = 0;
  for (int k = 0; k < 200000 && compared < 4000; ++k) {
    // The grid point as sample() computes it from the world point.
    const Eigen::Vector3f p_world =
        vol.origin() + vol.voxelSize() * Eigen::Vector3f(at(rng), at(rng), at(rng));
    const Eigen::Vector3f g = (p_world - vol.origin()) / vol.voxelSize();
    const int x = static_cast<int>(std::floor(g.x())), y = static_cast<int>(std::floor(g.y())),
              z = static_cast<int>(std::floor(g.z()));
    if (x < 0 || y < 0 || z < 0 || x + 1 >= vol.resolution() || y + 1 >= vol.resolution() ||
        z + 1 >= vol.resolution())
      continue;
    float corner[8];
    bool observed = true;
    for (int i = 0; i < 8; ++i) {
      const Voxel& vx = vol.voxel(x + (i & 1), y + ((i >> 1) & 1), z + ((i >> 2) & 1));
      observed = observed && vx.weight > 0;
      corner[i] = decodeTsdf(vx.tsdf);
    }
    float f = 0;
    const bool ok = vol.sample(p_world, f);
    if (!observed) {
      missing += ok;
      continue;
    }
    ASSERT_TRUE(ok) << g.transpose();
    EXPECT_FLOAT_EQ(f, trilinear(corner, g.x() - std::floor(g.x()), g.y() - std::floor(g.y()),
                                 g.z() - std::floor(g.z())))
        << g.transpose();
    ++compared;
    across +=
        x % TsdfVolume::kBrick == 7 || y % TsdfVolume::kBrick == 7 || z % TsdfVolume::kBrick == 7;
  }
  EXPECT_EQ(missing, 0) << "a cell with an unobserved corner has no sample";
  EXPECT_GE(compared, 4000);
  EXPECT_GT(across, 400) << "cells across brick borders must be among those compared";
}

TEST(TsdfVolume, VectorisedProjectionGivesTheSameVolumeAsTheScalarLoop) {
  // A table of spheres seen from round it and from a camera inside the
  // volume (voxels behind it and beside the image): every voxel, its weight,
  // TSDF and near-sample record must be the same bits either way.
  const test::Scene scene = test::tabletop();
  const CameraIntrinsics K = test::testCamera();
  const Eigen::Vector3d c(0, 0, 0.05);
  TsdfOptions scalar;
  scalar.vectorised = false;
  TsdfVolume fast(smallVolume(c, 128, 0.004)), plain(smallVolume(c, 128, 0.004), scalar);
  std::vector<Pose> views;
  for (int i = 0; i < 5; ++i) {
    const double a = i * 2 * M_PI / 5 + 0.3;
    views.push_back(lookAt(c + Eigen::Vector3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0.35), c));
  }
  views.push_back(lookAt(c + Eigen::Vector3d(0.2, -0.2, 0.2), c));  // inside the volume
  for (const Pose& T : views) {
    integrateView(fast, scene, K, T);
    integrateView(plain, scene, K, T);
  }
  const int n = fast.resolution();
  long observed = 0, near = 0, differing = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const Voxel& a = fast.voxel(x, y, z);
        const Voxel& b = plain.voxel(x, y, z);
        differing += a.tsdf != b.tsdf || a.weight != b.weight ||
                     fast.nearSamples(x, y, z) != plain.nearSamples(x, y, z) ||
                     fast.nearViewDirection(x, y, z) != plain.nearViewDirection(x, y, z);
        observed += b.weight > 0;
        near += plain.nearSamples(x, y, z) > 0;
      }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(observed, 100000);
  EXPECT_GT(near, 10000);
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
  // Seen head-on at the image centre: one frame's weight each, capped at 5.
  EXPECT_EQ(vol.voxel(mid, mid, mid).weight, 5 * kWeightUnit);
  // Then the surface moves 6 mm closer: a moving average of 5 frames follows it.
  test::Scene moved;
  moved.planes.push_back({Eigen::Vector3d::UnitZ(), 0.594});
  for (int i = 0; i < 20; ++i)
    integrateView(vol, moved, K, Pose::Identity());
  const Eigen::Vector3f p = vol.origin() + vol.voxelSize() * Eigen::Vector3f(mid, mid, mid);
  EXPECT_NEAR(decodeTsdf(vol.voxel(mid, mid, mid).tsdf) * vol.truncation(), 0.594f - p.z(), 0.001f);
}

// A plane seen at 70 degrees: the projective distance along the ray is
// 1 / cos(70) = 2.9 times the true one, but its zero crossing must still lie
// on the plane (within half a voxel, along the plane's normal), with either
// sample (ray or tangent plane); its voxels weigh the Kinect v2's noise at 70
// degrees (about a quarter of a head-on frame's).
TEST(TsdfVolume, PlaneSeenAt70DegreesHasItsZeroCrossingWithinHalfAVoxel) {
  const double theta = 70 * M_PI / 180;
  // The camera at the origin looks down +z; the plane's normal is tilted by
  // theta about x, so the central ray meets it at 70 degrees.
  const Eigen::Vector3d n(0, std::sin(theta), -std::cos(theta));
  const Eigen::Vector3d centre(0, 0, 0.7);
  test::Scene scene;
  scene.planes.push_back({n, n.dot(centre)});
  const CameraIntrinsics K = test::testCamera();
  for (const bool p2p : {false, true}) {
    TsdfOptions opt;
    opt.incidence_weighting = true;
    opt.point_to_plane = p2p;
    TsdfVolume vol(smallVolume(centre, 96, 0.002), opt);
    for (int i = 0; i < 3; ++i)
      integrateView(vol, scene, K, Pose::Identity());
    const float vs = vol.voxelSize();
    int checked = 0;
    double worst = 0;
    // Points of the plane near the central ray (incidence 66-74 degrees).
    for (int a = -6; a <= 6; ++a)
      for (int b = -6; b <= 6; ++b) {
        const Eigen::Vector3d t1 = Eigen::Vector3d::UnitX();
        const Eigen::Vector3d t2 = n.cross(t1).normalized();
        const Eigen::Vector3d q = centre + 0.004 * a * t1 + 0.004 * b * t2;
        // The TSDF along the normal through q: its zero crossing's offset.
        float f0, f1;
        const float h = vs;
        if (!vol.sample((q + h * n).cast<float>(), f1) ||
            !vol.sample((q - h * n).cast<float>(), f0))
          continue;
        ASSERT_GT(f1, f0) << "the TSDF must grow towards the camera";
        const double offset = -h + 2 * h * (0 - f0) / (f1 - f0);
        worst = std::max(worst, std::fabs(offset));
        ++checked;
      }
    // Behind the plane the projective band reaches mu cos(70) = 2.7 mm along
    // the normal, the tangent-plane band mu: fewer points have both samples.
    EXPECT_GT(checked, p2p ? 150 : 25) << (p2p ? "point to plane" : "projective");
    EXPECT_LT(worst, 0.5 * vs) << (p2p ? "point to plane" : "projective");
    const Eigen::Vector3f g = ((centre.cast<float>() - vol.origin()) / vs);
    const Voxel& vx =
        vol.voxel(static_cast<int>(std::lround(g.x())), static_cast<int>(std::lround(g.y())),
                  static_cast<int>(std::lround(g.z())));
    const float expected = 3 * incidenceWeight(0.7f, static_cast<float>(theta));
    EXPECT_NEAR(TsdfVolume::weightFrames(vx), expected, 0.2f);
  }
}

TEST(TsdfVolume, GrazingMeasurementsBeyondTheLimitAreNotFused) {
  // The same plane at 83 degrees: beyond TsdfOptions::max_incidence_deg (80),
  // nothing of it enters the volume; with unit weights it does.
  const double theta = 83 * M_PI / 180;
  const Eigen::Vector3d n(0, std::sin(theta), -std::cos(theta));
  const Eigen::Vector3d centre(0, 0, 0.7);
  test::Scene scene;
  scene.planes.push_back({n, n.dot(centre)});
  const CameraIntrinsics K = test::testCamera();
  TsdfOptions weighting;
  weighting.incidence_weighting = true;
  TsdfVolume weighted(smallVolume(centre, 64, 0.002), weighting);
  integrateView(weighted, scene, K, Pose::Identity());
  TsdfOptions unit;
  unit.incidence_weighting = false;
  TsdfVolume plain(smallVolume(centre, 64, 0.002), unit);
  integrateView(plain, scene, K, Pose::Identity());
  // Voxels within 2 cm of where the central ray meets the plane (the rays
  // there meet it at 81-85 degrees; the image's top rows see it less grazing).
  const auto observedNearCentre = [&](const TsdfVolume& vol) {
    const Eigen::Vector3f g = (centre.cast<float>() - vol.origin()) / vol.voxelSize();
    int count = 0;
    for (int z = -10; z <= 10; ++z)
      for (int y = -10; y <= 10; ++y)
        for (int x = -10; x <= 10; ++x)
          count += vol.voxel(static_cast<int>(g.x()) + x, static_cast<int>(g.y()) + y,
                             static_cast<int>(g.z()) + z)
                       .weight > 0;
    return count;
  };
  EXPECT_EQ(observedNearCentre(weighted), 0);
  EXPECT_GT(observedNearCentre(plain), 100);
}

// A plane seen head on, the right half of the image marked as rim pixels
// (missing in the strict map): voxels seen through those pixels carry
// rim_weight of a frame, the others a whole frame, and the TSDF values are
// those of the plain integration. Bad inputs are rejected.
TEST(TsdfVolume, RimPixelsAreFusedAtTheRimWeight) {
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), 0.6});
  const CameraIntrinsics K = test::testCamera();
  DepthMap d, strict;
  depthToMetres(scene.render(K, Pose::Identity()), d);
  strict = d;
  for (int v = 0; v < strict.height; ++v)
    for (int u = strict.width / 2; u < strict.width; ++u)
      strict(u, v) = 0.0f;
  const VolumeParams vp = smallVolume({0, 0, 0.6});
  TsdfVolume plain(vp), rims(vp);
  plain.integrate(d, PinholeF::from(K), Pose::Identity());
  rims.integrate(d, PinholeF::from(K), Pose::Identity(), &strict, 0.25f);
  int whole = 0, quarter = 0, other = 0;
  for (int z = 0; z < vp.resolution; ++z)
    for (int y = 0; y < vp.resolution; ++y)
      for (int x = 0; x < vp.resolution; ++x) {
        const Voxel& a = plain.voxel(x, y, z);
        const Voxel& b = rims.voxel(x, y, z);
        if (a.weight == 0) {
          EXPECT_EQ(b.weight, 0);
          continue;
        }
        EXPECT_EQ(a.tsdf, b.tsdf);
        const float w = TsdfVolume::weightFrames(b);
        // x grows with u (camera at the identity pose looking along +z).
        const bool right = rims.origin().x() + rims.voxelSize() * x > 0.005f;
        const bool left = rims.origin().x() + rims.voxelSize() * x < -0.005f;
        if (w == 1.0f && !right)
          ++whole;
        else if (w == 0.25f && !left)
          ++quarter;
        else
          ++other;
      }
  EXPECT_GT(whole, 10000);
  EXPECT_GT(quarter, 10000);
  EXPECT_EQ(other, 0);
  DepthMap small;
  small.resize(4, 4);
  EXPECT_THROW(rims.integrate(d, PinholeF::from(K), Pose::Identity(), &small, 0.25f), InputError);
  EXPECT_THROW(rims.integrate(d, PinholeF::from(K), Pose::Identity(), &strict, 0.0f), InputError);
  EXPECT_THROW(rims.integrate(d, PinholeF::from(K), Pose::Identity(), &strict, 1.5f), InputError);
}

TEST(TsdfKernels, IncidenceWeightFollowsTheKinectNoise) {
  EXPECT_FLOAT_EQ(incidenceWeight(1.0f, 0.0f), 1.0f);
  // Fankhauser et al.: sigma 1.3 mm head-on at 1 m, 1.7 mm at 60 degrees,
  // 3.8 mm at 75 degrees.
  EXPECT_NEAR(incidenceWeight(1.0f, static_cast<float>(M_PI / 3)), std::pow(1.3 / 1.7, 2), 0.01);
  EXPECT_NEAR(incidenceWeight(1.0f, static_cast<float>(75 * M_PI / 180)), std::pow(1.3 / 3.8, 2),
              0.01);
  float last = 2;
  for (int deg = 0; deg < 90; deg += 5) {
    const float w = incidenceWeight(1.2f, static_cast<float>(deg * M_PI / 180));
    EXPECT_LT(w, last);
    EXPECT_GE(w, 0.0f);
    last = w;
  }
  EXPECT_EQ(incidenceWeight(1.0f, static_cast<float>(M_PI / 2)), 0.0f);
}

TEST(TsdfKernels, WeightedUpdateIsTheWeightedAverage) {
  Voxel v;
  v = updateVoxel(v, 1.0f, 1000, kWeightUnit);
  v = updateVoxel(v, 0.0f, 1000, kWeightUnit / 4);
  EXPECT_NEAR(decodeTsdf(v.tsdf), 0.8f, 1e-4f);
  EXPECT_EQ(v.weight, kWeightUnit + kWeightUnit / 4);
  // At the cap the weight stays and the average moves by w / (W + w).
  v = updateVoxel(v, 0.0f, kWeightUnit + kWeightUnit / 4, kWeightUnit + kWeightUnit / 4);
  EXPECT_NEAR(decodeTsdf(v.tsdf), 0.4f, 1e-4f);
  EXPECT_EQ(v.weight, kWeightUnit + kWeightUnit / 4);
}

TEST(TsdfKernels, RoundNearestIsLrintf) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> any(-5000.0f, 5000.0f);
  for (int i = 0; i < 10000; ++i) {
    const float f = any(rng);
    ASSERT_EQ(roundNearest(f), std::lrintf(f)) << f;
  }
  // Ties go to even, as lrintf's default rounding mode.
  for (float f : {0.5f, 1.5f, 2.5f, -0.5f, -1.5f, 32766.5f, -32767.5f})
    EXPECT_EQ(roundNearest(f), std::lrintf(f)) << f;
  EXPECT_EQ(roundNearest(2.5f), 2);
  EXPECT_EQ(roundNearest(3.5f), 4);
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
