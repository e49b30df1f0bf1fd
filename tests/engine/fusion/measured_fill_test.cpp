// Measured hole filling: a patch face stays only where a depth frame measured
// it. Frames are rendered analytically (exact ray-sphere and ray-plane
// depth), so a measurement is exact and a miss is a miss.

#include "engine/fusion/measured_fill.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/meshing/primitives.h"

namespace headscan::fusion {
namespace {

PinholeF camera() {
  PinholeF K;
  K.width = 160;
  K.height = 120;
  K.fx = K.fy = 120;
  K.cx = 79.5f;
  K.cy = 59.5f;
  return K;
}

// Depth (camera z) of a sphere seen by `K` from T_world_camera; 0 where a ray
// misses it.
DepthMap sphereDepth(const PinholeF& K, const Pose& T_wc, const Eigen::Vector3d& centre,
                     double radius) {
  DepthMap d;
  d.resize(K.width, K.height);
  const Eigen::Vector3d o = T_wc.translation();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray_c((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const Eigen::Vector3d dir = (T_wc.linear() * ray_c).normalized();
      const Eigen::Vector3d oc = o - centre;
      const double b = oc.dot(dir), c = oc.squaredNorm() - radius * radius;
      const double disc = b * b - c;
      float z = 0;
      if (disc >= 0) {
        const double t = -b - std::sqrt(disc);
        if (t > 0) z = static_cast<float>((T_wc.inverse() * (o + t * dir)).z());
      }
      d.row(v)[u] = z;
    }
  return d;
}

TEST(FaceMeasurements, CountsFramesWhoseDepthMeetsTheFace) {
  // Two faces of a wall 1 m in front of the camera, facing it.
  TriangleMesh m;
  m.vertices = {Vec3f(-0.1f, -0.1f, 1), Vec3f(0.1f, -0.1f, 1), Vec3f(-0.1f, 0.1f, 1),
                Vec3f(0.1f, 0.1f, 1)};
  m.faces = {Vec3i(0, 2, 1), Vec3i(1, 2, 3)};  // normals towards -z, the camera
  const PinholeF K = camera();
  MeshFillParams p;
  FaceMeasurements fm(m, 0, p);
  DepthMap wall;
  wall.resize(K.width, K.height);
  for (float& z : wall.data)
    z = 1.0f;
  fm.addFrame(wall, K, Pose::Identity());
  EXPECT_EQ(fm.frames(0), 1);
  EXPECT_EQ(fm.frames(1), 1);
  // 5 mm behind: beyond the 4 mm tolerance.
  for (float& z : wall.data)
    z = 1.005f;
  fm.addFrame(wall, K, Pose::Identity());
  EXPECT_EQ(fm.frames(0), 1);
  // Seen from the back: the faces turn away, whatever the depth says.
  Pose behind = Pose::Identity();
  behind.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  behind.translation() = Eigen::Vector3d(0, 0, 2);
  for (float& z : wall.data)
    z = 1.0f;
  fm.addFrame(wall, K, behind);
  EXPECT_EQ(fm.frames(0), 1);
  // At 80 degrees (beyond the sensor's 75) it does not count; at 70 it does.
  for (const double deg : {80.0, 70.0}) {
    const double a = deg * M_PI / 180;
    const Eigen::Vector3d eye(std::sin(a), 0, 1 - std::cos(a));
    const Pose T = lookAt(eye, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d c_cam = T.inverse() * Eigen::Vector3d(-0.1 / 3, -0.1 / 3, 1);
    for (float& z : wall.data)
      z = static_cast<float>(c_cam.z());
    FaceMeasurements one(m, 0, p);
    one.addFrame(wall, K, T);
    EXPECT_EQ(one.frames(0), deg < 75 ? 1 : 0) << deg;
  }
  // Two frames asked for: one is not enough.
  for (float& z : wall.data)
    z = 1.0f;
  p.min_frames = 2;
  FaceMeasurements twice(m, 1, p);
  twice.addFrame(wall, K, Pose::Identity());
  TriangleMesh copy = m;
  EXPECT_EQ(twice.removeUnmeasured(copy), 1u);
  EXPECT_EQ(copy.faces.size(), 1u);  // the face before first_face stays
  twice.addFrame(wall, K, Pose::Identity());
  copy = m;
  EXPECT_EQ(twice.removeUnmeasured(copy), 0u);
}

// A sphere with a hole towards the cameras and one away from them: only the
// first was measured, so only its patch stays.
TEST(FillMeasuredHoles, ClosesTheSeenHoleAndNotTheUnseenOne) {
  const double r = 0.1;
  const Eigen::Vector3d centre(0, 0, 0.9);
  TriangleMesh m = icosphere(5, r, centre);
  std::vector<Vec3i> faces;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d c =
        (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]).cast<double>() / 3.0 - centre;
    if (std::fabs(c.y()) > 0.75 * r) continue;  // a hole at -y and one at +y
    faces.push_back(f);
  }
  m.faces = faces;
  const std::size_t before = m.faces.size();
  // Cameras on an arc round the -y side, 1 m away, at the sphere's height.
  const PinholeF K = camera();
  std::vector<Pose> cams;
  for (int k = -4; k <= 4; ++k) {
    const double a = -M_PI / 2 + k * 0.12;
    cams.push_back(lookAt(centre + Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), centre,
                          Eigen::Vector3d::UnitZ()));
  }
  std::size_t next = 0;
  const auto frames = [&](DepthMap& d, Pose& T) {
    if (next == cams.size()) return false;
    T = cams[next++];
    d = sphereDepth(K, T, centre, r);
    return true;
  };
  MeshFillParams p;
  p.max_hole_m = 0.2;
  const MeshFillReport rep = fillMeasuredHoles(m, p, K, frames, static_cast<int>(cams.size()));
  EXPECT_EQ(rep.holes, 2u);
  EXPECT_EQ(rep.filled, 2u);
  ASSERT_GT(rep.faces_added, 0u);
  EXPECT_EQ(m.faces.size(), before + rep.faces_measured);
  // Every kept patch face lies on the seen side, and the seen hole's patch
  // is kept almost whole: its faces lie on the sphere to the fairing's sag
  // (under 4 mm here), which the 4 mm tolerance takes in.
  std::size_t seen_side = 0;
  for (std::size_t i = before; i < m.faces.size(); ++i) {
    const auto& f = m.faces[i];
    const Eigen::Vector3d c =
        (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]).cast<double>() / 3.0 - centre;
    EXPECT_LT(c.y(), 0.0) << "a patch face kept on the unseen side";
    seen_side += c.y() < 0;
  }
  EXPECT_GT(rep.faces_measured, rep.faces_added / 2 * 8 / 10);
  EXPECT_EQ(seen_side, rep.faces_measured);
  // Off: nothing changes.
  TriangleMesh again = icosphere(3, r, centre);
  const std::size_t n = again.faces.size();
  p.max_hole_m = 0;
  next = 0;
  EXPECT_EQ(fillMeasuredHoles(again, p, K, frames, 9).faces_added, 0u);
  EXPECT_EQ(again.faces.size(), n);
}

}  // namespace
}  // namespace headscan::fusion
