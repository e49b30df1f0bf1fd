#include "devices/cameras/depth_conversion.h"

#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace headscan::cameras {

namespace {

void checkSize(int width, int height, const CameraIntrinsics& in, const char* source) {
  if (width != in.width || height != in.height)
    throw InputError(std::string(source), "depth frame is " + std::to_string(width) + " x " +
                                              std::to_string(height) + ", the camera reported " +
                                              std::to_string(in.width) + " x " +
                                              std::to_string(in.height));
}

/// Millimetres in the working range, or 0.
std::uint16_t toMillimetres(double mm, const CameraIntrinsics& in) {
  if (!(mm > 0) || !std::isfinite(mm)) return 0;
  if (mm < in.min_depth_m * 1000.0 || mm > in.max_depth_m * 1000.0) return 0;
  const double r = std::round(mm);
  return r > 65535.0 ? 0 : static_cast<std::uint16_t>(r);
}

}  // namespace

DepthImage depthFromUint16(const std::uint16_t* data, int width, int height,
                           std::size_t stride_bytes, double units_per_metre,
                           const CameraIntrinsics& intrinsics, const char* source) {
  checkSize(width, height, intrinsics, source);
  if (!(units_per_metre > 0) || !std::isfinite(units_per_metre))
    throw InputError(std::string(source), "depth units per metre must be positive");
  if (stride_bytes < static_cast<std::size_t>(width) * sizeof(std::uint16_t))
    throw InputError(std::string(source), "row stride of " + std::to_string(stride_bytes) +
                                              " bytes is shorter than a row of " +
                                              std::to_string(width) + " pixels");
  if (!data) throw InputError(std::string(source), "depth frame has no data");
  DepthImage d = DepthImage::zeros(intrinsics, 1000.0);
  const double toMm = 1000.0 / units_per_metre;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  for (int v = 0; v < height; ++v) {
    const auto* row = reinterpret_cast<const std::uint16_t*>(bytes + v * stride_bytes);
    std::uint16_t* out = d.data.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u)
      out[u] = row[u] == 0 ? 0 : toMillimetres(row[u] * toMm, intrinsics);
  }
  return d;
}

DepthImage depthFromFloatMillimetres(const float* data, int width, int height,
                                     const CameraIntrinsics& intrinsics, const char* source) {
  checkSize(width, height, intrinsics, source);
  if (!data) throw InputError(std::string(source), "depth frame has no data");
  DepthImage d = DepthImage::zeros(intrinsics, 1000.0);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  for (std::size_t i = 0; i < n; ++i)
    d.data[i] = toMillimetres(data[i], intrinsics);
  return d;
}

CameraIntrinsics intrinsicsFromFieldOfView(int width, int height, double horizontal_fov_rad,
                                           double vertical_fov_rad, double min_depth_m,
                                           double max_depth_m, const char* source) {
  constexpr double kPi = 3.14159265358979323846;
  for (const double fov : {horizontal_fov_rad, vertical_fov_rad}) {
    if (!(fov > 0.01 && fov < kPi - 0.01))
      throw InputError(std::string(source),
                       "field of view " + std::to_string(fov) + " rad is not in (0, pi)");
  }
  CameraIntrinsics in;
  in.width = width;
  in.height = height;
  in.fx = 0.5 * width / std::tan(0.5 * horizontal_fov_rad);
  in.fy = 0.5 * height / std::tan(0.5 * vertical_fov_rad);
  in.cx = 0.5 * (width - 1);
  in.cy = 0.5 * (height - 1);
  in.min_depth_m = min_depth_m;
  in.max_depth_m = max_depth_m;
  if (const std::string why = in.validate(); !why.empty())
    throw InputError(std::string(source), "camera reports unusable intrinsics: " + why);
  return in;
}

std::int64_t TickUnwrapper::unwrap(std::uint32_t ticks) {
  if (started_ && ticks < last_ && last_ - ticks > 0x80000000u) high_ += std::int64_t{1} << 32;
  started_ = true;
  last_ = ticks;
  return high_ + ticks;
}

}  // namespace headscan::cameras
