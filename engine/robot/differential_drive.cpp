#include "engine/robot/differential_drive.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/core/error.h"

namespace headscan {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
double rpmToRadps(double rpm) {
  return rpm * kTwoPi / 60.0;
}
}  // namespace

std::string WheelGeometry::validate() const {
  std::ostringstream why;
  if (!std::isfinite(wheel_radius_m) || wheel_radius_m <= 0 || wheel_radius_m > 1.0) {
    why << "wheel_radius_m " << wheel_radius_m << " must be in (0, 1] m";
  } else if (!std::isfinite(track_m) || track_m <= 0 || track_m > 5.0) {
    why << "track_m " << track_m << " must be in (0, 5] m";
  } else if (ticks_per_rev <= 0 || ticks_per_rev > 1000000) {
    why << "ticks_per_rev " << ticks_per_rev << " must be in [1, 1000000]";
  }
  return why.str();
}

double WheelGeometry::metresPerTick() const {
  return kTwoPi * wheel_radius_m / ticks_per_rev;
}

BodyTwist bodyTwistFromWheels(const WheelGeometry& g, double left_radps, double right_radps) {
  const double vl = left_radps * g.wheel_radius_m;
  const double vr = right_radps * g.wheel_radius_m;
  return {0.5 * (vl + vr), (vr - vl) / g.track_m};
}

double circleRadius(const WheelGeometry& g, double left_rpm, double right_rpm) {
  if (left_rpm == right_rpm) return std::numeric_limits<double>::infinity();
  return 0.5 * g.track_m * (right_rpm + left_rpm) / (right_rpm - left_rpm);
}

double loopPeriod(const WheelGeometry& g, double left_rpm, double right_rpm) {
  const BodyTwist t = bodyTwistFromWheels(g, rpmToRadps(left_rpm), rpmToRadps(right_rpm));
  if (t.omega_radps == 0) return std::numeric_limits<double>::infinity();
  return kTwoPi / std::abs(t.omega_radps);
}

double trackForRadius(double radius_m, double left_rpm, double right_rpm) {
  if (!(radius_m > 0) || left_rpm == right_rpm)
    throw std::invalid_argument("trackForRadius: needs a positive radius and unequal speeds");
  return 2.0 * radius_m * std::abs(right_rpm - left_rpm) / (right_rpm + left_rpm);
}

PlanarPose integrateArc(const WheelGeometry& g, const PlanarPose& pose, double left_m,
                        double right_m) {
  const double ds = 0.5 * (left_m + right_m);
  const double dtheta = (right_m - left_m) / g.track_m;
  PlanarPose out = pose;
  if (std::abs(dtheta) < 1e-12) {
    out.x += ds * std::cos(pose.heading);
    out.y += ds * std::sin(pose.heading);
  } else {
    // Constant curvature over the step: the chord of the arc of radius ds/dtheta.
    const double r = ds / dtheta;
    out.x += r * (std::sin(pose.heading + dtheta) - std::sin(pose.heading));
    out.y -= r * (std::cos(pose.heading + dtheta) - std::cos(pose.heading));
  }
  out.heading = pose.heading + dtheta;
  return out;
}

PlanarPose integrateTicks(const WheelGeometry& g, const PlanarPose& pose, std::int64_t d_left,
                          std::int64_t d_right) {
  const double m = g.metresPerTick();
  return integrateArc(g, pose, static_cast<double>(d_left) * m, static_cast<double>(d_right) * m);
}

nlohmann::json toJson(const WheelGeometry& g) {
  return {{"wheel_radius_m", g.wheel_radius_m},
          {"track_m", g.track_m},
          {"ticks_per_rev", g.ticks_per_rev}};
}

WheelGeometry wheelGeometryFromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, "robot: expected an object");
  WheelGeometry g;
  auto number = [&](const char* key, double& out) {
    if (!j.contains(key)) throw InputError(source, std::string("robot.") + key + " is missing");
    if (!j[key].is_number())
      throw InputError(source, std::string("robot.") + key + " is not a number");
    out = j[key].get<double>();
  };
  number("wheel_radius_m", g.wheel_radius_m);
  number("track_m", g.track_m);
  if (!j.contains("ticks_per_rev") || !j["ticks_per_rev"].is_number_integer())
    throw InputError(source, "robot.ticks_per_rev is missing or not an integer");
  const auto ticks = j["ticks_per_rev"].get<std::int64_t>();
  if (ticks <= 0 || ticks > 1000000)
    throw InputError(source, "robot.ticks_per_rev " + std::to_string(ticks) + " is out of range");
  g.ticks_per_rev = static_cast<int>(ticks);
  if (const std::string why = g.validate(); !why.empty()) throw InputError(source, "robot." + why);
  return g;
}

}  // namespace headscan
