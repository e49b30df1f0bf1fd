#pragma once
// What the session and recorder benchmarks share: a depth frame that looks
// like a head in front of a wall (so the PNG encoder does realistic work) and
// the timing helpers their tables use.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/core/camera.h"

namespace headscan::bench {

using Clock = std::chrono::steady_clock;

inline double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

/// Frame `frame` of a synthetic scan: a head at 1 m drifting sideways, a wall
/// at 2.4 m, a sensor-like ripple, and holes (scattered and at the head's rim).
inline DepthImage syntheticFrame(const CameraIntrinsics& c, int frame) {
  DepthImage d = DepthImage::zeros(c);
  const double cxHead = c.width * (0.5 + 0.1 * std::sin(frame * 0.05));
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const double du = (u - cxHead) / 110.0, dv = (v - c.height * 0.45) / 140.0;
      const double r2 = du * du + dv * dv;
      double m = r2 < 1.0 ? 1.0 - 0.12 * std::sqrt(1.0 - r2) : 2.4;
      m += 0.002 * std::sin(u * 0.7 + frame) * std::cos(v * 0.3);
      const bool hole = ((u * 31 + v * 17 + frame * 7) % 97) == 0 || (r2 > 0.97 && r2 < 1.03);
      d.data[static_cast<std::size_t>(v) * c.width + u] =
          hole ? 0 : static_cast<std::uint16_t>(std::lround(m * 1000.0));
    }
  }
  return d;
}

/// The p-quantile (0..1) of `v`, nearest rank below; 0 for no values.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1))];
}

}  // namespace headscan::bench
