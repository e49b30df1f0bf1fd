#pragma once
// Robot loop wizard: the robot of the paper (two-wheel drive, 13 and 16 rpm
// under PID, 663-pulse encoders, a circle of about 1 m) driven round the
// subject. The setup page shows what the wheel speeds and geometry give
// (engine/robot); the run page drives the simulated robot and plots its
// path from odometry and from the IMU's heading, with a loop-closure
// indicator. Live robots come with the devices layer.

#include <QWizard>

#include "engine/robot/differential_drive.h"
#include "widgets/studio_context.h"

namespace headscan::studio {

class RobotLoopSetupPage;
class RobotLoopRunPage;

struct RobotLoopSettings {
  double radius_m = 1.0;
  double left_rpm = 13.0, right_rpm = 16.0;
  double sensor_height_m = 1.1;
  double replay_speed = 20.0;  // simulated seconds per wall-clock second
};

/// The wheels of the settings: the default geometry with the axle track that
/// makes the wheel speeds drive the circle's radius (engine/robot
/// trackForRadius). @throws std::invalid_argument for equal speeds.
WheelGeometry loopWheels(const RobotLoopSettings& s);
/// Seconds of one loop at the settings' wheel speeds (engine/robot
/// loopPeriod): the one figure the setup page announces and the run page
/// counts against.
double loopPeriodS(const RobotLoopSettings& s);

class RobotLoopWizard : public QWizard {
  Q_OBJECT
 public:
  enum { SetupPage, RunPage };
  RobotLoopWizard(const StudioContext& context, QWidget* parent = nullptr);
  ~RobotLoopWizard() override;
  const StudioContext& context() const { return context_; }
  RobotLoopSettings& settings() { return settings_; }
  RobotLoopSetupPage* setupPage() const { return setup_; }
  RobotLoopRunPage* runPage() const { return run_; }
  /// Stops the robot (the motors, a start in progress) and closes.
  void reject() override;

 private:
  StudioContext context_;
  RobotLoopSettings settings_;
  RobotLoopSetupPage* setup_;
  RobotLoopRunPage* run_;
};

}  // namespace headscan::studio
