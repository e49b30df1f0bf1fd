#pragma once
// From what a camera driver hands out to the engine's depth image (16-bit
// millimetres, 0 = no measurement), and pinhole intrinsics from what drivers
// report. Pure functions, so the conversions of every camera are tested on
// machines without the camera or its library.

#include <cstddef>
#include <cstdint>

#include "engine/core/camera.h"

namespace headscan::cameras {

/// A 16-bit depth buffer at `units_per_metre` (OpenNI2: 1000 for
/// PIXEL_FORMAT_DEPTH_1_MM, 10000 for DEPTH_100_UM) to millimetres, rounding
/// to nearest. `stride_bytes` is the distance between rows (>= 2 * width).
/// Values outside the intrinsics' depth range become 0 (no measurement).
/// @throws InputError naming `source` when the sizes do not match the
/// intrinsics, the stride is too small or `units_per_metre` is not positive.
DepthImage depthFromUint16(const std::uint16_t* data, int width, int height,
                           std::size_t stride_bytes, double units_per_metre,
                           const CameraIntrinsics& intrinsics, const char* source);

/// libfreenect2's depth frame (float millimetres; non-positive, NaN and
/// infinite are "no data") to 16-bit millimetres, rounding to nearest;
/// values outside the intrinsics' depth range become 0.
/// @throws InputError naming `source` when the sizes do not match.
DepthImage depthFromFloatMillimetres(const float* data, int width, int height,
                                     const CameraIntrinsics& intrinsics, const char* source);

/// Pinhole intrinsics from the horizontal and vertical fields of view
/// (radians; what OpenNI2's VideoStream reports), principal point at the
/// image centre ((w - 1) / 2, (h - 1) / 2: OpenCV's convention that the first
/// pixel's centre is 0). @throws InputError naming `source` for a size or
/// angle out of range.
CameraIntrinsics intrinsicsFromFieldOfView(int width, int height, double horizontal_fov_rad,
                                           double vertical_fov_rad, double min_depth_m,
                                           double max_depth_m, const char* source);

/// Unwraps a device's 32-bit tick counter into a 64-bit one (Kinect v2
/// timestamps wrap after 2^32 ticks of 0.1 ms, about 5 days).
class TickUnwrapper {
 public:
  std::int64_t unwrap(std::uint32_t ticks);

 private:
  bool started_ = false;
  std::uint32_t last_ = 0;
  std::int64_t high_ = 0;
};

}  // namespace headscan::cameras
