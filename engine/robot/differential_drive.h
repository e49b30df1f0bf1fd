#pragma once
// Kinematics of the scanning robot of the paper: a two-wheel differential
// drive whose wheels turn at constant, different speeds (13 and 16 rpm under
// PID control) so that it drives a circle round the subject. The simulator
// uses it to move the robot; the reconstruction uses the same geometry (read
// from the session manifest's `robot` object) to turn encoder ticks into
// odometry.
//
// Frames: the robot's base frame has x forward, y to the left, z up; its
// origin is the midpoint of the wheel axle on the floor. Planar poses are
// (x, y, heading) in the world's floor plane (z up), metres and radians.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace headscan {

/// Wheel geometry and encoders. Defaults: the design of docs/simulator.md,
/// chosen so that 13 / 16 rpm drive a circle of 1.0 m radius.
struct WheelGeometry {
  double wheel_radius_m = 0.0325;  // a 65 mm wheel, the common small-robot size
  double track_m = 6.0 / 29.0;     // axle length between wheel contacts; R = 1 m at 13/16 rpm
  int ticks_per_rev = 663;         // encoder pulses per wheel turn (the paper)

  /// Empty when usable, otherwise what is wrong.
  std::string validate() const;
  /// Metres of floor per encoder tick.
  double metresPerTick() const;
};

/// Body velocity of the base from wheel angular speeds (rad/s, positive
/// drives forward): forward speed (m/s) and yaw rate (rad/s, positive turns left).
struct BodyTwist {
  double v_mps = 0;
  double omega_radps = 0;
};
BodyTwist bodyTwistFromWheels(const WheelGeometry& g, double left_radps, double right_radps);

/// Radius (metres) of the circle the axle midpoint drives at constant wheel
/// speeds; positive when the centre is on the left. Infinite for equal speeds.
double circleRadius(const WheelGeometry& g, double left_rpm, double right_rpm);

/// Seconds for one full circle at constant wheel speeds (infinite when straight).
double loopPeriod(const WheelGeometry& g, double left_rpm, double right_rpm);

/// The track that makes `left_rpm`/`right_rpm` drive a circle of `radius_m`
/// (independent of the wheel radius). @throws std::invalid_argument when the
/// speeds are equal or the radius is not positive.
double trackForRadius(double radius_m, double left_rpm, double right_rpm);

struct PlanarPose {
  double x = 0;
  double y = 0;
  double heading = 0;  // radians, from world +x towards +y
};

/// Dead reckoning from encoder ticks: advances `pose` by the wheel
/// displacements of (d_left, d_right) ticks. Uses the exact arc for a
/// constant-curvature step (not the Euler approximation), so a long step of a
/// constant-speed circle stays on the circle.
PlanarPose integrateTicks(const WheelGeometry& g, const PlanarPose& pose, std::int64_t d_left,
                          std::int64_t d_right);

/// Same for wheel displacements in metres along the floor.
PlanarPose integrateArc(const WheelGeometry& g, const PlanarPose& pose, double left_m,
                        double right_m);

/// The manifest form: {"wheel_radius_m", "track_m", "ticks_per_rev"}.
nlohmann::json toJson(const WheelGeometry& g);
/// @throws InputError naming `source` and the missing or invalid field.
WheelGeometry wheelGeometryFromJson(const nlohmann::json& j, const std::string& source);

}  // namespace headscan
