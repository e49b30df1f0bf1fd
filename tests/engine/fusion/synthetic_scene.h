#pragma once
// Analytic scenes for the fusion tests: spheres, planes and boxes rendered
// into depth images by exact ray casting, so every test knows the true
// surface and the true pose.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/core/camera.h"

namespace headscan::fusion::test {

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
};
/// The half space n.x < offset is solid; the surface is n.x = offset.
struct Plane {
  Eigen::Vector3d normal;
  double offset;
};

struct Scene {
  std::vector<Sphere> spheres;
  std::vector<Plane> planes;

  /// Nearest hit distance along the unit ray, or +inf.
  double intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Sphere& s : spheres) {
      const Eigen::Vector3d oc = o - s.centre;
      const double b = oc.dot(d);
      const double c = oc.squaredNorm() - s.radius * s.radius;
      const double disc = b * b - c;
      if (disc < 0) continue;
      const double sq = std::sqrt(disc);
      double t = -b - sq;
      if (t <= 1e-9) t = -b + sq;
      if (t > 1e-9 && t < best) best = t;
    }
    for (const Plane& p : planes) {
      const double den = p.normal.dot(d);
      if (std::fabs(den) < 1e-12) continue;
      const double t = (p.offset - p.normal.dot(o)) / den;
      if (t > 1e-9 && t < best) best = t;
    }
    return best;
  }

  /// Depth image (z along the optical axis) seen from T_world_camera;
  /// `units_per_metre` 10000 gives 0.1 mm steps (exact enough for 0.5 mm tests).
  DepthImage render(const CameraIntrinsics& K, const Pose& T_world_camera,
                    double units_per_metre = 10000.0) const {
    DepthImage img = DepthImage::zeros(K, units_per_metre);
    const Eigen::Matrix3d R = T_world_camera.linear();
    const Eigen::Vector3d o = T_world_camera.translation();
    for (int v = 0; v < K.height; ++v) {
      for (int u = 0; u < K.width; ++u) {
        const Eigen::Vector3d ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
        const double len = ray.norm();
        const double t = intersect(o, R * ray / len);
        if (!std::isfinite(t)) continue;
        const double z = t / len;
        if (z < K.min_depth_m || z > K.max_depth_m) continue;
        const double units = std::round(z * units_per_metre);
        if (units >= 1 && units <= 65535)
          img.data[static_cast<std::size_t>(v) * K.width + u] = static_cast<std::uint16_t>(units);
      }
    }
    return img;
  }
};

/// A tabletop: the table z = 0 (world z up) and spheres of different sizes on
/// it, so that no motion leaves the scene unchanged (ICP is well posed).
inline Scene tabletop() {
  Scene s;
  s.planes.push_back({Eigen::Vector3d::UnitZ(), 0.0});
  s.spheres.push_back({{0.0, 0.0, 0.08}, 0.08});
  s.spheres.push_back({{0.12, 0.05, 0.04}, 0.04});
  s.spheres.push_back({{-0.08, 0.11, 0.05}, 0.05});
  s.spheres.push_back({{-0.05, -0.12, 0.03}, 0.03});
  return s;
}

/// A camera on a circle of `radius` round the origin at `height`, looking at
/// the point (0, 0, 0.05), at `angle` radians.
inline Pose orbitPose(double angle, double radius = 0.7, double height = 0.45) {
  const Eigen::Vector3d eye(radius * std::cos(angle), radius * std::sin(angle), height);
  return lookAt(eye, Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::UnitZ());
}

/// The Kinect v2 camera with a near limit of 0.3 m (the test scenes are close).
inline CameraIntrinsics testCamera() {
  CameraIntrinsics K = CameraIntrinsics::kinectV2();
  K.min_depth_m = 0.3;
  return K;
}

}  // namespace headscan::fusion::test
