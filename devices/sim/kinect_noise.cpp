#include "devices/sim/kinect_noise.h"

#include <algorithm>
#include <cmath>

namespace headscan::sim {

KinectNoiseParams KinectNoiseParams::off() {
  KinectNoiseParams p;
  p.axial = p.lateral = p.grazing_dropout = p.flying_pixels = p.quantise = p.multipath = false;
  return p;
}

nlohmann::json KinectNoiseParams::toJson() const {
  return {{"model", "Fankhauser et al. 2015 (axial, lateral); Corti et al. 2016 (multipath)"},
          {"axial", axial},
          {"lateral", lateral},
          {"grazing_dropout", grazing_dropout},
          {"flying_pixels", flying_pixels},
          {"quantise", quantise},
          {"multipath", multipath},
          {"axial_scale", axial_scale},
          {"lateral_sigma_px", lateral_sigma_px},
          {"max_incidence_deg", max_incidence_deg},
          {"flying_threshold_m", flying_threshold_m},
          {"flying_probability", flying_probability},
          {"multipath_gain", multipath_gain},
          {"multipath_max_m", multipath_max_m},
          {"multipath_radius_px", multipath_radius_px},
          {"quantum_m", quantum_m}};
}

double kinectAxialSigmaM(double z_m, double theta_rad) {
  constexpr double kHalfPi = 1.5707963267948966;
  // Clamp short of pi/2, where the fit diverges; callers drop such returns anyway.
  const double theta = std::clamp(std::abs(theta_rad), 0.0, kHalfPi - 1e-3);
  const double g = theta / (kHalfPi - theta);
  const double mm = 1.5 - 0.5 * z_m + 0.3 * z_m * z_m + 0.1 * std::pow(z_m, 1.5) * g * g;
  return 1e-3 * mm;
}

}  // namespace headscan::sim
