// The device check (USB classification of the hardware the paper uses, the
// simulated devices always offered and passing their tests) and the robot
// loop (13/16 rpm on the simulated robot: odometry and IMU paths, loop
// closure after one turn, stop and emergency stop).

#include <QDoubleSpinBox>
#include <QLabel>
#include <QTableWidget>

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
    test::saveScreenshot(w, QStringLiteral("device-check-2-tests"));
    w->accept();
    QCOMPARE(settings_->depthDevice(), QStringLiteral("sim-kinect2"));
  }

  void robotLoopClosesAfterOneTurn() {
    std::unique_ptr<QWizard> base(
        createWizard(QStringLiteral("robot-loop"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<RobotLoopWizard*>(base.get());
    QVERIFY(w);
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(w->setupPage()->isComplete());
    QVERIFY(w->setupPage()->summary()->text().contains(
        QStringLiteral("127")));              // the design's loop period
    w->setupPage()->leftRpm()->setValue(17);  // inner faster than outer
    QVERIFY(!w->setupPage()->isComplete());
    w->setupPage()->leftRpm()->setValue(13);
    test::saveScreenshot(w, QStringLiteral("robot-loop-1-setup"));
    w->next();
    auto* run = w->runPage();
    run->start();
    QVERIFY(test::waitIdle(run->tasks(), 300000));
    run->stop();
    QVERIFY(run->stopped());
    run->advance(30.0);
    QVERIFY(!run->loopClosed());
    QVERIFY(run->plot()->pointCount(1) > 10);
    QVERIFY(run->plot()->pointCount(2) > 10);
    test::saveScreenshot(w, QStringLiteral("robot-loop-2-running"));
    run->advance(200.0);  // to the end: a little more than one loop
    QVERIFY2(run->loopClosed(), qPrintable(QString::number(run->gap())));
    test::saveScreenshot(w, QStringLiteral("robot-loop-3-closed"));
    run->emergencyStop();
    QVERIFY(run->emergency());
    const double t = run->time();
    run->start();  // refused after an emergency stop
    run->advance(5.0);
    QCOMPARE(run->time(), t);
  }

  void screenshotsInFrenchAndChinese() {
    test::saveWizardInLanguages(
        [&] {
          return createWizard(QStringLiteral("device-check"), {&doc_, settings_.get(), &log_},
                              nullptr);
        },
        QStringLiteral("device-check"), 1);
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
