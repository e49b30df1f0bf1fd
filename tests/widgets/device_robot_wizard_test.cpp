// The device check (USB classification of the hardware the paper uses, the
// simulated devices always offered and passing their tests, the USB
// failure said in the user's language, a robot board on a serial port
// found and tested through the real driver against the emulated board on a
// pty) and the robot loop (13/16 rpm on the simulated robot: the hardware
// path is the engine's causal estimate and follows the truth, the plot is
// fitted to it, one loop period on both pages, the closure at 360 degrees,
// the buttons of each phase, stop and emergency stop).

#include <QDoubleSpinBox>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <cmath>

#include "devices/emulated_board/emulated_board.h"
#include "engine/fusion/hardware_pose.h"

#include "tests/widgets/gui_test.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/path_plot.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"
#include "widgets/usb_devices.h"
#include "widgets/wizards/device_check_wizard.h"
#include "widgets/wizards/device_list_page.h"
#include "widgets/wizards/device_test_page.h"
#include "widgets/wizards/robot_loop_run_page.h"
#include "widgets/wizards/robot_loop_setup_page.h"
#include "widgets/wizards/robot_loop_wizard.h"
#include "widgets/wizards/wizards.h"

using namespace headscan;
using namespace headscan::studio;

class DeviceRobotWizardTest : public QObject {
  Q_OBJECT
  Document doc_;
  Log log_;
  std::unique_ptr<StudioSettings> settings_;

  // The robot-loop wizard on this test's document, its replay stepped by
  // the test itself (replay speed 0).
  std::unique_ptr<QWizard> robotLoopWizard() {
    std::unique_ptr<QWizard> w(
        createWizard(QStringLiteral("robot-loop"), {&doc_, settings_.get(), &log_}, nullptr));
    if (auto* r = qobject_cast<RobotLoopWizard*>(w.get())) r->settings().replay_speed = 0;
    return w;
  }
  // Puts the English translation back when it goes out of scope.
  struct EnglishAfterwards {
    ~EnglishAfterwards() { installLanguage(QStringLiteral("en")); }
  };

 private slots:
  void initTestCase() {
    settings_ = std::make_unique<StudioSettings>(
        QString::fromStdString((test::scratchDir("studio-devices") / "settings.ini").string()));
    installLanguage(QStringLiteral("en"));
  }

  void classifiesTheKnownUsbIds() {
    QCOMPARE(classifyUsb(0x045e, 0x02c4), UsbKind::KinectV2);
    QCOMPARE(classifyUsb(0x045e, 0x02d8), UsbKind::KinectV2);
    QCOMPARE(classifyUsb(0x2341, 0x0043), UsbKind::Arduino);  // Uno
    QCOMPARE(classifyUsb(0x8086, 0x0b07), UsbKind::DepthCamera);
    QCOMPARE(classifyUsb(0x046d, 0xc52b), UsbKind::Other);  // a mouse receiver
    QString name;
    classifyUsb(0x045e, 0x02c4, &name);
    QVERIFY(name.contains(QStringLiteral("Kinect")));
  }

