#include "widgets/wizards/device_test_page.h"

#include <QHeaderView>
#include <QLocale>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "devices/arduino/serial_robot.h"
#include "devices/sim/simulator.h"
#include "engine/core/error.h"
#include "engine/robot/differential_drive.h"
#include "widgets/log_widget.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/wizards/device_check_wizard.h"

namespace headscan::studio {

GravityCheck checkGravity(const std::vector<ImuSample>& samples) {
  GravityCheck g;
  if (samples.empty()) return g;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const ImuSample& s : samples)
    sum += s.accel;
  g.measured_mps2 = (sum / double(samples.size())).norm();
  g.ok = std::isfinite(g.measured_mps2) &&
         std::abs(g.measured_mps2 - kStandardGravityMps2) <= kGravityToleranceMps2;
  return g;
}

namespace {
struct TestResult {
  int row = 0;
  bool tested = true;  // false: found, but nothing this build can test
  bool ok = false;
  QString message;
  QString detail;  // for the log (the driver's own words), when it failed
};

QString boardState(const std::string& state) {
  if (state == "idle") return DeviceTestPage::tr("idle");
  if (state == "running") return DeviceTestPage::tr("running");
  if (state == "emergency-stopped") return DeviceTestPage::tr("emergency-stopped");
  if (state == "watchdog-stopped") return DeviceTestPage::tr("stopped by its watchdog");
  return QString::fromStdString(state);
}

/// "|g| = 9.80 m/s², expected 9.81 ± 1.20 m/s²", in the wizard's language (the
/// figures joined to their signs and units by no-break spaces: a wrapped
/// row keeps "|g| = 9.80 m/s²" and "9.81 ± 1.20" whole; word joiners after
/// the bars, where a line may otherwise break).
QString gravityText(const GravityCheck& g, const QLocale& l) {
  return DeviceTestPage::tr("|⁠g|⁠ = %1 m/s², expected %2 ± %3 m/s²")
      .arg(l.toString(g.measured_mps2, 'f', 2), l.toString(kStandardGravityMps2, 'f', 2),
           l.toString(kGravityToleranceMps2, 'f', 2));
}

/// How long each robot test drives: the paper's speeds for half a second.
constexpr double kDriveS = 0.5;

/// The robot board on `port` (devices/arduino): its Hello (board, protocol
/// and firmware), a status reply, and the streams while the wheels turn at
/// the paper's speeds for half a second; the accelerometer must read
/// gravity. Throws InputError when the board cannot be opened or does not
/// answer; Cancelled.
TestResult testSerialBoard(const std::string& port, const QLocale& l, const Progress& progress) {
  TestResult r;
  std::unique_ptr<RobotSource> source = openSerialRobot(port);
  auto* robot = dynamic_cast<SerialRobot*>(source.get());
  const nlohmann::json board = robot->sensorJson().value("board", nlohmann::json::object());
  const nlohmann::json status = robot->status();
  RobotSamples all;
  const auto started = std::chrono::steady_clock::now();
  robot->start(13.0, 16.0);
  try {
    const auto end = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(kDriveS));
    while (std::chrono::steady_clock::now() < end) {
      progress.checkCancelled();
      RobotSamples s = robot->poll();
      all.imu.insert(all.imu.end(), s.imu.begin(), s.imu.end());
      all.odometry.insert(all.odometry.end(), s.odometry.begin(), s.odometry.end());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (...) {
    robot->emergencyStop();
    throw;
  }
  robot->stop();
  const double driven_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  RobotSamples rest = robot->poll();
  all.imu.insert(all.imu.end(), rest.imu.begin(), rest.imu.end());
  all.odometry.insert(all.odometry.end(), rest.odometry.begin(), rest.odometry.end());
  const auto ticks = [&](bool left) -> long long {
    if (all.odometry.size() < 2) return 0;
    return left ? all.odometry.back().left_ticks - all.odometry.front().left_ticks
                : all.odometry.back().right_ticks - all.odometry.front().right_ticks;
  };
  const GravityCheck g = checkGravity(all.imu);
  // At 100 Hz and 50 Hz half a second gives about 50 and 25 samples; a
  // loaded host may poll late, so ask for well over half of them.
  r.ok = all.imu.size() >= 25 && all.odometry.size() >= 12 && ticks(true) > 0 && ticks(false) > 0 &&
         g.ok;
  r.message = DeviceTestPage::tr(
                  "board %1, protocol %2, firmware %3, state %4; driven %5 s at 13 / 16 rpm: "
                  "%6 IMU and %7 odometry samples, wheels %8 / %9 ticks; %10")
                  .arg(QString::fromStdString(board.value("id", std::string("?"))))
                  .arg(board.value("protocol_version", 0))
                  .arg(QString::fromStdString(board.value("firmware", std::string("?"))))
                  .arg(boardState(status.value("state", std::string("?"))))
                  .arg(l.toString(driven_s, 'f', 2))
                  .arg(all.imu.size())
                  .arg(all.odometry.size())
                  .arg(ticks(true))
                  .arg(ticks(false))
                  .arg(gravityText(g, l));
  return r;
}
}  // namespace

DeviceTestPage::DeviceTestPage(DeviceCheckWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Device tests"));
  setSubTitle(
      tr("Each device is asked for data: a depth frame, sensor samples, encoder counts. A robot's "
         "wheels turn for half a second at 13 / 16 rpm, and its accelerometer must read gravity "
         "within %1 m/s².")
          .arg(locale().toString(kGravityToleranceMps2, 'f', 2)));
  tasks_ = new TaskRunner(this);
  auto* layout = new QVBoxLayout(this);
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName(QStringLiteral("testTable"));
  table_->setHorizontalHeaderLabels({tr("Device"), tr("Result"), tr("Details")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  table_->setWordWrap(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(table_, 1);
  // The progress without its own Cancel: the wizard's Cancel (or Stop) ends the task.
  auto* progress = new TaskStatus(tasks_, this);
  progress->cancelButton()->hide();
  layout->addWidget(progress);
  connect(tasks_, &TaskRunner::finished, this, &QWizardPage::completeChanged);
  connect(tasks_, &TaskRunner::failed, this, [this](const QString&, const QString& m) {
    wizard_->context().log->error([m] { return tr("Device test failed: %1").arg(m); });
  });
}

void DeviceTestPage::initializePage() {
  passed_.clear();
  const auto devices = wizard_->devices;
  const auto chosen = wizard_->chosen;
  table_->setRowCount(int(chosen.size()));
  for (int i = 0; i < int(chosen.size()); ++i) {
    table_->setItem(i, 0, new QTableWidgetItem(devices[std::size_t(chosen[i])].name));
    table_->setItem(i, 1, new QTableWidgetItem(tr("testing…")));
    table_->setItem(i, 2, new QTableWidgetItem());
  }
  table_->resizeColumnsToContents();
  // Numbers in the wizard's language; the worker has no widget to ask.
  const QLocale l = locale();
  tasks_->run<std::vector<TestResult>>(
      tr("Testing devices"),
      [devices, chosen, l](const Progress& progress) {
        std::vector<TestResult> out;
        std::unique_ptr<sim::ScanSimulation> simulation;
        auto needSim = [&] {
          if (simulation) return;
          sim::SimulationOptions options;
          options.frames = 2;
          sim::SubjectChoice subject = sim::loadSubject(options, progress.sub(0, 0.3));
          simulation = std::make_unique<sim::ScanSimulation>(options, std::move(subject.mesh),
                                                             subject.head_height_m, subject.source);
        };
        for (std::size_t i = 0; i < chosen.size(); ++i) {
          progress.checkCancelled();
          const DeviceEntry& d = devices[std::size_t(chosen[i])];
          TestResult r;
          r.row = chosen[i];
          if (d.kind == DeviceEntry::SimKinect) {
            needSim();
            sim::SimulatedKinect camera(*simulation);
            const auto frame = camera.next();
            std::size_t valid = 0;
            double lo = 1e9, hi = 0;
            if (frame)
              for (auto v : frame->depth.data)
                if (v) {
                  ++valid;
                  lo = std::min(lo, v / frame->depth.units_per_metre);
                  hi = std::max(hi, v / frame->depth.units_per_metre);
                }
            r.ok = frame && valid > 0;
            r.message =
                r.ok ? DeviceTestPage::tr("depth frame %1 × %2, %3% of pixels measured, %4 to %5 m")
                           .arg(frame->depth.width())
                           .arg(frame->depth.height())
                           .arg(l.toString(100.0 * valid / frame->depth.data.size(), 'f', 1))
                           .arg(l.toString(lo, 'f', 2))
                           .arg(l.toString(hi, 'f', 2))
                     : DeviceTestPage::tr("no depth frame arrived");
          } else if (d.kind == DeviceEntry::SimSensor) {
            needSim();
            // The samples of the first half second, [t0, t0 + 0.5 s), as a
            // board streams them while its wheels turn (the simulator's run
            // covers a whole loop); the margin keeps out the sample due at
            // the window's end whatever the rounding of its time.
            std::vector<ImuSample> imu;
            for (const ImuSample& s : simulation->imu().samples)
              if (imu.empty() || s.t < imu.front().t + kDriveS - 1e-6) imu.push_back(s);
            const double span = kDriveS;
            const GravityCheck g = checkGravity(imu);
            r.ok = imu.size() > 10 && g.ok;
            r.message = imu.size() > 10
                            ? DeviceTestPage::tr("%1 IMU samples in %2 s (%3 Hz), %4, field %5 µT")
                                  .arg(imu.size())
                                  .arg(l.toString(span, 'f', 2))
                                  .arg(l.toString(imu.size() / span, 'f', 1))
                                  .arg(gravityText(g, l))
                                  .arg(l.toString(imu.front().mag.norm(), 'f', 1))
                            : DeviceTestPage::tr("the sensor sent no samples");
          } else if (d.kind == DeviceEntry::SimRobot) {
            needSim();
            // The encoders over the first half second of the drive.
            const auto& traj = simulation->trajectory();
            std::vector<OdometrySample> odo;
            for (const OdometrySample& o : traj.odometry())
              if (odo.empty() || o.t <= odo.front().t + kDriveS + 1e-6) odo.push_back(o);
            const long long left =
                odo.size() > 1 ? odo.back().left_ticks - odo.front().left_ticks : 0;
            const long long right =
                odo.size() > 1 ? odo.back().right_ticks - odo.front().right_ticks : 0;
            const double span = odo.size() > 1 ? odo.back().t - odo.front().t : 0.0;
            r.ok = odo.size() > 2 && right > left && left > 0;
            const auto& p = traj.params();
            r.message =
                r.ok ? DeviceTestPage::tr(
                           "encoders answer: %1 / %2 ticks in %3 s at %4 / %5 rpm (a circle of %6 "
                           "m)")
                           .arg(left)
                           .arg(right)
                           .arg(l.toString(span, 'f', 2))
                           .arg(p.left_rpm)
                           .arg(p.right_rpm)
                           .arg(l.toString(circleRadius(p.wheels, p.left_rpm, p.right_rpm), 'f', 2))
                     : DeviceTestPage::tr("the robot did not answer");
          } else if (d.kind == DeviceEntry::SerialBoard) {
            try {
              r = testSerialBoard(d.port.toStdString(), l, progress);
              r.row = chosen[i];
            } catch (const InputError& e) {
              r.ok = false;
              r.message = DeviceTestPage::tr("the board did not answer (details in the log)");
              r.detail = QString::fromUtf8(e.what());
            }
          } else {
            r.ok = false;
            r.tested = false;
            r.message = DeviceTestPage::tr(
                "found on USB; this build has no live driver for it yet, so it cannot be "
                "streamed (use the simulated devices)");
          }
          out.push_back(r);
          progress.report(0.3 + 0.7 * double(i + 1) / chosen.size(), "testing");
        }
        return out;
      },
      [this, chosen](std::vector<TestResult>& results) {
        for (const TestResult& r : results) {
          passed_[r.row] = r.ok;
          const int i = int(std::find(chosen.begin(), chosen.end(), r.row) - chosen.begin());
          auto* res = new QTableWidgetItem(r.ok       ? tr("passed")
                                           : r.tested ? tr("failed")
                                                      : tr("not tested"));
          res->setForeground(r.ok       ? QColor(30, 132, 73)
                             : r.tested ? QColor(192, 57, 43)
                                        : QColor(185, 119, 14));
          table_->setItem(i, 1, res);
          table_->setItem(i, 2, new QTableWidgetItem(r.message));
          wizard_->context().log->info(
              QStringLiteral("%1: %2").arg(table_->item(i, 0)->text(), r.message));
          if (!r.detail.isEmpty())
            wizard_->context().log->warning(
                QStringLiteral("%1: %2").arg(table_->item(i, 0)->text(), r.detail));
        }
        table_->resizeRowsToContents();
      });
}

void DeviceTestPage::cleanupPage() {
  tasks_->cancel();
}

bool DeviceTestPage::isComplete() const {
  return !tasks_->busy();
}

bool DeviceTestPage::passed(int row) const {
  auto it = passed_.find(row);
  return it != passed_.end() && it->second;
}

}  // namespace headscan::studio
