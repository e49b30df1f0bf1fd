// Marching cubes of a fused sphere: closed, area within 1 % of 4 pi r^2.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/kinect_fusion.h"
#include "engine/fusion/tsdf_volume.h"
#include "synthetic_scene.h"

namespace headscan::fusion {
namespace {

TEST(TsdfMesh, FusedSphereIsClosedWithTheRightArea) {
  test::Scene scene;
  const Eigen::Vector3d c(0.01, -0.02, 0.03);
  const double r = 0.08;
  scene.spheres.push_back({c, r});
  const CameraIntrinsics K = test::testCamera();
  VolumeParams vp;
  vp.resolution = 128;
  vp.voxel_size_m = 0.002;
  vp.truncation_m = 0.008;
  vp.origin_m = volumeOriginForCentre(vp, c);
  TsdfVolume vol(vp);
  // Views from all round (a Fibonacci sphere of directions), so every part is seen.
  const int kViews = 40;
  DepthMap d;
  for (int k = 0; k < kViews; ++k) {
    const double z = 1 - 2 * (k + 0.5) / kViews;
    const double phi = k * M_PI * (3 - std::sqrt(5.0));
    const Eigen::Vector3d dir(std::sqrt(1 - z * z) * std::cos(phi),
                              std::sqrt(1 - z * z) * std::sin(phi), z);
    const Eigen::Vector3d up =
        std::fabs(z) > 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    const Pose T = lookAt(c + 0.5 * dir, c, up);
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

}  // namespace
}  // namespace headscan::fusion
