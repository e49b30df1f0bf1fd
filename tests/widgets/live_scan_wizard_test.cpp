// The live scan wizard on the simulated Kinect v2: a short loop fused frame
// by frame gives a mesh layer near the subject; Stop ends early and still
// gives a mesh; cancelling keeps nothing.

#include <QLabel>
#include <QSpinBox>
#include <QUndoStack>

#include "tests/widgets/gui_test.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"
#include "widgets/wizards/live_scan_run_page.h"
#include "widgets/wizards/live_scan_setup_page.h"
#include "widgets/wizards/live_scan_wizard.h"
#include "widgets/wizards/wizards.h"

using namespace headscan;
using namespace headscan::studio;

class LiveScanWizardTest : public QObject {
  Q_OBJECT
  Document doc_;
  Log log_;
  std::unique_ptr<StudioSettings> settings_;

  LiveScanWizard* open(std::unique_ptr<QWizard>& holder, int frames) {
    holder.reset(
        createWizard(QStringLiteral("live-scan"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<LiveScanWizard*>(holder.get());
    w->resize(1280, 800);
    w->show();
    // Small and coarse, so the test runs in seconds on two cores.
    w->setupPage()->framesSpin()->setValue(frames);
    w->setupPage()->resolutionSpin()->setValue(128);
    w->setupPage()->voxelSpin()->setValue(4.0);
    return w;
  }

 private slots:
  void initTestCase() {
    settings_ = std::make_unique<StudioSettings>(
        QString::fromStdString((test::scratchDir("studio-scan") / "settings.ini").string()));
    installLanguage(QStringLiteral("en"));
  }

  void aScanProducesAMeshLayer() {
    std::unique_ptr<QWizard> holder;
    LiveScanWizard* w = open(holder, 36);
    QVERIFY(QTest::qWaitForWindowExposed(w));
    test::saveScreenshot(w, QStringLiteral("live-scan-1-setup"));
    w->next();
    auto* run = w->runPage();
    QVERIFY(!run->isComplete());
    QVERIFY(run->start());
    QTRY_VERIFY_WITH_TIMEOUT(run->framesShown() > 0, 120000);
    test::saveScreenshot(w, QStringLiteral("live-scan-2-running"));
    QVERIFY(test::waitIdle(run->tasks(), 600000));
    QVERIFY2(run->isComplete(), qPrintable(log_.lines().join(QLatin1Char('\n'))));
    QVERIFY(w->mesh && w->mesh->faces.size() > 1000);
    // The bust stands on the scene's support: the mesh's extent is a head's, not a room's.
    const Vec3d size = w->mesh->bounds().size();
    QVERIFY2(size.maxCoeff() < 0.6, qPrintable(QString::number(size.maxCoeff())));
    test::saveScreenshot(w, QStringLiteral("live-scan-3-done"));
    const int before = doc_.count();
    w->accept();
    QCOMPARE(doc_.count(), before + 1);
    QCOMPARE(doc_.at(doc_.count() - 1).mesh, w->mesh);
  }

  void stopEndsEarlyAndCancelKeepsNothing() {
    std::unique_ptr<QWizard> holder;
    LiveScanWizard* w = open(holder, 400);
    w->next();
    auto* run = w->runPage();
    QVERIFY(run->start());
    QTRY_VERIFY_WITH_TIMEOUT(run->framesShown() >= 3, 120000);
    run->stop();
    QVERIFY(test::waitIdle(run->tasks(), 300000));
    QVERIFY(run->isComplete());
    QVERIFY(run->framesShown() < 400);

    const int layers = doc_.count();
    QVERIFY(run->start());
    QTRY_VERIFY_WITH_TIMEOUT(run->framesShown() >= 1, 120000);
    run->tasks()->cancel();
    QVERIFY(test::waitIdle(run->tasks(), 120000));
    QVERIFY(!run->isComplete());
    QVERIFY(!w->mesh);
    w->reject();
    QCOMPARE(doc_.count(), layers);
  }

  void screenshotsInFrenchAndChinese() {
    test::saveWizardInLanguages(
        [&] {
          return createWizard(QStringLiteral("live-scan"), {&doc_, settings_.get(), &log_},
                              nullptr);
        },
        QStringLiteral("live-scan"), 1);
  }
};

HEADSCAN_GUI_TEST_MAIN(LiveScanWizardTest)
#include "live_scan_wizard_test.moc"
