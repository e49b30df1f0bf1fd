// Differential-drive kinematics: the paper's wheel speeds give a 1 m circle
// with the default geometry, dead reckoning follows an exact arc, and the
// manifest form round-trips and rejects bad fields.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/robot/differential_drive.h"

namespace headscan {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(DifferentialDrive, PaperWheelSpeedsDriveAOneMetreCircle) {
  const WheelGeometry g;
  EXPECT_NEAR(circleRadius(g, 13, 16), 1.0, 1e-12);
  EXPECT_NEAR(trackForRadius(1.0, 13, 16), g.track_m, 1e-15);
  EXPECT_NEAR(trackForRadius(0.8, 13, 16), 2 * 0.8 * 3 / 29, 1e-15);
  // v = r * mean wheel speed; the period is the circumference over v.
  const double v = g.wheel_radius_m * 14.5 * 2 * kPi / 60;
  EXPECT_NEAR(loopPeriod(g, 13, 16), 2 * kPi * 1.0 / v, 1e-9);
  EXPECT_GT(loopPeriod(g, 13, 16), 100.0);  // a slow, careful loop of about two minutes
  EXPECT_TRUE(std::isinf(circleRadius(g, 15, 15)));
  EXPECT_THROW(trackForRadius(1.0, 15, 15), std::invalid_argument);
  const BodyTwist t = bodyTwistFromWheels(g, 1.0, 2.0);
  EXPECT_NEAR(t.v_mps, 1.5 * g.wheel_radius_m, 1e-15);
  EXPECT_NEAR(t.omega_radps, g.wheel_radius_m / g.track_m, 1e-15);
}

TEST(DifferentialDrive, TicksOfAConstantCircleStayOnTheCircle) {
  const WheelGeometry g;
  // One full loop at 13 / 16 rpm is loopPeriod * rpm / 60 wheel turns.
  const double T = loopPeriod(g, 13, 16);
  const double ticksL = T * 13 / 60 * g.ticks_per_rev;
  const double ticksR = T * 16 / 60 * g.ticks_per_rev;
  for (int steps : {1, 7, 1000}) {
    PlanarPose p{1.0, 0.0, kPi / 2};  // on the circle round the origin, tangent
    std::int64_t doneL = 0, doneR = 0;
    double worst = 0;
    for (int i = 1; i <= steps; ++i) {
      const auto l = static_cast<std::int64_t>(std::llround(ticksL * i / steps));
      const auto r = static_cast<std::int64_t>(std::llround(ticksR * i / steps));
      p = integrateTicks(g, p, l - doneL, r - doneR);
      doneL = l;
      doneR = r;
      worst = std::max(worst, std::abs(std::hypot(p.x, p.y) - 1.0));
    }
    EXPECT_LT(worst, 0.01) << steps << " steps";
    EXPECT_LT(std::hypot(p.x - 1.0, p.y), 0.01) << steps << " steps";
    EXPECT_NEAR(p.heading, kPi / 2 + 2 * kPi, 0.01);
  }
  // Straight: equal ticks move along the heading.
  const PlanarPose s = integrateTicks(g, {0, 0, 0.3}, 663, 663);
  EXPECT_NEAR(std::hypot(s.x, s.y), 2 * kPi * g.wheel_radius_m, 1e-12);
  EXPECT_NEAR(std::atan2(s.y, s.x), 0.3, 1e-12);
}

TEST(DifferentialDrive, ManifestRoundTripAndErrors) {
  WheelGeometry g;
  g.wheel_radius_m = 0.04;
  g.track_m = 0.25;
  g.ticks_per_rev = 1000;
  const WheelGeometry back = wheelGeometryFromJson(toJson(g), "manifest.json");
  EXPECT_EQ(back.wheel_radius_m, 0.04);
  EXPECT_EQ(back.track_m, 0.25);
  EXPECT_EQ(back.ticks_per_rev, 1000);
  nlohmann::json j = toJson(g);
  j.erase("track_m");
  try {
    wheelGeometryFromJson(j, "s/manifest.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s/manifest.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("track_m"), std::string::npos);
  }
  j = toJson(g);
  j["wheel_radius_m"] = -1;
  EXPECT_THROW(wheelGeometryFromJson(j, "m"), InputError);
  j = toJson(g);
  j["ticks_per_rev"] = 2.5;
  EXPECT_THROW(wheelGeometryFromJson(j, "m"), InputError);
  EXPECT_THROW(wheelGeometryFromJson(nlohmann::json::array(), "m"), InputError);
}

}  // namespace
}  // namespace headscan
