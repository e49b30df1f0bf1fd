#pragma once
// Robot loop, page 2: start, stop, emergency stop; the path from odometry
// (encoder dead reckoning, engine/robot) and from the IMU's heading with the
// odometry's distance, against the simulator's true path; the loop-closure
// indicator (a full turn and back within 10 cm of the start).

#include <QPointF>
#include <QTimer>
#include <QWizardPage>
#include <memory>
#include <vector>

#include "engine/robot/differential_drive.h"

class QLabel;
class QPushButton;

namespace headscan::studio {

class PathPlot;
class RobotLoopWizard;
class TaskRunner;
struct RobotRun;

class RobotLoopRunPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit RobotLoopRunPage(RobotLoopWizard* wizard);
  ~RobotLoopRunPage() override;
  void initializePage() override;
  void cleanupPage() override;

  /// Start (or resume) driving; the first start simulates the run on a worker.
  void start();
  void stop();
  void emergencyStop();
  /// Advances the replay by `seconds` of robot time (the timer's step; tests).
  void advance(double seconds);
  double time() const { return t_; }
  bool loopClosed() const { return closed_; }
  bool stopped() const { return !timer_.isActive(); }
  bool emergency() const { return estop_; }
  /// Distance (m) between the odometry's current pose and the start.
  double gap() const;
  TaskRunner* tasks() const { return tasks_; }
  PathPlot* plot() const { return plot_; }

 private:
  void refresh();

  RobotLoopWizard* wizard_;
  PathPlot* plot_;
  QLabel* status_;
  QLabel* closure_;
  QPushButton* start_;
  QPushButton* stop_;
  QPushButton* estop_button_;
  TaskRunner* tasks_;
  QTimer timer_;
  std::shared_ptr<RobotRun> run_;
  double t_ = 0;
  std::size_t next_odo_ = 0, next_imu_ = 0, next_state_ = 0;
  PlanarPose odo_pose_, start_pose_;
  double imu_heading_ = 0, swept_ = 0;
  QPointF imu_pos_;
  std::vector<QPointF> odo_path_, imu_path_, true_path_;
  bool closed_ = false;
  bool estop_ = false;
};

}  // namespace headscan::studio
