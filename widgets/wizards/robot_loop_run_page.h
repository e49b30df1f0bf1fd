#pragma once
// Robot loop, page 2: start, stop, emergency stop; the path from odometry
// (encoder dead reckoning, engine/robot) and from the IMU with the odometry
// (the engine's causal hardware pose, engine/fusion/hardware_pose.h, the one
// the live reconstruction uses), over the simulator's true path; the
// loop-closure indicator: the robot stops once the hardware heading has
// turned 360 degrees.
//
// Phases and their buttons: before the start only Start; while running
// Stop and the emergency stop; stopped, Start (resume) and Finish; once the
// loop closed, Start (drive it again) and Finish; after an emergency stop
// only Cancel (the motors stay off until the wizard is closed; a partial
// loop cut short by the emergency stop cannot be finished).

#include <QPointF>
#include <QTimer>
#include <QWizardPage>
#include <memory>
#include <vector>

#include "engine/session/session.h"

class QLabel;
class QPushButton;

namespace headscan::studio {

class PathPlot;
class RobotLoopWizard;
class TaskRunner;

/// A simulated run as the page replays it: what the board sends (the
/// simulator's robot and IMU, devices/sim, as `headscan simulate` records
/// them), the manifest that describes the rig, and per encoder sample the
/// three positions plotted.
struct RobotRun {
  SessionManifest manifest;  // robot and sensor objects, as the simulator writes them
  std::vector<ImuSample> imu;
  std::vector<OdometrySample> odometry;
  struct Step {
    double t = 0;
    QPointF odometry;       // encoder dead reckoning (engine/robot integrateTicks)
    QPointF hardware;       // causal HardwarePoseEstimator: IMU attitude + odometry distance
    QPointF truth;          // the simulator's true base position (never fed to the estimate)
    double turned_rad = 0;  // |hardware heading - start heading|, unwrapped
  };
  std::vector<Step> steps;  // one per encoder sample
  /// First step whose hardware heading has turned a full circle; steps.size() if none.
  std::size_t closure = 0;
};

class RobotLoopRunPage : public QWizardPage {
  Q_OBJECT
 public:
  enum class Phase { Idle, Starting, Running, Stopped, Closed, Emergency };

  explicit RobotLoopRunPage(RobotLoopWizard* wizard);
  ~RobotLoopRunPage() override;
  void initializePage() override;
  void cleanupPage() override;
  /// Finish is offered once the robot has stopped (or closed the loop).
  bool isComplete() const override;

  /// Start (or resume, or after a closed loop drive it again); the first
  /// start simulates the run and its hardware poses on a worker.
  void start();
  void stop();
  void emergencyStop();
  /// Advances the replay by `seconds` of robot time (the timer's step; tests).
  void advance(double seconds);
  double time() const { return t_; }
  Phase phase() const { return phase_; }
  bool loopClosed() const { return phase_ == Phase::Closed; }
  bool stopped() const { return !timer_.isActive(); }
  bool emergency() const { return phase_ == Phase::Emergency; }
  /// Degrees the hardware heading has turned so far.
  double turnedDegrees() const;
  /// Distance (m) between the odometry's current pose and the start.
  double gap() const;
  /// Distance (m) between the plotted hardware (IMU + odometry) position and
  /// the simulator's true position now (simulator truth: shown apart).
  double hardwareError() const;
  double odometryError() const;
  /// The loop period the run page counts against (loopPeriodS of the settings).
  double loopPeriod() const;
  /// The run's samples and hardware poses (nullptr before the first start; tests).
  const RobotRun* run() const { return run_.get(); }
  TaskRunner* tasks() const { return tasks_; }
  PathPlot* plot() const { return plot_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* stopButton() const { return stop_; }
  QPushButton* emergencyButton() const { return estop_button_; }
  QLabel* statusLabel() const { return status_; }
  QLabel* closureLabel() const { return closure_; }

 private:
  void setPhase(Phase phase);
  void refresh();

  RobotLoopWizard* wizard_;
  PathPlot* plot_;
  QLabel* status_;
  QLabel* closure_;
  QLabel* truth_;
  QPushButton* start_;
  QPushButton* stop_;
  QPushButton* estop_button_;
  TaskRunner* tasks_;
  QTimer timer_;
  std::shared_ptr<RobotRun> run_;
  Phase phase_ = Phase::Idle;
  double t_ = 0;
  std::size_t shown_ = 0;  // samples of the run replayed so far (index of the last + 1)
};

}  // namespace headscan::studio
