#include "engine/core/camera.h"

#include <cmath>
#include <sstream>

namespace headscan {

std::string CameraIntrinsics::validate() const {
  std::ostringstream why;
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    why << "image size " << width << " x " << height << " is out of range";
  } else if (!std::isfinite(fx) || !std::isfinite(fy) || fx <= 0 || fy <= 0) {
    why << "focal lengths (" << fx << ", " << fy << ") must be finite and positive";
  } else if (!std::isfinite(cx) || !std::isfinite(cy)) {
    why << "principal point (" << cx << ", " << cy << ") must be finite";
  } else if (!std::isfinite(min_depth_m) || !std::isfinite(max_depth_m) || min_depth_m < 0 ||
             max_depth_m <= min_depth_m) {
    why << "depth range [" << min_depth_m << ", " << max_depth_m << "] m is invalid";
  }
  return why.str();
}

CameraIntrinsics CameraIntrinsics::downsampled(int level) const {
  CameraIntrinsics c = *this;
  for (int i = 0; i < level; ++i) {
    c.width /= 2;
    c.height /= 2;
    c.fx *= 0.5;
    c.fy *= 0.5;
    // Pixel centres: the centre of pixel 0 of the half image is at 0.5 of the full one.
    c.cx = (c.cx + 0.5) * 0.5 - 0.5;
    c.cy = (c.cy + 0.5) * 0.5 - 0.5;
  }
  return c;
}

DepthImage DepthImage::zeros(const CameraIntrinsics& intrinsics, double units_per_metre) {
  DepthImage d;
  d.intrinsics = intrinsics;
  d.units_per_metre = units_per_metre;
  d.data.assign(static_cast<std::size_t>(intrinsics.width) * intrinsics.height, 0);
  return d;
}

Pose poseFromTranslationQuaternion(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Pose p = Pose::Identity();
  p.linear() = q.normalized().toRotationMatrix();
  p.translation() = t;
  return p;
}

Pose lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // camera y points down in the image
  Pose p = Pose::Identity();
  p.linear().col(0) = x;
  p.linear().col(1) = y;
  p.linear().col(2) = z;
  p.translation() = eye;
  return p;
}

double rotationAngleBetween(const Pose& a, const Pose& b) {
  const Eigen::AngleAxisd d(a.linear().transpose() * b.linear());
  return std::abs(d.angle());
}

double translationDistanceBetween(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace headscan
