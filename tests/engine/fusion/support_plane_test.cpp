// The level-plane search on depth frames rendered here from a known camera:
// the floor's normal in the camera frame is the camera's true up, and what
// stands on the floor or beside it must not tilt it.
#include "engine/fusion/support_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace headscan::fusion {
namespace {

constexpr double kDeg = M_PI / 180;

// A camera at `height` over the floor z = 0, looking along world +y, pitched
// down by `pitch_deg` and rolled by `roll_deg` about its optical axis.
Pose cameraOverFloor(double height, double pitch_deg, double roll_deg) {
  const Eigen::Vector3d forward(0, std::cos(pitch_deg * kDeg), -std::sin(pitch_deg * kDeg));
  const Eigen::Vector3d right(1, 0, 0);
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d R;
  R << right, down, forward;
  Pose T = Pose::Identity();
  T.linear() = R * Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0, 0, height);
  return T;
}

struct Scene {
  double wall_y = 3.0;                     // a wall across the view
  Eigen::Vector3d sphere{0.0, 1.0, 0.95};  // a head
  double sphere_r = 0.11;
  double slab_height = 0;                     // a slab on the floor (0: none)
  double slab_min_y = 1.6, slab_max_y = 2.2;  // its extent along y
  double noise_m = 0;                         // Gaussian, along the ray
};

// Depth of the nearest of floor, wall, sphere and slab top per pixel.
DepthImage render(const Pose& T, const Scene& s, unsigned seed = 7) {
  const CameraIntrinsics in = CameraIntrinsics::kinectV2();
  DepthImage d = DepthImage::zeros(in);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Vector3d c = T.translation();
  for (int v = 0; v < in.height; ++v)
    for (int u = 0; u < in.width; ++u) {
      const Eigen::Vector3d ray = T.linear() * in.unproject(u, v, 1.0);  // depth 1 at t = 1
      double t = INFINITY;
      if (ray.z() < 0) t = std::min(t, -c.z() / ray.z());
      if (s.slab_height > 0 && ray.z() < 0) {
        const double ts = (s.slab_height - c.z()) / ray.z();
        const double y = c.y() + ts * ray.y();
        if (y >= s.slab_min_y && y <= s.slab_max_y) t = std::min(t, ts);
      }
      if (ray.y() > 0) t = std::min(t, (s.wall_y - c.y()) / ray.y());
      const Eigen::Vector3d oc = c - s.sphere;
      const double b = oc.dot(ray), a = ray.squaredNorm();
      const double disc = b * b - a * (oc.squaredNorm() - s.sphere_r * s.sphere_r);
      if (disc > 0) {
        const double ts = (-b - std::sqrt(disc)) / a;
        if (ts > 0) t = std::min(t, ts);
      }
      if (!std::isfinite(t)) continue;
      const double z = t + s.noise_m * noise(rng);
      if (z < in.min_depth_m || z > in.max_depth_m) continue;
      d.data[static_cast<std::size_t>(v) * in.width + u] =
          static_cast<std::uint16_t>(std::lround(z * 1000));
    }
  return d;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

// The mount's nominal up: 25 degrees of pitch, no roll.
Eigen::Vector3d guessUp() {
  return cameraOverFloor(0.95, 25, 0).linear().transpose() * Eigen::Vector3d::UnitZ();
}

TEST(SupportPlane, FloorNormalIsTheCamerasTrueUp) {
  // 2 degrees off the guess in pitch and 1.5 in roll: the answer is the
  // camera's truth, not the guess.
  const Pose T = cameraOverFloor(0.95, 27, 1.5);
  const auto plane = findLevelPlane(render(T, Scene{}), CameraIntrinsics::kinectV2(), guessUp());
  ASSERT_TRUE(plane);
  const Eigen::Vector3d truth = T.linear().transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(angleDeg(plane->normal, truth), 0.02);
  EXPECT_GT(angleDeg(guessUp(), truth), 2.0);
  // Its offset is the camera's height over the floor.
  EXPECT_NEAR(plane->offset_m, 0.95, 0.003);
}

TEST(SupportPlane, ASlabJustAboveTheFloorDoesNotTiltIt) {
  // A 4 mm slab (a mat, a subject's base) lies inside the RANSAC band; the
  // robust refits leave it out.
  Scene s;
  s.slab_height = 0.004;
  const Pose T = cameraOverFloor(0.95, 25, 0);
  const auto plane = findLevelPlane(render(T, s), CameraIntrinsics::kinectV2(), guessUp());
  ASSERT_TRUE(plane);
  EXPECT_LT(angleDeg(plane->normal, T.linear().transpose() * Eigen::Vector3d::UnitZ()), 0.03);
}

TEST(SupportPlane, NoisyDepthStaysWithinAFewHundredthsOfADegree) {
  Scene s;
  s.noise_m = 0.003;
  const Pose T = cameraOverFloor(0.95, 24, -0.7);
  const auto plane = findLevelPlane(render(T, s), CameraIntrinsics::kinectV2(), guessUp());
  ASSERT_TRUE(plane);
  EXPECT_LT(angleDeg(plane->normal, T.linear().transpose() * Eigen::Vector3d::UnitZ()), 0.05);
}

TEST(SupportPlane, AWallAloneOrATinyPatchIsNoLevelPlane) {
  // Looking up at the wall: no floor in view, and the wall is 90 degrees
  // from up.
  const Pose up_look = cameraOverFloor(0.95, -20, 0);
  EXPECT_FALSE(findLevelPlane(render(up_look, Scene{}), CameraIntrinsics::kinectV2(),
                              up_look.linear().transpose() * Eigen::Vector3d::UnitZ()));
  // Floor in view but asked for a wider extent than the frame shows.
  LevelPlaneParams p;
  p.min_extent_m = 50;
  EXPECT_FALSE(findLevelPlane(render(cameraOverFloor(0.95, 25, 0), Scene{}),
                              CameraIntrinsics::kinectV2(), guessUp(), p));
  // An empty frame.
  EXPECT_FALSE(findLevelPlane(DepthImage::zeros(CameraIntrinsics::kinectV2()),
                              CameraIntrinsics::kinectV2(), guessUp()));
}

}  // namespace
}  // namespace headscan::fusion