  void deviceCheckOffersAndPassesTheSimulatedDevices() {
    std::unique_ptr<QWizard> base(
        createWizard(QStringLiteral("device-check"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<DeviceCheckWizard*>(base.get());
    QVERIFY(w);
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(test::waitIdle(w->listPage()->tasks()));
    QVERIFY(w->devices.size() >= 3);
    QCOMPARE(w->devices[0].id, QStringLiteral("sim-kinect2"));
    // Only the three simulated devices are tested (USB devices unchecked).
    QTableWidget* t = w->listPage()->table();
    for (int r = 3; r < t->rowCount(); ++r)
      t->item(r, 0)->setCheckState(Qt::Unchecked);
    test::saveScreenshot(w, QStringLiteral("device-check-1-list"));
    w->next();
    QVERIFY(test::waitIdle(w->testPage()->tasks(), 300000));
    QVERIFY2(w->testPage()->passed(0), qPrintable(log_.lines().join(QLatin1Char('\n'))));
    QVERIFY(w->testPage()->passed(1));
    QVERIFY(w->testPage()->passed(2));
    QVERIFY(w->testPage()->table()->item(0, 2)->text().contains(QStringLiteral("512")));
    // The sensor's and the robot's figures are those of the half-second
    // test, not of the simulator's whole loop: about 50 IMU samples, and
    // 13 rpm of 663-pulse wheels give about 72 pulses in 0.5 s.
    const QString sensor = w->testPage()->table()->item(1, 2)->text();
    QVERIFY2(sensor.startsWith(QStringLiteral("50 IMU samples in 0.50 s (100.0 Hz)")),
             qPrintable(sensor));
    QVERIFY2(sensor.contains(QString::fromUtf8("expected 9.81\u00a0±\u00a01.20\u00a0m/s²")),
             qPrintable(sensor));
    const QString robot = w->testPage()->table()->item(2, 2)->text();
    QVERIFY2(robot.contains(QStringLiteral("ticks in 0.50 s")), qPrintable(robot));
    const QStringList ticks = robot.section(QLatin1Char(':'), 1)
                                  .trimmed()
                                  .section(QLatin1Char(' '), 0, 2)
                                  .split(QStringLiteral(" / "));
    QCOMPARE(ticks.size(), 2);
    QVERIFY2(ticks[0].toInt() > 40 && ticks[0].toInt() < 75, qPrintable(robot));
    QVERIFY2(ticks[1].toInt() > ticks[0].toInt() && ticks[1].toInt() < 95, qPrintable(robot));
    test::saveScreenshot(w, QStringLiteral("device-check-2-tests"));
    w->accept();
    QCOMPARE(settings_->depthDevice(), QStringLiteral("sim-kinect2"));
  }

  void gravityCheckHasAStatedTolerance() {
    auto at = [](double g) {
      std::vector<ImuSample> v(50);
      for (std::size_t i = 0; i < v.size(); ++i) {
        // Noise of 30 mg either way averages out; gravity along the camera's y.
        v[i].accel = Eigen::Vector3d(0.3 * ((i % 2) ? 1 : -1), g, 0.0);
      }
      return checkGravity(v);
    };
    QVERIFY(std::abs(at(9.80).measured_mps2 - 9.80) < 1e-9);
    QVERIFY(at(9.80).ok);
    QVERIFY(at(kStandardGravityMps2 + 1.1).ok);  // an MPU-6050 within its datasheet limits
    QVERIFY(at(kStandardGravityMps2 - 1.1).ok);
    QVERIFY(!at(kStandardGravityMps2 + 1.3).ok);
    QVERIFY(!at(0.0).ok);            // a dead sensor
    QVERIFY(!at(1.0).ok);            // output in g
    QVERIFY(!at(2 * 9.80665).ok);    // wrong range: twice the counts
    QVERIFY(!at(0.5 * 9.80665).ok);  // or half
    QVERIFY(!checkGravity({}).ok);
  }

  void deviceCheckFailsABoardWhoseAccelerometerIsOff() {
    // A board whose accelerometer reads half of gravity (a wrong range
    // setting) streams and drives, but fails its test, saying why.
    emulated::EmulatedBoardOptions options;
    options.link_path = (test::scratchDir("studio-devices-badboard") / "ttyEMU1").string();
    options.run_s = 5;
    options.imu.gravity_mps2 = 0.5 * kStandardGravityMps2;
    emulated::EmulatedBoard board(options);
    const QString port = QString::fromStdString(options.link_path);
    std::unique_ptr<QWizard> base(
        createWizard(QStringLiteral("device-check"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<DeviceCheckWizard*>(base.get());
    QVERIFY(w);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(test::waitIdle(w->listPage()->tasks()));
    w->listPage()->addSerialPort(port);
    QVERIFY(test::waitIdle(w->listPage()->tasks()));
    int row = -1;
    for (int r = 0; r < int(w->devices.size()); ++r)
      if (w->devices[std::size_t(r)].port == port) row = r;
    QVERIFY(row >= 3);
    QTableWidget* t = w->listPage()->table();
    for (int r = 0; r < t->rowCount(); ++r)
      t->item(r, 0)->setCheckState(r == row ? Qt::Checked : Qt::Unchecked);
    w->next();
    QVERIFY(test::waitIdle(w->testPage()->tasks(), 60000));
    QVERIFY(!w->testPage()->passed(row));
    QCOMPARE(w->testPage()->table()->item(0, 1)->text(), QStringLiteral("failed"));
    const QString details = w->testPage()->table()->item(0, 2)->text();
    // Half of gravity plus the emulated chip's own 0 g offset (40 mg per axis).
    const QRegularExpressionMatch g =
        QRegularExpression(
            QStringLiteral("\\|\\x{2060}g\\|\\x{2060}\\x{00a0}=\\x{00a0}([0-9.]+)\\x{00a0}m/s²"))
            .match(details);
    QVERIFY2(g.hasMatch(), qPrintable(details));
    QVERIFY2(g.captured(1).toDouble() < kStandardGravityMps2 - kGravityToleranceMps2,
             qPrintable(details));
    QVERIFY(board.sentImu().size() >= 25);  // it did stream: only the reading is wrong
    w->reject();
  }

  void usbFailureIsSaidInTheUsersLanguage() {
    const QString en = usbFailureText(usb::UsbScanFailure::NoUsbVisible);
    QVERIFY(en.contains(QStringLiteral("/dev/bus/usb")));
    QVERIFY(usbFailureText(usb::UsbScanFailure::None).isEmpty());
    const EnglishAfterwards english;  // however the test ends
    for (const QString& code : {QStringLiteral("fr"), QStringLiteral("zh_CN")}) {
      QVERIFY(installLanguage(code));
      const QString t = usbFailureText(usb::UsbScanFailure::NoUsbVisible);
      QVERIFY2(t != en, qPrintable(code));
      QVERIFY(t.contains(QStringLiteral("/dev/bus/usb")));
      QVERIFY(usbFailureText(usb::UsbScanFailure::NoPermission) !=
              QStringLiteral("no permission to read /dev/bus/usb (add a udev rule or join the "
                             "plugdev group)"));
    }
    installLanguage(QStringLiteral("en"));
    // What the page says is the scan's own failure, translated.
    const UsbScan scan = scanUsb();
    QCOMPARE(scan.error, usbFailureText(scan.failure));
  }

  void deviceCheckTestsARobotBoardOnASerialPort() {
    // The emulated board on a pty: the real driver (openSerialRobot) opens
    // it, reads its Hello, asks its status and reads its streams.
    emulated::EmulatedBoardOptions options;
    options.link_path = (test::scratchDir("studio-devices-board") / "ttyEMU0").string();
    options.run_s = 5;
    emulated::EmulatedBoard board(options);
    const QString port = QString::fromStdString(options.link_path);

    std::unique_ptr<QWizard> base(
        createWizard(QStringLiteral("device-check"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<DeviceCheckWizard*>(base.get());
    QVERIFY(w);
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(test::waitIdle(w->listPage()->tasks()));
    w->listPage()->addSerialPort(port);
    QVERIFY(test::waitIdle(w->listPage()->tasks()));
    int row = -1;
    for (int r = 0; r < int(w->devices.size()); ++r)
      if (w->devices[std::size_t(r)].kind == DeviceEntry::SerialBoard &&
          w->devices[std::size_t(r)].port == port)
        row = r;
    QVERIFY(row >= 3);  // after the simulated devices, which are always offered
    QCOMPARE(w->devices[0].kind, DeviceEntry::SimKinect);
    QVERIFY(w->listPage()->table()->item(row, 3)->text() == port);
    // Only the board is tested.
    QTableWidget* t = w->listPage()->table();
    for (int r = 0; r < t->rowCount(); ++r)
      t->item(r, 0)->setCheckState(r == row ? Qt::Checked : Qt::Unchecked);
    test::saveScreenshot(w, QStringLiteral("device-check-3-serial-list"));
    w->next();
    QVERIFY(test::waitIdle(w->testPage()->tasks(), 60000));
    QVERIFY2(w->testPage()->passed(row), qPrintable(log_.lines().join(QLatin1Char('\n'))));
    const QString details = w->testPage()->table()->item(0, 2)->text();
    QVERIFY2(details.contains(QString::fromStdString(options.board_id)), qPrintable(details));
    // The board really streamed and drove: samples sent, the wheels turned, then stopped.
    QVERIFY(board.sentImu().size() >= 25);
    QVERIFY(!board.sentOdometry().empty());
    QVERIFY(board.sentOdometry().back().sample.right_ticks > 0);
    test::saveScreenshot(w, QStringLiteral("device-check-4-serial-tests"));
    w->accept();
    QCOMPARE(settings_->robotPort(), port);
  }

  void robotLoopClosesAfterOneTurn() {
    std::unique_ptr<QWizard> base = robotLoopWizard();
    auto* w = qobject_cast<RobotLoopWizard*>(base.get());
    QVERIFY(w);
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(w->setupPage()->isComplete());
    const double period = loopPeriodS(w->settings());
    QVERIFY(std::abs(period - 127.3) < 0.1);  // the design's loop period
    const QString periodText = w->locale().toString(period, 'f', 1);
    QVERIFY2(w->setupPage()->summary()->text().contains(periodText),
             qPrintable(w->setupPage()->summary()->text()));
    w->setupPage()->leftRpm()->setValue(17);  // inner faster than outer
    QVERIFY(!w->setupPage()->isComplete());
    w->setupPage()->leftRpm()->setValue(13);
    test::saveScreenshot(w, QStringLiteral("robot-loop-1-setup"));
    w->next();
    auto* run = w->runPage();
    auto* finish = w->button(QWizard::FinishButton);
    // Before the start: only Start.
    QCOMPARE(run->phase(), RobotLoopRunPage::Phase::Idle);
    QVERIFY(run->startButton()->isEnabled());
    QVERIFY(!run->stopButton()->isEnabled());
    QVERIFY(!run->emergencyButton()->isEnabled());
    QVERIFY(!finish->isEnabled());
    run->start();
    QVERIFY(!run->startButton()->isEnabled());
    QVERIFY(test::waitIdle(run->tasks(), 300000));
    QCOMPARE(run->phase(), RobotLoopRunPage::Phase::Running);
    // Running: Stop and the emergency stop.
    QVERIFY(!run->startButton()->isEnabled());
    QVERIFY(run->stopButton()->isEnabled());
    QVERIFY(run->emergencyButton()->isEnabled());
    QVERIFY(!finish->isEnabled());
    run->advance(30.0);
    QVERIFY(!run->loopClosed());
    QVERIFY(run->plot()->pointCount(0) > 10);
    QVERIFY(run->plot()->pointCount(1) > 10);
    QVERIFY(run->plot()->pointCount(2) > 10);
    // One loop period on both pages.
    QVERIFY2(run->statusLabel()->text().contains(periodText),
             qPrintable(run->statusLabel()->text()));
    // The robot has turned about 85 degrees, and the hardware path with it.
    QVERIFY2(std::abs(run->turnedDegrees() - 30.0 / period * 360) < 3,
             qPrintable(QString::number(run->turnedDegrees())));
    QVERIFY2(run->hardwareError() < 0.03, qPrintable(QString::number(run->hardwareError())));
    // The plotted hardware path is the causal estimator's on the samples
    // received so far (none after 30 s).
    const RobotRun& r = *run->run();
    std::vector<ImuSample> imu;
    std::vector<OdometrySample> odo;
    for (const auto& x : r.imu)
      if (x.t <= run->time()) imu.push_back(x);
    for (const auto& x : r.odometry)
      if (x.t <= run->time()) odo.push_back(x);
    fusion::HardwarePoseOptions causal;
    causal.mode = fusion::HardwarePoseMode::Causal;
    const fusion::HardwarePoseEstimator so_far(r.manifest, imu, odo, causal);
    const std::vector<QPointF> plotted = run->plot()->points(2);
    const Pose T_wc = *so_far.poseAt(odo.back().t);
    const fusion::RobotRig rig = fusion::RobotRig::fromJson(r.manifest.robot, "test");
    const Eigen::Vector3d at_base = (T_wc * rig.T_base_camera.inverse()).translation();
    QVERIFY2(std::hypot(plotted.back().x() - at_base.x(), plotted.back().y() - at_base.y()) < 1e-6,
             qPrintable(QString::number(plotted.back().x() - at_base.x())));
    // The plot holds every path and the planned circle, centred, equal axes.
    QRectF data(QPointF(-run->plot()->extent(), -run->plot()->extent()),
                QPointF(run->plot()->extent(), run->plot()->extent()));
    for (int i = 0; i < 3; ++i)
      for (const QPointF& q : run->plot()->points(i)) {
        data = data.united(QRectF(q, QSizeF(0, 0)));
        const QPointF px = run->plot()->toPixel(q);
        QVERIFY(run->plot()->rect().contains(px.toPoint()));
      }
    const QPointF c = run->plot()->toPixel(data.center());
    QVERIFY(std::abs(c.x() - run->plot()->width() / 2.0) < 1.5);
    QVERIFY(std::abs(c.y() - run->plot()->height() / 2.0) < 1.5);
    test::saveScreenshot(w, QStringLiteral("robot-loop-2-running"));
    // Stopped: Start (resume) and Finish.
    run->stop();
    QVERIFY(run->stopped());
    QCOMPARE(run->phase(), RobotLoopRunPage::Phase::Stopped);
    QVERIFY(run->startButton()->isEnabled());
    QVERIFY(!run->stopButton()->isEnabled());
    QVERIFY(!run->emergencyButton()->isEnabled());
    QVERIFY(finish->isEnabled());
    const double at = run->time();
    run->advance(10);  // nothing moves while stopped
    QCOMPARE(run->time(), at);
    run->start();
    QCOMPARE(run->phase(), RobotLoopRunPage::Phase::Running);
    run->advance(200.0);  // past one loop: the robot stops at the closure
    QVERIFY2(run->loopClosed(), qPrintable(QString::number(run->turnedDegrees())));
    QVERIFY2(run->turnedDegrees() >= 360 && run->turnedDegrees() < 361,
             qPrintable(QString::number(run->turnedDegrees())));
    QVERIFY2(run->gap() < 0.05, qPrintable(QString::number(run->gap())));
    QVERIFY2(run->hardwareError() < 0.05, qPrintable(QString::number(run->hardwareError())));
    // The wheels slip about 1 %: the full turn comes a little after the nominal period.
    QVERIFY2(run->time() > period && run->time() < period * 1.03,
             qPrintable(QString::number(run->time())));
    QVERIFY(run->closureLabel()->text().contains(QStringLiteral("360")));
    qInfo(
        "robot loop: closed at %.2f deg after %.1f s (planned %.1f s); odometry %.1f cm from its "
        "start; against truth: odometry %.1f cm, hardware pose %.1f cm",
        run->turnedDegrees(), run->time(), period, run->gap() * 100, run->odometryError() * 100,
        run->hardwareError() * 100);
    QVERIFY(run->startButton()->isEnabled());
    QVERIFY(!run->stopButton()->isEnabled());
    QVERIFY(!run->emergencyButton()->isEnabled());
    QVERIFY(finish->isEnabled());
    test::saveScreenshot(w, QStringLiteral("robot-loop-3-closed"));
    // Again from the start; an emergency stop ends it for good.
    run->start();
    QCOMPARE(run->phase(), RobotLoopRunPage::Phase::Running);
    QVERIFY(run->time() < 1.0);
    run->advance(10);
    run->emergencyStop();
    QVERIFY(run->emergency());
    QVERIFY(!run->startButton()->isEnabled());
    QVERIFY(!run->stopButton()->isEnabled());
    QVERIFY(!run->emergencyButton()->isEnabled());
    // A partial loop cut by the emergency stop cannot be finished: only Cancel.
    QVERIFY(!finish->isEnabled());
    QVERIFY(!run->isComplete());
    QVERIFY(w->button(QWizard::CancelButton)->isEnabled());
    QVERIFY(!w->button(QWizard::BackButton)->isEnabled());
    const double t = run->time();
    run->start();  // refused after an emergency stop
    run->advance(5.0);
    QCOMPARE(run->time(), t);
    test::saveScreenshot(w, QStringLiteral("robot-loop-4-emergency"));
  }

  void robotLoopInFrench() {
    // The running and closed pages in French: decimal commas, the same period.
    QVERIFY(installLanguage(QStringLiteral("fr")));
    const EnglishAfterwards english;
    std::unique_ptr<QWizard> base = robotLoopWizard();
    auto* w = qobject_cast<RobotLoopWizard*>(base.get());
    QVERIFY(w);
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY2(w->setupPage()->summary()->text().contains(QStringLiteral("127,3")),
             qPrintable(w->setupPage()->summary()->text()));
    w->next();
    auto* run = w->runPage();
    run->start();
    QVERIFY(test::waitIdle(run->tasks(), 300000));
    run->advance(30.0);
    QVERIFY(run->statusLabel()->text().contains(QStringLiteral("127,3")));
    test::saveScreenshot(w, QStringLiteral("robot-loop-2-running"));
    run->advance(200.0);
    QVERIFY(run->loopClosed());
    test::saveScreenshot(w, QStringLiteral("robot-loop-3-closed"));
    // Driven again and cut short by the emergency stop: its banner in French.
    run->start();
    QCOMPARE(run->phase(), RobotLoopRunPage::Phase::Running);
    run->advance(10.0);
    run->emergencyStop();
    QVERIFY(run->emergency());
    QVERIFY2(run->closureLabel()->text().startsWith(QStringLiteral("ARRÊT D'URGENCE")),
             qPrintable(run->closureLabel()->text()));
    test::saveScreenshot(w, QStringLiteral("robot-loop-4-emergency"));
    w->reject();
    installLanguage(QStringLiteral("en"));
  }

  void wizardLogLinesFollowTheLanguage() {
    // A line a wizard logged is written again in a language chosen later,
    // with that language's decimals, even once the wizard is closed.
    QVERIFY(installLanguage(QStringLiteral("en")));
    const EnglishAfterwards english;
    std::unique_ptr<QWizard> base = robotLoopWizard();
    auto* w = qobject_cast<RobotLoopWizard*>(base.get());
    QVERIFY(w);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    w->next();
    auto* run = w->runPage();
    run->start();
    QVERIFY(test::waitIdle(run->tasks(), 300000));
    run->advance(12.5);
    const double t = run->time();
    QVERIFY(t > 1.0);
    const int before = int(log_.entries().size());
    run->emergencyStop();
    int line = -1;
    for (int i = before; i < int(log_.entries().size()); ++i)
      if (log_.entries()[i].message().startsWith(QStringLiteral("Robot emergency stop at ")))
        line = i;
    QVERIFY2(line >= 0, qPrintable(log_.lines().join(QLatin1Char('\n'))));
    QCOMPARE(log_.entries()[line].message(),
             QStringLiteral("Robot emergency stop at %1 s")
                 .arg(QLocale(QLocale::English, QLocale::UnitedStates).toString(t, 'f', 1)));
    base.reset();  // the line outlives the wizard

    QVERIFY(installLanguage(QStringLiteral("fr")));
    const QString french = log_.entries()[line].message();
    QCOMPARE(french, QStringLiteral("Arrêt d'urgence du robot à %1 s")
                         .arg(QLocale(QLocale::French, QLocale::France).toString(t, 'f', 1)));
    QVERIFY(french.contains(QLatin1Char(',')));  // 12,5: the French decimal comma
    QVERIFY(log_.lines()[line].endsWith(french));
    QVERIFY(installLanguage(QStringLiteral("zh_CN")));
    const QString chinese = log_.entries()[line].message();
    QVERIFY2(chinese.contains(QStringLiteral("紧急停止")), qPrintable(chinese));
    QVERIFY(!chinese.contains(QStringLiteral("urgence")));
  }

  void screenshotsInFrenchAndChinese() {
    // The device check's two pages, the tests finished (not still running).
    const EnglishAfterwards english;  // however the test ends
    for (const QString& code : {QStringLiteral("fr"), QStringLiteral("zh_CN")}) {
      QVERIFY(installLanguage(code));
      std::unique_ptr<QWizard> base(
          createWizard(QStringLiteral("device-check"), {&doc_, settings_.get(), &log_}, nullptr));
      auto* w = qobject_cast<DeviceCheckWizard*>(base.get());
      w->show();
      QVERIFY(QTest::qWaitForWindowExposed(w));
      QVERIFY(test::waitIdle(w->listPage()->tasks()));
      QTableWidget* t = w->listPage()->table();
      for (int r = 3; r < t->rowCount(); ++r)
        t->item(r, 0)->setCheckState(Qt::Unchecked);
      test::saveScreenshot(w, QStringLiteral("device-check-1"));
      w->next();
      QVERIFY(test::waitIdle(w->testPage()->tasks(), 300000));
      QVERIFY(w->testPage()->passed(0));
      test::saveScreenshot(w, QStringLiteral("device-check-2"));
      w->reject();
    }
    test::saveWizardInLanguages(
        [&] {
          return createWizard(QStringLiteral("robot-loop"), {&doc_, settings_.get(), &log_},
                              nullptr);
        },
        QStringLiteral("robot-loop"), 1);
  }
};

HEADSCAN_GUI_TEST_MAIN(DeviceRobotWizardTest)
#include "device_robot_wizard_test.moc"
