#pragma once
// The Kinect v2 depth noise model of the simulator. Every effect can be
// switched off on its own so tests can check each against its source.
//
// Sources (docs/simulator.md lists each number):
//  - axial and lateral noise: P. Fankhauser, M. Bloesch, D. Rodriguez,
//    R. Kaestner, M. Hutter, R. Siegwart, "Kinect v2 for mobile robot
//    navigation: evaluation and modeling", ICAR 2015. Axial noise (mm)
//      sigma_z(z, theta) = 1.5 - 0.5 z + 0.3 z^2 + 0.1 z^1.5 theta^2 / (pi/2 - theta)^2
//    with z the distance in metres and theta the angle between the ray and
//    the surface normal; lateral noise of about one pixel.
//  - no return beyond a grazing angle of about 75 degrees, flying (mixed)
//    pixels at depth discontinuities: the same paper's observations.
//  - multipath: D. Corti, G. Giancola, G. Mastorio, A. Sarti, "A
//    metrological characterization of the Kinect V2 time-of-flight camera",
//    Robotics and Autonomous Systems 75, 2016: in concave regions light
//    reflected twice makes the measured distance longer.
//  - 1 mm quantisation: the Kinect v2 reports whole millimetres.

#include <nlohmann/json.hpp>

namespace headscan::sim {

struct KinectNoiseParams {
  bool axial = true;            // Fankhauser axial sigma_z(z, theta)
  bool lateral = true;          // jitter of the ray's pixel position
  bool grazing_dropout = true;  // no return beyond max_incidence_deg
  bool flying_pixels = true;    // mixed depths at discontinuities
  bool quantise = true;         // round to quantum_m
  bool multipath = false;       // Corti et al. bias in concave regions (off unless asked)

  double axial_scale = 1.0;          // multiplies sigma_z (1 = the published fit)
  double lateral_sigma_px = 1.0;     // standard deviation of the pixel jitter
  double max_incidence_deg = 75.0;   // beyond this angle to the normal: no return
  double flying_threshold_m = 0.03;  // a neighbour this much nearer/farther is a discontinuity
  double flying_probability = 0.5;   // chance that an edge pixel is mixed
  double multipath_gain = 0.5;       // bias = gain * concavity depth (metres)
  double multipath_max_m = 0.008;    // bias never exceeds this
  int multipath_radius_px = 4;       // neighbourhood that defines concavity
  double quantum_m = 0.001;          // output resolution
  /// Confidence threshold as an amplitude relative to skin face on, for faces
  /// whose reflectivity is below 1 (hair.h); not in toJson, which describes
  /// the reference surface: the manifest's scene.hair records it.
  double min_relative_amplitude = 0.1;

  /// Every effect off: the ideal sensor (depth exact up to float rounding).
  static KinectNoiseParams off();
  /// The published Kinect v2 model (the defaults).
  static KinectNoiseParams kinect2() { return {}; }

  nlohmann::json toJson() const;
};

/// Fankhauser et al. 2015 axial standard deviation in metres for a surface at
/// `z_m` metres seen at `theta_rad` to its normal (theta in [0, pi/2)).
double kinectAxialSigmaM(double z_m, double theta_rad);

}  // namespace headscan::sim
