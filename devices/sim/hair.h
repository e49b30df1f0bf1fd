#pragma once
// Hair on the simulated subject (`headscan simulate --hair`): the case where
// the paper's ICP alone drifts, at the back of the head. Two physical effects,
// each from what a Kinect v2 sees of a head of dark hair:
//  - geometry: hair hides the skull's shape under a smooth cap. Here the
//    back and top of the head (above a hairline that runs from the forehead
//    over the ears to the nape) are pushed out onto a sphere round the
//    cranium, so that part of the surface has no feature for geometric ICP
//    (a sphere is symmetric about every axis through its centre);
//  - material: dark hair absorbs the 850 nm infrared of the Kinect v2, so its
//    returns are weak. A time-of-flight pixel's range noise grows as
//    1 / sqrt(amplitude) where photon shot noise dominates (R. Lange and
//    P. Seitz, "Solid-state time-of-flight range camera", IEEE J. Quantum
//    Electronics 37(3), 2001), and the camera drops pixels whose amplitude
//    is below a confidence threshold. The amplitude of a surface of relative
//    reflectivity k seen at incidence theta is taken as k cos(theta).
// Off by default; with it off nothing of the simulator's output changes.

#include <nlohmann/json.hpp>

#include "devices/sim/scene.h"

namespace headscan::sim {

struct HairParams {
  bool enabled = false;
  /// Hair over the skull where the cap is thinnest (metres).
  double thickness_m = 0.008;
  /// Hairline: elevation (degrees) above the cap centre of the hairline at
  /// the forehead, and at the nape (below the centre: negative); between
  /// them it follows (1 + cos azimuth) / 2, so it crosses the sides near the
  /// ears' tops. Our choice for short-to-medium hair.
  double hairline_front_deg = 38.0;
  double hairline_back_deg = -40.0;
  /// Width of the blend from skin to cap across the hairline (degrees).
  double blend_deg = 10.0;
  /// Near-infrared (850 nm) reflectance of the hair relative to skin. Our
  /// estimate for dark brown or black hair: skin reflects about 0.5-0.6 at
  /// 850 nm, dark hair about 0.1-0.15 (melanin absorbs less in the near
  /// infrared than in the visible, but dark hair stays dark).
  double reflectivity = 0.22;
  /// The sensor's confidence threshold, as an amplitude relative to skin
  /// seen face on. A return needs amplitude >= this; between it and twice it
  /// the chance of a return rises linearly (pixels near the threshold
  /// flicker). For skin (k = 1) it would only act beyond 84 degrees, past
  /// the 75 degree grazing cut-off, so skin is unchanged. Our choice.
  double min_relative_amplitude = 0.1;

  /// @throws InputError naming the field that is out of range.
  void validate() const;
  nlohmann::json toJson() const;
};

/// What applyHair did, for the manifest and tests.
struct HairCap {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double radius_m = 0;
  std::size_t hair_faces = 0;
  std::size_t moved_vertices = 0;
};

/// Puts hair on the scene's subject (parts[0], world frame, upright, axis on
/// x = y = 0, face towards +y): moves the vertices above the hairline out
/// onto the cap sphere (never inwards), recomputes normals where the mesh had
/// them and gives the faces above the hairline the hair's reflectivity in
/// `parts[0].reflectivity`. `head_height_m` is the chin-to-crown height that
/// places the cap's centre. @throws InputError for invalid params.
HairCap applyHair(Scene& scene, const HairParams& params, double head_height_m);

}  // namespace headscan::sim
