// The live scan wizard on the simulated Kinect v2: a short loop fused frame
// by frame gives a mesh layer near the subject, with hardware poses from
// the board's IMU and odometry through the causal estimator (never the
// simulator's truth) and a trajectory that tracks, given to the fusion with
// their sigmas (the motion prior and the absolute anchor, as reconstruct);
// one progress figure, one Cancel, buttons that fit their text; Stop ends
// early and still gives a mesh; cancelling keeps nothing.

#include <QAbstractButton>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QUndoStack>
#include <cmath>

#include "engine/fusion/hardware_pose.h"
#include "engine/fusion/kinect_fusion.h"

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

  /// The fusion's hardware poses are the causal estimator's on the board's
  /// samples received by each frame, and not the simulator's truth; the
  /// fused trajectory still follows the truth.
  void checkHardwarePoses(const LiveScanSettings& settings, const std::vector<ScanFrameLog>& log) {
    QCOMPARE(int(log.size()), settings.frames);
    // The same run, rebuilt here.
    const sim::SimulationOptions options = simulationOptions(settings);
    sim::SubjectChoice subject = sim::loadSubject(options);
    const sim::ScanSimulation simulation(options, std::move(subject.mesh), subject.head_height_m,
                                         subject.source);
    const auto& imu = simulation.imu().samples;
    const auto& odo = simulation.trajectory().odometry();
    fusion::HardwarePoseOptions causal;
    causal.mode = fusion::HardwarePoseMode::Causal;
    int with_hardware = 0, apart_from_truth = 0, with_motion = 0;
    double sq = 0, stream_ms_max = 0, stream_ms_sum = 0;
    std::optional<double> previous_t;
    const auto same = [](const std::optional<fusion::PoseSigma>& a,
                         const std::optional<fusion::PoseSigma>& b) {
      return a.has_value() == b.has_value() &&
             (!a || (a->rotation_rad == b->rotation_rad && a->translation_m == b->translation_m));
    };
    for (const ScanFrameLog& f : log) {
      QVERIFY(f.truth.has_value());
      // What the board had sent by the frame's time, and nothing after it.
      QVERIFY(f.imu_samples <= imu.size() && f.odometry_samples <= odo.size());
      QVERIFY(f.imu_samples == 0 || imu[f.imu_samples - 1].t <= f.t);
      QVERIFY(f.imu_samples == imu.size() || imu[f.imu_samples].t > f.t);
      QVERIFY(f.odometry_samples == odo.size() || odo[f.odometry_samples].t > f.t);
      const fusion::HardwarePoseEstimator so_far(
          simulation.manifest(),
          std::vector<ImuSample>(imu.begin(), imu.begin() + long(f.imu_samples)),
          std::vector<OdometrySample>(odo.begin(), odo.begin() + long(f.odometry_samples)), causal);
      const std::optional<Pose> expect = so_far.poseAt(f.t);
      QCOMPARE(f.hardware.has_value(), expect.has_value());
      if (f.hardware) {
        ++with_hardware;
        // The running estimator (HardwarePoseStream) is the batch, to the last bit.
        QVERIFY2(f.hardware->matrix() == expect->matrix(), qPrintable(QString::number(f.index)));
        // And so are the sigmas the fusion got: the absolute one (the
        // anchor) and the motion's since the previous frame (the prior).
        QVERIFY2(same(f.hardware_sigma, so_far.sigmaAt(f.t)), qPrintable(QString::number(f.index)));
        std::optional<fusion::PoseSigma> motion;
        if (previous_t)
          if (auto m = so_far.motionBetween(*previous_t, f.t)) motion = m->sigma;
        QVERIFY2(same(f.motion_sigma, motion), qPrintable(QString::number(f.index)));
        with_motion += f.motion_sigma.has_value();
        previous_t = f.t;
        // Truth is millimetres away: the estimate's own error.
        if (translationDistanceBetween(*f.hardware, *f.truth) > 1e-4) ++apart_from_truth;
      }
      sq += (f.fused.translation() - f.truth->translation()).squaredNorm();
      stream_ms_max = std::max(stream_ms_max, f.hardware_ms);
      stream_ms_sum += f.hardware_ms;
    }
    QVERIFY(with_hardware >= int(log.size()) - 1);  // all but the first frame, before any sample
    QVERIFY(with_motion >= with_hardware - 1);
    QVERIFY2(apart_from_truth >= with_hardware * 9 / 10,
             qPrintable(QString::number(apart_from_truth)));
    const double ate = std::sqrt(sq / double(log.size()));
    QVERIFY2(ate < 0.02, qPrintable(QString::number(ate)));
    // The figures docs/studio.md quotes: the error against truth, and what
    // rebuilding the estimator on a whole loop's samples costs a frame.
    QElapsedTimer clock;
    clock.start();
    const fusion::HardwarePoseEstimator whole(simulation.manifest(), imu, odo, causal);
    const double batch_ms = clock.nsecsElapsed() * 1e-6;
    qInfo(
        "live scan: %d frames, camera position error against truth %.1f mm RMS (no alignment); "
        "running estimator %.3f ms a frame (mean), %.3f ms (max); the batch rebuilt on the whole "
        "loop's %zu IMU + %zu odometry samples takes %.2f ms",
        int(log.size()), ate * 1000, stream_ms_sum / double(log.size()), stream_ms_max, imu.size(),
        odo.size(), batch_ms);
  }

  /// The live fusion used the anchor: the same frames fused again here with
  /// each frame's logged hardware pose and both sigmas give the logged
  /// poses, and without the absolute sigma (the motion prior alone, as the
  /// live scan tracked before) they do not.
  void checkAnchorUsed(const LiveScanSettings& settings, const std::vector<ScanFrameLog>& log) {
    const sim::SimulationOptions options = simulationOptions(settings);
    sim::SubjectChoice subject = sim::loadSubject(options);
    const sim::ScanSimulation simulation(options, std::move(subject.mesh), subject.head_height_m,
                                         subject.source);
    const fusion::FusionParams params = liveFusionParams(settings, simulation.scene().look_target);
    QVERIFY(params.pose.prior_in_icp);
    QCOMPARE(params.pose.absolute_prior_scale, kLiveAnchorScale);
    const fusion::RobotRig rig = fusion::RobotRig::fromJson(simulation.manifest().robot, "test");
    double anchored_diff = 0, unanchored_diff = 0;
    for (bool anchored : {true, false}) {
      sim::SimulatedKinect camera(simulation);
      fusion::KinectFusion kf(params, camera.intrinsics());
      kf.setInitialPose(fusion::cameraPoseOfBase(rig, rig.startPose()));
      std::size_t k = 0;
      while (auto frame = camera.next()) {
        QVERIFY(k < log.size());
        const ScanFrameLog& f = log[k++];
        QCOMPARE(f.index, frame->index);
        const fusion::FrameResult r =
            kf.processFrame(frame->depth, f.hardware, f.index, f.motion_sigma,
                            anchored ? f.hardware_sigma : std::nullopt);
        double& diff = anchored ? anchored_diff : unanchored_diff;
        diff = std::max(diff, translationDistanceBetween(r.pose, f.fused));
      }
      QCOMPARE(k, log.size());
    }
    // The same loop again (threads may sum in another order: micrometres).
    QVERIFY2(anchored_diff < 2e-5, qPrintable(QString::number(anchored_diff)));
    QVERIFY2(unanchored_diff > 1e-4, qPrintable(QString::number(unanchored_diff)));
    qInfo("live scan: replayed with the anchor %.4f mm from the live poses (max), without %.2f mm",
          anchored_diff * 1000, unanchored_diff * 1000);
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
    QTRY_VERIFY_WITH_TIMEOUT(run->framesShown() > 0 || !run->tasks()->busy(), 120000);
    QVERIFY2(run->framesShown() > 0, qPrintable(log_.lines().join(QLatin1Char('\n'))));
    // One progress figure (the loop covered) and one Cancel (the wizard's).
    QVERIFY(!run->statusLabel()->text().contains(QLatin1Char('%')));
    for (QAbstractButton* b : run->findChildren<QAbstractButton*>())
      QVERIFY2(!b->isVisible() || !b->text().contains(QStringLiteral("Cancel")),
               qPrintable(b->text()));
    // The stop button is as wide as its text, enabled or not.
    QVERIFY(run->stopButton()->isEnabled());
    QVERIFY(run->stopButton()->width() >= run->stopButton()->sizeHint().width());
    QVERIFY(run->stopButton()->width() < run->width() / 3);
    test::saveScreenshot(w, QStringLiteral("live-scan-2-running"));
    QVERIFY(test::waitIdle(run->tasks(), 600000));
    QVERIFY2(run->isComplete(), qPrintable(log_.lines().join(QLatin1Char('\n'))));
    QVERIFY(!run->stopButton()->isEnabled());
    QVERIFY(run->stopButton()->width() >= run->stopButton()->sizeHint().width());
    QCOMPARE(run->coverageBar()->value(), 100);
    checkHardwarePoses(w->settings(), run->frameLog());
    checkAnchorUsed(w->settings(), run->frameLog());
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

  void setupPageNumbersInFrench() {
    QVERIFY(installLanguage(QStringLiteral("fr")));
    std::unique_ptr<QWizard> holder(
        createWizard(QStringLiteral("live-scan"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<LiveScanWizard*>(holder.get());
    QVERIFY2(w->setupPage()->voxelSpin()->text().contains(QStringLiteral("2,0")),
             qPrintable(w->setupPage()->voxelSpin()->text()));
    holder.reset();
    installLanguage(QStringLiteral("en"));
  }

  void runningPagesInFrench() {
    QVERIFY(installLanguage(QStringLiteral("fr")));
    struct English {
      ~English() { installLanguage(QStringLiteral("en")); }
    } english;
    std::unique_ptr<QWizard> holder;
    // As many frames as the English run: with 12 on the loop (30 degrees
    // apart) tracking is lost, which is right but not what this page shows.
    LiveScanWizard* w = open(holder, 36);
    QVERIFY(QTest::qWaitForWindowExposed(w));
    w->next();
    auto* run = w->runPage();
    QVERIFY(run->start());
    QTRY_VERIFY_WITH_TIMEOUT(run->framesShown() > 0 || !run->tasks()->busy(), 120000);
    QVERIFY2(run->framesShown() > 0, qPrintable(log_.lines().join(QLatin1Char('\n'))));
    test::saveScreenshot(w, QStringLiteral("live-scan-2-running"));
    QVERIFY(test::waitIdle(run->tasks(), 300000));
    QVERIFY(run->isComplete());
    // The simulator-truth figure in the language's own decimals.
    QVERIFY2(run->truthLabel()->text().contains(QLatin1Char(',')),
             qPrintable(run->truthLabel()->text()));
    QVERIFY(run->stopButton()->width() >= run->stopButton()->sizeHint().width());
    // After a scan, Start says it scans again.
    QCOMPARE(run->startButton()->text(), QStringLiteral("Numériser à nouveau"));
    test::saveScreenshot(w, QStringLiteral("live-scan-3-done"));
    w->reject();
  }

  void screenshotsInFrenchAndChinese() {
    // Page 1 with the settings the runs scan with (36 frames, 128 voxels of
    // 4 mm), as the English capture has them.
    struct English {
      ~English() { installLanguage(QStringLiteral("en")); }
    } english;
    for (const QString& code : {QStringLiteral("fr"), QStringLiteral("zh_CN")}) {
      QVERIFY(installLanguage(code));
      std::unique_ptr<QWizard> holder;
      LiveScanWizard* w = open(holder, 36);
      QVERIFY(QTest::qWaitForWindowExposed(w));
      QCOMPARE(w->setupPage()->framesSpin()->value(), 36);
      test::saveScreenshot(w, QStringLiteral("live-scan-1"));
    }
  }
};

HEADSCAN_GUI_TEST_MAIN(LiveScanWizardTest)
#include "live_scan_wizard_test.moc"
