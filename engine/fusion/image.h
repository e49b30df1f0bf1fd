#pragma once
// Small image buffers of the fusion pipeline. They are sized once and reused
// frame after frame: allocating megabytes per frame costs page faults
// (about 17 ms a frame measured on this machine), so `resize` keeps memory.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

#include "engine/core/camera.h"

namespace headscan::fusion {

template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> data;

  /// Keeps the allocation when the size does not change.
  void resize(int w, int h) {
    width = w;
    height = h;
    data.resize(static_cast<std::size_t>(w) * h);
  }
  T& operator()(int u, int v) { return data[static_cast<std::size_t>(v) * width + u]; }
  const T& operator()(int u, int v) const { return data[static_cast<std::size_t>(v) * width + u]; }
  T* row(int v) { return data.data() + static_cast<std::size_t>(v) * width; }
  const T* row(int v) const { return data.data() + static_cast<std::size_t>(v) * width; }
};

/// Depth in metres, 0 = no measurement.
using DepthMap = Image<float>;
/// Points or normals; an invalid entry has x = NaN (see `invalidPoint`).
using PointMap = Image<Eigen::Vector3f>;

inline Eigen::Vector3f invalidPoint() {
  return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
}
inline bool isValid(const Eigen::Vector3f& p) {
  return p.x() == p.x();
}

/// Float intrinsics for the inner loops.
struct PinholeF {
  int width = 0;
  int height = 0;
  float fx = 1, fy = 1, cx = 0, cy = 0;

  static PinholeF from(const CameraIntrinsics& c) {
    return {c.width,
            c.height,
            static_cast<float>(c.fx),
            static_cast<float>(c.fy),
            static_cast<float>(c.cx),
            static_cast<float>(c.cy)};
  }
};

}  // namespace headscan::fusion
