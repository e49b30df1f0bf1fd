#pragma once
// Pinhole camera intrinsics, depth images and rigid poses.
// Frames (see docs/conventions.md): the camera looks down +z, x right, y down.
// A pose is T_world_camera: it maps camera coordinates to world coordinates.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace headscan {

using Pose = Eigen::Isometry3d;

struct CameraIntrinsics {
  int width = 512;
  int height = 424;
  double fx = 365.5;  // pixels
  double fy = 365.5;
  double cx = 254.9;
  double cy = 205.4;
  double min_depth_m = 0.5;
  double max_depth_m = 4.5;

  /// The Kinect v2 depth camera's defaults (design sketch).
  static CameraIntrinsics kinectV2() { return {}; }
  /// TUM RGB-D freiburg3 (published values, no distortion), 640 x 480.
  static CameraIntrinsics tumFreiburg3() {
    return {640, 480, 535.4, 539.2, 320.1, 247.6, 0.3, 6.0};
  }

  /// Empty string when usable, otherwise what is wrong (for messages).
  std::string validate() const;

  Eigen::Vector3d unproject(double u, double v, double depth_m) const {
    return {(u - cx) * depth_m / fx, (v - cy) * depth_m / fy, depth_m};
  }
  /// Pixel coordinates (u, v) of a point in the camera frame (z > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }
  /// The same camera at 1/2^level resolution (image pyramids).
  CameraIntrinsics downsampled(int level) const;
};

/// A depth frame as the Kinect v2 gives it: 16-bit, 0 = no measurement.
/// `units_per_metre` is 1000 for millimetres (Kinect, our sessions) and 5000
/// for TUM RGB-D; `metres(i)` converts.
struct DepthImage {
  CameraIntrinsics intrinsics;
  std::vector<std::uint16_t> data;  // row-major, width * height
  double units_per_metre = 1000.0;

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  std::uint16_t at(int u, int v) const { return data[static_cast<std::size_t>(v) * width() + u]; }
  double metres(int u, int v) const { return at(u, v) / units_per_metre; }
  /// Allocates a zero image of the intrinsics' size.
  static DepthImage zeros(const CameraIntrinsics& intrinsics, double units_per_metre = 1000.0);
};

/// Poses from translation (metres) and unit quaternion (x, y, z, w as TUM writes it).
Pose poseFromTranslationQuaternion(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);

/// A camera pose that looks from `eye` at `target`, with image "up" (-y of the
/// camera) as close to `up` as possible.
Pose lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
            const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// Rotation angle (radians) and translation distance (metres) between poses.
double rotationAngleBetween(const Pose& a, const Pose& b);
double translationDistanceBetween(const Pose& a, const Pose& b);

}  // namespace headscan
