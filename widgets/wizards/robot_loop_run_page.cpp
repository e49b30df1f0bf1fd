#include "widgets/wizards/robot_loop_run_page.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "devices/sim/imu_sim.h"
#include "devices/sim/robot_sim.h"
#include "engine/core/error.h"
#include "engine/fusion/hardware_pose.h"
#include "widgets/log_widget.h"
#include "widgets/path_plot.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/wizards/robot_loop_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

namespace {

nlohmann::json poseRows(const Pose& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

/// Heading of a base rotation (world z up): the direction of its x axis.
double headingOf(const Eigen::Matrix3d& R_world_base) {
  return std::atan2(R_world_base(1, 0), R_world_base(0, 0));
}

double unwrapNear(double previous, double angle) {
  return previous + std::remainder(angle - previous, 2 * M_PI);
}

/// Simulates the run (the board's samples) and what the page plots. The
/// hardware path is the causal estimator's: its pose at t depends on the
/// samples up to t only (tests/widgets checks it against an estimator built
/// on the samples received so far), so building it once on the worker shows
/// what a live robot would show sample by sample.
std::shared_ptr<RobotRun> simulateRun(const RobotLoopSettings& s, const Progress& progress) {
  sim::RobotParams params;
  params.left_rpm = s.left_rpm;
  params.right_rpm = s.right_rpm;
  params.circle_radius_m = s.radius_m;
  params.wheels = loopWheels(s);
  auto run = std::make_shared<RobotRun>();
  // The wheels slip about 1 %, so the full turn comes a little after the
  // nominal period: drive long enough to reach it, and stop there.
  const sim::RobotTrajectory traj = sim::simulateRobot(params, loopPeriodS(s) * 1.1, 1);
  progress.checkCancelled();
  const Pose mount =
      sim::cameraMount(params, s.sensor_height_m, Eigen::Vector3d(0, 0, s.sensor_height_m));
  const sim::ImuParams imu_params;
  run->imu = sim::simulateImu(imu_params, traj, mount, 1).samples;
  run->odometry = traj.odometry();
  progress.checkCancelled();
  // The manifest the simulator records (devices/sim ScanSimulation::manifest).
  SessionManifest& m = run->manifest;
  m.device = "sim-robot";
  m.clock_offset_s = 0;
  m.robot = params.toJson();
  m.robot["sensor_height_m"] = s.sensor_height_m;
  m.robot["T_base_camera"] = poseRows(mount);
  m.sensor = {{"imu", imu_params.toJson()}, {"odometry", {{"rate_hz", params.control_rate_hz}}}};
  fusion::HardwarePoseOptions options;
  options.mode = fusion::HardwarePoseMode::Causal;
  const fusion::HardwarePoseEstimator hardware(m, run->imu, run->odometry, options);
  if (!hardware.available())
    throw InputError(std::string("robot loop"), "the simulated robot gave no odometry");
  const Pose base_of_camera = mount.inverse();

  PlanarPose odo = traj.states().front().pose;
  double psi0 = 0, psi = 0;
  run->steps.reserve(run->odometry.size());
  run->closure = run->odometry.size();
  for (std::size_t j = 0; j < run->odometry.size(); ++j) {
    const OdometrySample& o = run->odometry[j];
    if (j > 0)
      odo = integrateTicks(params.wheels, odo, o.left_ticks - run->odometry[j - 1].left_ticks,
                           o.right_ticks - run->odometry[j - 1].right_ticks);
    const std::optional<Pose> T_wc = hardware.poseAt(o.t);
    if (!T_wc) break;
    const Pose T_wb = *T_wc * base_of_camera;
    const double heading = headingOf(T_wb.linear());
    psi = j == 0 ? heading : unwrapNear(psi, heading);
    if (j == 0) psi0 = psi;
    const PlanarPose truth = traj.planarPose(o.t);
    RobotRun::Step step;
    step.t = o.t;
    step.odometry = QPointF(odo.x, odo.y);
    step.hardware = QPointF(T_wb.translation().x(), T_wb.translation().y());
    step.truth = QPointF(truth.x, truth.y);
    step.turned_rad = std::abs(psi - psi0);
    run->steps.push_back(step);
    if (step.turned_rad >= 2 * M_PI) {
      run->closure = j;
      break;  // the robot stops at the closure: nothing after it is replayed
    }
  }
  return run;
}

std::vector<QPointF> prefix(const RobotRun& run, std::size_t n, QPointF RobotRun::Step::*field) {
  std::vector<QPointF> out;
  out.reserve(n);
  for (std::size_t j = 0; j < n; ++j)
    out.push_back(run.steps[j].*field);
  return out;
}

double distance(const QPointF& a, const QPointF& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace

RobotLoopRunPage::RobotLoopRunPage(RobotLoopWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Driving the loop"));
  setSubTitle(
      tr("Blue: odometry from the encoders. Orange: the hardware pose (IMU attitude and odometry "
         "distance) the reconstruction uses. Grey band: the simulator's true path."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QHBoxLayout(this);
  plot_ = new PathPlot(this);
  layout->addWidget(plot_, 1);
  auto* side = new QVBoxLayout();
  start_ = new QPushButton(tr("Start"), this);
  padButton(start_);
  start_->setObjectName(QStringLiteral("startRobot"));
  stop_ = new QPushButton(tr("Stop"), this);
  padButton(stop_);
  stop_->setObjectName(QStringLiteral("stopRobot"));
  estop_button_ = new QPushButton(tr("EMERGENCY STOP"), this);
  padButton(estop_button_);
  estop_button_->setObjectName(QStringLiteral("emergencyStop"));
  estop_button_->setStyleSheet(QStringLiteral(
      "QPushButton { background: #c0392b; color: white; font-weight: bold; padding: 10px; }"
      "QPushButton:disabled { background: #d9a19b; color: #f4e4e2; }"));
  estop_button_->setShortcut(QKeySequence(Qt::Key_Space));
  side->addWidget(start_);
  side->addWidget(stop_);
  side->addWidget(estop_button_);
  closure_ = new QLabel(this);
  closure_->setObjectName(QStringLiteral("loopClosure"));
  closure_->setWordWrap(true);
  side->addWidget(closure_);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("loopStatus"));
  status_->setWordWrap(true);
  side->addWidget(status_);
  truth_ = new QLabel(this);
  truth_->setObjectName(QStringLiteral("loopTruth"));
  truth_->setWordWrap(true);
  truth_->setStyleSheet(QStringLiteral("QLabel { color: #5d6d7e; }"));
  side->addWidget(truth_);
  // The progress without its own Cancel: the wizard's Cancel (or Stop) ends the task.
  auto* progress = new TaskStatus(tasks_, this);
  progress->cancelButton()->hide();
  side->addWidget(progress);
  side->addStretch(1);
  // The side column holds wrapped text: wide enough for a line of a few
  // words in any language, the rest to the plot.
  auto* column = new QWidget(this);
  column->setLayout(side);
  column->setMinimumWidth(300);
  column->setMaximumWidth(420);
  layout->addWidget(column);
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
  connect(tasks_, &TaskRunner::cancelled, this, [this] {
    if (phase_ == Phase::Starting) setPhase(Phase::Idle);
  });
  connect(tasks_, &TaskRunner::failed, this, [this] {
    if (phase_ == Phase::Starting) setPhase(Phase::Idle);
  });
}

RobotLoopRunPage::~RobotLoopRunPage() = default;

void RobotLoopRunPage::initializePage() {
  timer_.stop();
  run_.reset();
  t_ = 0;
  shown_ = 0;
  plot_->clear();
  plot_->setExtent(wizard_->settings().radius_m * 1.15);
  closure_->setStyleSheet(QString());
  closure_->setText(tr("Loop open"));
  status_->setText(
      tr("Press Start. One loop takes %1 s.").arg(locale().toString(loopPeriod(), 'f', 1)));
  truth_->clear();
  setPhase(Phase::Idle);
}

void RobotLoopRunPage::cleanupPage() {
  timer_.stop();
  tasks_->cancel();
}

bool RobotLoopRunPage::isComplete() const {
  // Not after an emergency stop: the run was cut short by a fault, not
  // stopped by the technician, so its partial loop is no loop to keep.
  return phase_ == Phase::Stopped || phase_ == Phase::Closed;
}

double RobotLoopRunPage::loopPeriod() const {
  return loopPeriodS(wizard_->settings());
}

void RobotLoopRunPage::setPhase(Phase phase) {
  phase_ = phase;
  start_->setEnabled(phase == Phase::Idle || phase == Phase::Stopped || phase == Phase::Closed);
  start_->setText(phase == Phase::Stopped  ? tr("Resume")
                  : phase == Phase::Closed ? tr("Drive the loop again")
                                           : tr("Start"));
  stop_->setEnabled(phase == Phase::Starting || phase == Phase::Running);
  estop_button_->setEnabled(phase == Phase::Starting || phase == Phase::Running);
  emit completeChanged();
}

void RobotLoopRunPage::start() {
  if (!start_->isEnabled() || tasks_->busy()) return;
  if (run_ && phase_ == Phase::Stopped) {
    setPhase(Phase::Running);
    timer_.start();
    return;
  }
  if (run_ && phase_ == Phase::Closed) {
    // Again from the start: the same run, replayed.
    t_ = 0;
    shown_ = 0;
    setPhase(Phase::Running);
    advance(0);
    timer_.start();
    return;
  }
  const RobotLoopSettings s = wizard_->settings();
  setPhase(Phase::Starting);
  status_->setText(tr("Starting the robot…"));
  tasks_->run<std::shared_ptr<RobotRun>>(
      tr("Starting the robot"), [s](const Progress& progress) { return simulateRun(s, progress); },
      [this](std::shared_ptr<RobotRun>& run) {
        if (phase_ != Phase::Starting) return;  // stopped while starting
        run_ = run;
        t_ = 0;
        shown_ = 0;
        setPhase(Phase::Running);
        advance(0);
        timer_.start();
      });
}

void RobotLoopRunPage::stop() {
  if (phase_ == Phase::Starting) {
    tasks_->cancel();
    setPhase(Phase::Idle);
    return;
  }
  if (phase_ != Phase::Running) return;
  timer_.stop();
  setPhase(Phase::Stopped);
  refresh();
}

void RobotLoopRunPage::emergencyStop() {
  if (phase_ != Phase::Starting && phase_ != Phase::Running) return;
  timer_.stop();
  tasks_->cancel();
  setPhase(Phase::Emergency);
  // Nor can Back lead to a fresh start: the setup page would reset the run
  // as if nothing had happened. The wizard must be closed.
  if (QAbstractButton* back = wizard_->button(QWizard::BackButton)) back->setEnabled(false);
  closure_->setText(
      tr("EMERGENCY STOP: motors off. This run cannot be finished: Cancel closes the wizard "
         "and resets the robot."));
  closure_->setStyleSheet(
      QStringLiteral("QLabel { color: white; background: #c0392b; padding: 6px; }"));
  wizard_->context().log->warning(
      [t = t_] { return tr("Robot emergency stop at %1 s").arg(QLocale().toString(t, 'f', 1)); });
}

double RobotLoopRunPage::turnedDegrees() const {
  if (!run_ || shown_ == 0) return 0;
  return run_->steps[shown_ - 1].turned_rad * 180 / M_PI;
}

double RobotLoopRunPage::gap() const {
  if (!run_ || shown_ == 0) return 0;
  return distance(run_->steps[shown_ - 1].odometry, run_->steps.front().odometry);
}

double RobotLoopRunPage::hardwareError() const {
  if (!run_ || shown_ == 0) return 0;
  return distance(run_->steps[shown_ - 1].hardware, run_->steps[shown_ - 1].truth);
}

double RobotLoopRunPage::odometryError() const {
  if (!run_ || shown_ == 0) return 0;
  return distance(run_->steps[shown_ - 1].odometry, run_->steps[shown_ - 1].truth);
}

void RobotLoopRunPage::advance(double seconds) {
  if (!run_ || phase_ != Phase::Running || run_->steps.empty()) return;
  const auto& steps = run_->steps;
  t_ = std::min(t_ + seconds, steps.back().t);
  while (shown_ < steps.size() && steps[shown_].t <= t_ + 1e-9)
    ++shown_;
  if (shown_ == 0) shown_ = 1;
  if (shown_ >= steps.size()) {
    // The last step is the closure (the robot stops there) or the end of the run.
    timer_.stop();
    t_ = steps.back().t;
    if (run_->closure < steps.size()) {
      setPhase(Phase::Closed);
      wizard_->context().log->info([t = t_, cm = gap() * 100] {
        return tr("Loop closed after %1 s, %2 cm from the start by odometry")
            .arg(QLocale().toString(t, 'f', 1), QLocale().toString(cm, 'f', 1));
      });
    } else {
      setPhase(Phase::Stopped);
    }
  }
  refresh();
}

void RobotLoopRunPage::refresh() {
  if (!run_) return;
  const QLocale l = locale();
  // The truth first, as a wide band under the estimates, so both stay visible.
  plot_->setPath(0, tr("true path (simulator)"), QColor(175, 175, 175, 170),
                 prefix(*run_, shown_, &RobotRun::Step::truth), 7);
  // Odometry wider than the hardware path over it: where they agree, blue edges the orange.
  plot_->setPath(1, tr("odometry"), QColor(41, 128, 185),
                 prefix(*run_, shown_, &RobotRun::Step::odometry), 4.5);
  plot_->setPath(2, tr("IMU + odometry (hardware pose)"), QColor(230, 126, 34),
                 prefix(*run_, shown_, &RobotRun::Step::hardware));
  const double deg = turnedDegrees();
  if (phase_ == Phase::Closed) {
    closure_->setText(
        tr("Loop closed: %1° turned in %2 s; the robot stopped %3 cm from its start.")
            .arg(l.toString(deg, 'f', 0), l.toString(t_, 'f', 1), l.toString(gap() * 100, 'f', 1)));
    closure_->setStyleSheet(
        QStringLiteral("QLabel { color: white; background: #1e8449; padding: 6px; }"));
  } else if (phase_ != Phase::Emergency) {
    closure_->setText(
        tr("Loop open: %1° of 360° turned").arg(l.toString(std::min(deg, 360.0), 'f', 0)));
    closure_->setStyleSheet(QStringLiteral("QLabel { background: #f4d03f; padding: 6px; }"));
  }
  if (phase_ == Phase::Closed)
    status_->setText(tr("Planned loop: %1 s; driven: %2 s (the wheels slip a little on the floor).")
                         .arg(l.toString(loopPeriod(), 'f', 1), l.toString(t_, 'f', 1)));
  else
    status_->setText((phase_ == Phase::Stopped ? tr("Stopped.") + QLatin1Char(' ') : QString()) +
                     tr("t = %1 s of the %2 s loop")
                         .arg(l.toString(t_, 'f', 1), l.toString(loopPeriod(), 'f', 1)));
  truth_->setText(tr("Simulator truth (a real robot does not know it): odometry %1 cm off, "
                     "IMU + odometry %2 cm off.")
                      .arg(l.toString(odometryError() * 100, 'f', 1),
                           l.toString(hardwareError() * 100, 'f', 1)));
}

}  // namespace headscan::studio
