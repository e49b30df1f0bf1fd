#pragma once
// Deterministic test content for sessions: depth frames whose every pixel is
// a function of the frame number, so a reader's image can be checked whole.

#include <string>

#include "engine/core/camera.h"
#include "engine/session/session.h"

namespace headscan::test {

/// A small camera (keeps PNG writing fast) that passes validate().
inline CameraIntrinsics smallCamera() {
  CameraIntrinsics c;
  c.width = 64;
  c.height = 48;
  c.fx = c.fy = 50.0;
  c.cx = 31.5;
  c.cy = 23.5;
  return c;
}

inline SessionManifest testManifest() {
  SessionManifest m;
  m.device = "test-device";
  m.serial = "SN-42";
  m.intrinsics = smallCamera();
  m.depth_units_per_metre = 1000.0;
  m.frame_rate_hz = 30.0;
  m.clock_offset_s = 0.0125;
  m.robot = {{"wheel_radius_m", 0.033}, {"ticks_per_rev", 663}};
  m.sensor = {{"imu_rate_hz", 100}};
  return m;
}

/// Depth in millimetres: a ramp that differs per frame, with holes (0).
inline DepthImage patternFrame(const CameraIntrinsics& c, int frame) {
  DepthImage d = DepthImage::zeros(c, 1000.0);
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const int value = (u * 7 + v * 13 + frame * 101) % 4000;
      d.data[static_cast<std::size_t>(v) * c.width + u] =
          static_cast<std::uint16_t>(value < 100 ? 0 : value + 500);
    }
  }
  return d;
}

inline bool containsText(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

/// True when some warning contains `needle`.
inline bool anyWarningContains(const Session& s, const std::string& needle) {
  for (const auto& w : s.warnings()) {
    if (containsText(w, needle)) return true;
  }
  return false;
}

}  // namespace headscan::test
