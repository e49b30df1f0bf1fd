#include "widgets/wizards/robot_loop_run_page.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "devices/sim/imu_sim.h"
#include "devices/sim/robot_sim.h"
#include "widgets/log_widget.h"
#include "widgets/path_plot.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/wizards/robot_loop_wizard.h"

namespace headscan::studio {

/// The simulated run: the robot's states and encoder counts, the IMU.
struct RobotRun {
  sim::RobotTrajectory trajectory;
  std::vector<ImuSample> imu;
  Eigen::Matrix3d mount = Eigen::Matrix3d::Identity();  // base <- camera rotation
  double period_s = 0;
};

RobotLoopRunPage::RobotLoopRunPage(RobotLoopWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Driving the loop"));
  setSubTitle(tr(
      "Blue: odometry from the encoders. Orange: the IMU's heading with the odometry's distance. "
      "Grey: the simulator's true path."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QHBoxLayout(this);
  plot_ = new PathPlot(this);
  layout->addWidget(plot_, 1);
  auto* side = new QVBoxLayout();
  start_ = new QPushButton(tr("Start"), this);
  stop_ = new QPushButton(tr("Stop"), this);
  estop_button_ = new QPushButton(tr("EMERGENCY STOP"), this);
  estop_button_->setObjectName(QStringLiteral("emergencyStop"));
  estop_button_->setStyleSheet(QStringLiteral(
      "QPushButton { background: #c0392b; color: white; font-weight: bold; padding: 10px; }"));
  estop_button_->setShortcut(QKeySequence(Qt::Key_Space));
  side->addWidget(start_);
  side->addWidget(stop_);
  side->addWidget(estop_button_);
  closure_ = new QLabel(this);
  closure_->setObjectName(QStringLiteral("loopClosure"));
  closure_->setWordWrap(true);
  closure_->setMinimumWidth(300);
  side->addWidget(closure_);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  side->addWidget(status_);
  side->addWidget(new TaskStatus(tasks_, this));
  side->addStretch(1);
  layout->addLayout(side);
  timer_.setInterval(33);
  connect(&timer_, &QTimer::timeout, this,
          [this] { advance(wizard_->settings().replay_speed * 0.033); });
  connect(start_, &QPushButton::clicked, this, &RobotLoopRunPage::start);
  connect(stop_, &QPushButton::clicked, this, &RobotLoopRunPage::stop);
  connect(estop_button_, &QPushButton::clicked, this, &RobotLoopRunPage::emergencyStop);
  connect(tasks_, &TaskRunner::failed, this, [this](const QString&, const QString& m) {
    status_->setText(tr("The robot could not start: %1").arg(m));
    wizard_->context().log->error(m);
  });
}

RobotLoopRunPage::~RobotLoopRunPage() = default;

void RobotLoopRunPage::initializePage() {
  run_.reset();
  t_ = 0;
  estop_ = false;
  closed_ = false;
  plot_->clear();
  plot_->setExtent(wizard_->settings().radius_m * 1.4);
  closure_->setText(tr("Loop open"));
  status_->setText(tr("Press Start."));
}

void RobotLoopRunPage::cleanupPage() {
  timer_.stop();
  tasks_->cancel();
}

void RobotLoopRunPage::start() {
  if (estop_ || tasks_->busy()) return;
  if (run_) {
    timer_.start();
    return;
  }
  const RobotLoopSettings s = wizard_->settings();
  tasks_->run<std::shared_ptr<RobotRun>>(
      tr("Starting the robot"),
      [s](const Progress& progress) {
        sim::RobotParams params;
        params.left_rpm = s.left_rpm;
        params.right_rpm = s.right_rpm;
        params.circle_radius_m = s.radius_m;
        params.wheels.track_m = trackForRadius(s.radius_m, s.left_rpm, s.right_rpm);
        auto run = std::make_shared<RobotRun>();
        run->period_s = loopPeriod(params.wheels, s.left_rpm, s.right_rpm);
        // A little more than one loop, as a scan drives past the start.
        run->trajectory = sim::simulateRobot(params, run->period_s * 1.08, 1);
        progress.checkCancelled();
        const Pose mount =
            sim::cameraMount(params, s.sensor_height_m, Eigen::Vector3d(0, 0, s.sensor_height_m));
        run->mount = mount.linear();
        run->imu = sim::simulateImu(sim::ImuParams{}, run->trajectory, mount, 1).samples;
        return run;
      },
      [this](std::shared_ptr<RobotRun>& run) {
        run_ = run;
        const auto& states = run_->trajectory.states();
        start_pose_ = odo_pose_ = states.front().pose;
        imu_heading_ = start_pose_.heading;
        imu_pos_ = QPointF(start_pose_.x, start_pose_.y);
        next_odo_ = next_imu_ = next_state_ = 0;
        swept_ = 0;
        odo_path_ = {imu_pos_};
        imu_path_ = {imu_pos_};
        true_path_ = {imu_pos_};
        timer_.start();
      });
}

void RobotLoopRunPage::stop() {
  timer_.stop();
  if (run_) status_->setText(tr("Stopped at %1 s.").arg(t_, 0, 'f', 1));
}

void RobotLoopRunPage::emergencyStop() {
  timer_.stop();
  tasks_->cancel();
  estop_ = true;
  start_->setEnabled(false);
  closure_->setText(tr("EMERGENCY STOP: motors off. Close the wizard to reset."));
  closure_->setStyleSheet(
      QStringLiteral("QLabel { color: white; background: #c0392b; padding: 6px; }"));
  wizard_->context().log->warning(tr("Robot emergency stop at %1 s").arg(t_, 0, 'f', 1));
}

double RobotLoopRunPage::gap() const {
  return std::hypot(odo_pose_.x - start_pose_.x, odo_pose_.y - start_pose_.y);
}

void RobotLoopRunPage::advance(double seconds) {
  if (!run_ || estop_) return;
  const auto& traj = run_->trajectory;
  t_ = std::min(t_ + seconds, traj.duration());
  const WheelGeometry& g = traj.params().wheels;
  const auto& odo = traj.odometry();
  // Odometry: exact-arc dead reckoning of the encoder counts (engine/robot).
  while (next_odo_ < odo.size() && odo[next_odo_].t <= t_) {
    if (next_odo_ > 0) {
      const auto dl = odo[next_odo_].left_ticks - odo[next_odo_ - 1].left_ticks;
      const auto dr = odo[next_odo_].right_ticks - odo[next_odo_ - 1].right_ticks;
      const double before = odo_pose_.heading;
      odo_pose_ = integrateTicks(g, odo_pose_, dl, dr);
      swept_ += odo_pose_.heading - before;
      // Closed once a full turn brings the robot back near its start; the
      // run goes on past it, as a scan overlaps its first frames.
      if (!closed_ && std::abs(swept_) >= 2 * M_PI && gap() < 0.10) closed_ = true;
      // The IMU path: the gyro's heading, the encoders' distance.
      const double d = 0.5 * (dl + dr) * g.metresPerTick();
      imu_pos_ += QPointF(d * std::cos(imu_heading_), d * std::sin(imu_heading_));
      odo_path_.emplace_back(odo_pose_.x, odo_pose_.y);
      imu_path_.push_back(imu_pos_);
    }
    ++next_odo_;
  }
  // Yaw rate about the floor's normal: the camera-frame gyro turned into the
  // base frame (a rotation about z leaves the z component unchanged).
  while (next_imu_ < run_->imu.size() && run_->imu[next_imu_].t <= t_) {
    if (next_imu_ > 0) {
      const double dt = run_->imu[next_imu_].t - run_->imu[next_imu_ - 1].t;
      imu_heading_ += (run_->mount * run_->imu[next_imu_].gyro).z() * dt;
    }
    ++next_imu_;
  }
  const auto& states = traj.states();
  while (next_state_ < states.size() && states[next_state_].t <= t_) {
    if (next_state_ % 50 == 0)
      true_path_.emplace_back(states[next_state_].pose.x, states[next_state_].pose.y);
    ++next_state_;
  }
  if (t_ >= traj.duration()) timer_.stop();
  refresh();
}

void RobotLoopRunPage::refresh() {
  plot_->setPath(0, tr("true path (simulator)"), QColor(150, 150, 150), true_path_);
  plot_->setPath(1, tr("odometry"), QColor(41, 128, 185), odo_path_);
  plot_->setPath(2, tr("IMU heading + odometry distance"), QColor(230, 126, 34), imu_path_);
  const double deg = std::abs(swept_) * 180 / M_PI;
  if (closed_) {
    closure_->setText(tr("Loop closed: %1° turned, now %2 cm past the start")
                          .arg(deg, 0, 'f', 0)
                          .arg(gap() * 100, 0, 'f', 1));
    closure_->setStyleSheet(
        QStringLiteral("QLabel { color: white; background: #1e8449; padding: 6px; }"));
  } else {
    closure_->setText(tr("Loop open: %1° of 360° turned").arg(std::min(deg, 360.0), 0, 'f', 0));
    closure_->setStyleSheet(QStringLiteral("QLabel { background: #f4d03f; padding: 6px; }"));
  }
  status_->setText(tr("t = %1 s of %2 s · IMU heading drift %3°")
                       .arg(t_, 0, 'f', 1)
                       .arg(run_->trajectory.duration(), 0, 'f', 0)
                       .arg((imu_heading_ - odo_pose_.heading) * 180 / M_PI, 0, 'f', 2));
}

}  // namespace headscan::studio
