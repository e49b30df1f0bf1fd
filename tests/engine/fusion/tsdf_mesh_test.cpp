// Marching cubes of a fused sphere: closed, area within 1 % of 4 pi r^2 (with
// the default measured-only meshing); what that meshing leaves out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/kinect_fusion.h"
#include "engine/fusion/tsdf_volume.h"
#include "synthetic_scene.h"

namespace headscan::fusion {
namespace {

// `count` cameras 0.5 m from `c` looking at it, their directions spread
// over the whole sphere (a Fibonacci spiral), so every part is seen.
// 128 voxels of 2 mm (truncation 8 mm) centred on `c`: room for a head.
VolumeParams headVolume(const Eigen::Vector3d& c) {
  VolumeParams vp;
  vp.resolution = 128;
  vp.voxel_size_m = 0.002;
  vp.truncation_m = 0.008;
  vp.origin_m = volumeOriginForCentre(vp, c);
  return vp;
}

std::vector<Pose> viewsFromAllRound(const Eigen::Vector3d& c, int count) {
  std::vector<Pose> views;
  for (int k = 0; k < count; ++k) {
    const double z = 1 - 2 * (k + 0.5) / count;
    const double phi = k * M_PI * (3 - std::sqrt(5.0));
    const Eigen::Vector3d dir(std::sqrt(1 - z * z) * std::cos(phi),
                              std::sqrt(1 - z * z) * std::sin(phi), z);
    const Eigen::Vector3d up =
        std::fabs(z) > 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    views.push_back(lookAt(c + 0.5 * dir, c, up));
  }
  return views;
}

TEST(TsdfMesh, FusedSphereIsClosedWithTheRightArea) {
  test::Scene scene;
  const Eigen::Vector3d c(0.01, -0.02, 0.03);
  const double r = 0.08;
  scene.spheres.push_back({c, r});
  const CameraIntrinsics K = test::testCamera();
  const VolumeParams vp = headVolume(c);
  TsdfVolume vol(vp);
  DepthMap d;
  for (const Pose& T : viewsFromAllRound(c, 40)) {
    depthToMetres(scene.render(K, T), d);
    vol.integrate(d, PinholeF::from(K), T);
  }
  const TriangleMesh mesh = extractMesh(vol);
  ASSERT_FALSE(mesh.empty());
  // Closed: every edge is shared by exactly two faces.
  std::map<std::pair<int, int>, int> edges;
  double area = 0;
  for (const Vec3i& f : mesh.faces) {
    for (int e = 0; e < 3; ++e) {
      const int a = f[e], b = f[(e + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
    const Vec3f& p0 = mesh.vertices[f[0]];
    area += 0.5 * (mesh.vertices[f[1]] - p0).cross(mesh.vertices[f[2]] - p0).norm();
  }
  int open = 0;
  for (const auto& [e, count] : edges)
    open += count != 2;
  EXPECT_EQ(open, 0);
  EXPECT_NEAR(area, 4 * M_PI * r * r, 0.01 * 4 * M_PI * r * r);
  // Vertices on the sphere, in world metres.
  for (const Vec3f& p : mesh.vertices)
    EXPECT_NEAR((p.cast<double>() - c).norm(), r, 0.001);
  ASSERT_TRUE(mesh.hasNormals());
  EXPECT_GT(mesh.normals[0].cast<double>().dot((mesh.vertices[0].cast<double>() - c).normalized()),
            0.9);
}

// A sphere of 6 cm seen from many views, plus one frame that also sees a
// small stray sphere 12 cm from it: what one frame alone measured.
struct StraySphereScene {
  Eigen::Vector3d centre{0.0, 0.0, 0.0};
  double radius = 0.06;
  Eigen::Vector3d stray{0.0, -0.12, 0.0};
  test::Scene big, both;
  CameraIntrinsics K = test::testCamera();
  VolumeParams vp;

  StraySphereScene() {
    big.spheres.push_back({centre, radius});
    both = big;
    both.spheres.push_back({stray, 0.015});
    vp.resolution = 160;
    vp.voxel_size_m = 0.002;
    vp.truncation_m = 0.008;
    vp.origin_m = volumeOriginForCentre(vp, centre);
  }

  // The big sphere fused from `views`, then the one frame with the stray.
  TriangleMesh fuse(const TsdfOptions& opt, const std::vector<Pose>& views) const {
    TsdfVolume vol(vp, opt);
    DepthMap d;
    for (const Pose& T : views) {
      depthToMetres(big.render(K, T), d);
      vol.integrate(d, PinholeF::from(K), T);
    }
    const Pose T = lookAt(Eigen::Vector3d(0.0, -0.5, 0.0), centre, Eigen::Vector3d::UnitZ());
    depthToMetres(both.render(K, T), d);
    vol.integrate(d, PinholeF::from(K), T);
    return extractMesh(vol);
  }

  int verticesNearStray(const TriangleMesh& m) const {
    int n = 0;
    for (const Vec3f& p : m.vertices)
      n += (p.cast<double>() - stray).norm() < 0.03;
    return n;
  }
};

// A small sphere seen in one frame only (a stray measurement's blob) beside a
// sphere seen from 40 views: with TsdfOptions::mesh_min_weight 2 the blob is
// left out and the big sphere still meshes closed; without it both are meshed.
TEST(TsdfMesh, MinimumWeightLeavesOutWhatOneFrameAloneSaw) {
  const StraySphereScene scene;
  const Eigen::Vector3d c = scene.centre;
  const double r = scene.radius;
  const std::vector<Pose> views = viewsFromAllRound(c, 40);
  const auto fuse = [&](double min_weight) {
    TsdfOptions opt;
    opt.mesh_min_weight = min_weight;
    opt.mesh_near_voxels = 0.0;  // this test is about the weight alone
    return scene.fuse(opt, views);
  };
  const auto nearStray = [&](const TriangleMesh& m) { return scene.verticesNearStray(m); };
  const auto openEdges = [](const TriangleMesh& m) {
    std::map<std::pair<int, int>, int> edges;
    for (const Vec3i& f : m.faces)
      for (int e = 0; e < 3; ++e)
        ++edges[{std::min(f[e], f[(e + 1) % 3]), std::max(f[e], f[(e + 1) % 3])}];
    int open = 0;
    for (const auto& [e, count] : edges)
      open += count != 2;
    return open;
  };
  const TriangleMesh all = fuse(0.0);
  EXPECT_GT(nearStray(all), 20) << "one frame's surface is meshed by default";
  const TriangleMesh kept = fuse(2.0);
  EXPECT_EQ(nearStray(kept), 0);
  EXPECT_EQ(openEdges(kept), 0);
  for (const Vec3f& p : kept.vertices)
    EXPECT_NEAR((p.cast<double>() - c).norm(), r, 0.001);
}

// Measured-only meshing (TsdfOptions::mesh_near_voxels with its sample
// count and view-direction test) is the default; this is the mesh of every
// observed voxel, as before it.
TsdfOptions everyObservedVoxel() {
  TsdfOptions o;
  o.mesh_near_voxels = 0.0;
  return o;
}

// The chin's case: a sphere above a floor, whose underside no camera sees
// (a ring of views from 35 degrees above, as the robot's camera looks down
// on the head). The
// TSDF closes the underside where the band behind the seen surface meets
// the space carved by the rays that pass below it; every ray met that
// closure from behind, so measured-only meshing leaves it out, and keeps
// the seen part (vertices on the sphere, facing the cameras).
TEST(TsdfMesh, MeasuredOnlyLeavesOutTheCarvedUnderside) {
  test::Scene scene;
  const Eigen::Vector3d c(0.0, 0.0, 0.0);
  const double r = 0.06;
  scene.spheres.push_back({c, r});
  // The chest below the chin: what the rays passing under it meet.
  scene.planes.push_back({Eigen::Vector3d::UnitZ(), -0.1});
  const CameraIntrinsics K = test::testCamera();
  const VolumeParams vp = headVolume(c);
  const double elevation = 35.0 * M_PI / 180.0;
  std::vector<Eigen::Vector3d> eyes;
  for (int k = 0; k < 36; ++k) {
    const double phi = k * 2 * M_PI / 36;
    eyes.push_back(c + 0.5 * Eigen::Vector3d(std::cos(elevation) * std::cos(phi),
                                             std::cos(elevation) * std::sin(phi),
                                             std::sin(elevation)));
  }
  const auto fuse = [&](const TsdfOptions& opt) {
    TsdfVolume vol(vp, opt);
    DepthMap d;
    for (const Eigen::Vector3d& eye : eyes) {
      const Pose T = lookAt(eye, c, Eigen::Vector3d::UnitZ());
      depthToMetres(scene.render(K, T), d);
      vol.integrate(d, PinholeF::from(K), T);
    }
    return extractMesh(vol);
  };
  // Mesh that no camera could have measured: above the floor, its surface
  // faces away from every camera by more than 6 degrees (each camera lies
  // behind it).
  const auto unseen = [&](const TriangleMesh& m) {
    int n = 0;
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      const Eigen::Vector3d p = m.vertices[i].cast<double>();
      if (p.z() < -0.09) continue;
      bool front = false;
      for (const Eigen::Vector3d& eye : eyes)
        front = front || (eye - p).normalized().dot(m.normals[i].cast<double>()) > -0.1;
      n += !front;
    }
    return n;
  };
  const TriangleMesh all = fuse(everyObservedVoxel());
  ASSERT_TRUE(all.hasNormals());
  EXPECT_GE(unseen(all), 8) << "the carved closure is meshed without the option";
  const TriangleMesh kept = fuse(TsdfOptions{});
  ASSERT_TRUE(kept.hasNormals());
  EXPECT_EQ(unseen(kept), 0);
  // The seen part stays: everything above the equator, on the sphere.
  double above = 0;
  for (const Vec3i& f : kept.faces) {
    const Vec3f& p0 = kept.vertices[f[0]];
    if (p0.z() > 0.005f)
      above += 0.5 * (kept.vertices[f[1]] - p0).cross(kept.vertices[f[2]] - p0).norm();
  }
  EXPECT_GT(above, 0.95 * 2 * M_PI * r * (r - 0.005));
  int off = 0;
  for (const Vec3f& p : kept.vertices)
    off += p.z() > -0.09f && std::fabs((p.cast<double>() - c).norm() - r) > 0.0015;
  EXPECT_EQ(off, 0);
}

// A small sphere that one frame alone saw (one stray measurement's blob):
// two near samples are needed, so it is left out.
TEST(TsdfMesh, MeasuredOnlyLeavesOutWhatOneFrameAloneSaw) {
  const StraySphereScene scene;
  // An orbit slightly above the equator.
  std::vector<Pose> views;
  for (int k = 0; k < 24; ++k) {
    const double phi = k * 2 * M_PI / 24;
    views.push_back(lookAt(scene.centre + 0.5 * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.2),
                           scene.centre, Eigen::Vector3d::UnitZ()));
  }
  const auto fuse = [&](const TsdfOptions& opt) { return scene.fuse(opt, views); };
  const auto nearStray = [&](const TriangleMesh& m) { return scene.verticesNearStray(m); };
  EXPECT_GT(nearStray(fuse(everyObservedVoxel())), 20);
  EXPECT_EQ(nearStray(fuse(TsdfOptions{})), 0);
}

// A head's crown against the far wall: cameras on a ring 3 cm above the top
// of a sphere, 0.8 m away, see its top at 88 degrees, within the outermost
// pixel of its silhouette, whose neighbour across the step is the wall. Dropping both
// sides of every step (edge_keep_near 0, the default) leaves the top unfused
// and unmeshed; the near-side rule (edge_keep_near 1) keeps that pixel and
// meshes the top, and everything it meshes lies on the sphere (the wall's pixels beside
// the rim are still dropped).
TEST(TsdfMesh, NearSideEdgeRuleFusesTheTopSeenOnlyAtTheSilhouette) {
  test::Scene scene;
  const Eigen::Vector3d c(0.0, 0.0, 0.0);
  const double r = 0.09;
  scene.spheres.push_back({c, r});
  for (int a = 0; a < 3; ++a)
    for (double sgn : {-1.0, 1.0})
      scene.planes.push_back({sgn * Eigen::Vector3d::Unit(a), 2.0});  // the room
  const CameraIntrinsics K = test::testCamera();
  const VolumeParams vp = headVolume(c);
  const FilterParams defaults;
  const auto fuse = [&](double keep_near) {
    TsdfVolume vol(vp);
    DepthMap metres, kept;
    for (int k = 0; k < 36; ++k) {
      const double phi = k * 2 * M_PI / 36;
      // Distance and height vary a little, so that the rim pixel's ray meets
      // the sphere at a different place in each view.
      const double dist = 0.8 + 0.02 * std::sin(1.7 * k);
      const Eigen::Vector3d eye(dist * std::cos(phi), dist * std::sin(phi),
                                0.12 + 0.005 * std::cos(2.3 * k));
      const Pose T = lookAt(eye, c, Eigen::Vector3d::UnitZ());
      depthToMetres(scene.render(K, T), metres);
      removeDepthEdges(metres, static_cast<float>(defaults.edge_jump_per_m), kept,
                       static_cast<float>(keep_near), keep_near > 0);
      vol.integrate(kept, PinholeF::from(K), T);
    }
    return extractMesh(vol);
  };
  const Eigen::Vector3d top = c + Eigen::Vector3d(0, 0, r);
  const auto nearestToTop = [&](const TriangleMesh& m) {
    double best = 1e9;
    for (const Vec3f& p : m.vertices)
      best = std::min(best, (p.cast<double>() - top).norm());
    return best;
  };
  const TriangleMesh both = fuse(0.0);
  const TriangleMesh near = fuse(1.0);
  ASSERT_FALSE(both.vertices.empty());
  ASSERT_FALSE(near.vertices.empty());
  RecordProperty("top_to_mesh_both_sides_dropped_um", static_cast<int>(1e6 * nearestToTop(both)));
  RecordProperty("top_to_mesh_near_side_kept_um", static_cast<int>(1e6 * nearestToTop(near)));
  EXPECT_GT(nearestToTop(both), 0.006) << "the scene must leave the top to the rim pixel";
  EXPECT_LT(nearestToTop(near), 0.003) << "both sides dropped: " << nearestToTop(both);
  int off = 0;
  for (const Vec3f& p : near.vertices)
    off += std::fabs((p.cast<double>() - c).norm() - r) > 0.0015;
  EXPECT_EQ(off, 0);
}

}  // namespace
}  // namespace headscan::fusion
