#include "widgets/wizards/live_scan_run_page.h"

#include <QElapsedTimer>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "devices/sim/simulator.h"
#include "engine/core/error.h"
#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/hardware_pose.h"
#include "engine/fusion/hardware_pose_stream.h"
#include "engine/fusion/kinect_fusion.h"
#include "engine/fusion/measured_fill.h"
#include "engine/fusion/tsdf_volume.h"
#include "widgets/log_widget.h"
#include "widgets/task_runner.h"
#include "widgets/wizards/live_scan_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

namespace {
/// Depth as grey levels over the Kinect's near range (0.5 to 1.5 m), black where none.
QImage depthImage(const DepthImage& d) {
  QImage img(d.width(), d.height(), QImage::Format_Grayscale8);
  for (int v = 0; v < d.height(); ++v) {
    uchar* row = img.scanLine(v);
    for (int u = 0; u < d.width(); ++u) {
      const double m = d.metres(u, v);
      row[u] = m <= 0 ? 0 : static_cast<uchar>(std::clamp(255.0 - (m - 0.5) * 200.0, 30.0, 255.0));
    }
  }
  return img;
}

/// The raycast model shaded by its normals against a light at the camera.
/// A lone missed ray (a pixel between two hits across or above and below,
/// where a ray slips between voxels of a coarse volume) takes the mean of
/// those two, so the surface does not look pitted; anything larger stays.
QImage modelImage(const fusion::PointMap& normals, const Pose& pose) {
  QImage img(normals.width, normals.height, QImage::Format_RGB32);
  const Eigen::Vector3f view = pose.linear().col(2).cast<float>();
  const QRgb background = qRgb(30, 34, 40);
  for (int v = 0; v < normals.height; ++v) {
    auto* row = reinterpret_cast<QRgb*>(img.scanLine(v));
    for (int u = 0; u < normals.width; ++u) {
      const Eigen::Vector3f& n = normals(u, v);
      if (!fusion::isValid(n)) {
        row[u] = background;
        continue;
      }
      const float s = std::clamp(-n.dot(view), 0.0f, 1.0f);
      row[u] = qRgb(int(60 + 180 * s), int(58 + 170 * s), int(55 + 150 * s));
    }
  }
  const auto hit = [&](int u, int v) { return fusion::isValid(normals(u, v)); };
  const auto mean = [](QRgb a, QRgb b) {
    return qRgb((qRed(a) + qRed(b)) / 2, (qGreen(a) + qGreen(b)) / 2, (qBlue(a) + qBlue(b)) / 2);
  };
  for (int v = 1; v + 1 < normals.height; ++v) {
    auto* row = reinterpret_cast<QRgb*>(img.scanLine(v));
    const auto* up = reinterpret_cast<const QRgb*>(img.constScanLine(v - 1));
    const auto* down = reinterpret_cast<const QRgb*>(img.constScanLine(v + 1));
    for (int u = 1; u + 1 < normals.width; ++u) {
      if (hit(u, v)) continue;
      if (hit(u - 1, v) && hit(u + 1, v))
        row[u] = mean(row[u - 1], row[u + 1]);
      else if (hit(u, v - 1) && hit(u, v + 1))
        row[u] = mean(up[u], down[u]);
    }
  }
  return img;
}
}  // namespace

namespace {
struct ScanResult {
  std::shared_ptr<TriangleMesh> mesh;
  std::vector<ScanFrameLog> log;
};
}  // namespace

LiveScanRunPage::LiveScanRunPage(LiveScanWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Scanning"));
  setSubTitle(tr("Left: the depth image. Right: the model as fused so far, seen from the camera."));
  tasks_ = new TaskRunner(this);
  preview_mutex_ = std::make_shared<std::mutex>();
  preview_ = std::make_shared<ScanPreview>();
  preview_pending_ = std::make_shared<std::atomic<bool>>(false);
  auto* layout = new QVBoxLayout(this);
  auto* images = new QGridLayout();
  auto caption = [this](const QString& t) {
    auto* l = new QLabel(t, this);
    l->setAlignment(Qt::AlignCenter);
    return l;
  };
  images->addWidget(caption(tr("Depth")), 0, 0);
  images->addWidget(caption(tr("Model (raycast)")), 0, 1);
  depth_ = new QLabel(this);
  model_ = new QLabel(this);
  for (QLabel* l : {depth_, model_}) {
    l->setMinimumSize(384, 318);
    l->setAlignment(Qt::AlignCenter);
    // Each letterbox the colour of its image's background (depth: the far
    // range's grey 30, which fills most of a frame; the model: no surface),
    // so no band shows round the image.
    l->setStyleSheet(l == depth_ ? QStringLiteral("background: #1e1e1e;")
                                 : QStringLiteral("background: #1e2228;"));
    l->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  }
  images->addWidget(depth_, 1, 0);
  images->addWidget(model_, 1, 1);
  layout->addLayout(images, 1);
  // One figure of progress: how much of the turn round the subject the
  // camera has swept (the status line gives frames and rate, no percentage).
  coverage_ = new QProgressBar(this);
  coverage_->setObjectName(QStringLiteral("loopCoverage"));
  coverage_->setRange(0, 100);
  coverage_->setValue(0);
  coverage_->setFormat(tr("Loop covered: %p%"));
  layout->addWidget(coverage_);
  auto* bar = new QHBoxLayout();
  tracking_ = new QLabel(this);
  tracking_->setObjectName(QStringLiteral("trackingState"));
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("scanStatus"));
  status_->setWordWrap(true);
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  start_ = new QPushButton(tr("Start"), this);
  padButton(start_);
  start_->setObjectName(QStringLiteral("startScan"));
  stop_ = new QPushButton(tr("Stop and build the mesh"), this);
  padButton(stop_);
  stop_->setObjectName(QStringLiteral("stopScan"));
  stop_->setEnabled(false);
  // Buttons as wide as their text and its margins (padButton), whatever the language.
  for (QPushButton* b : {start_, stop_})
    b->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  bar->addWidget(tracking_);
  bar->addWidget(status_, 1);
  bar->addWidget(start_);
  bar->addWidget(stop_);
  layout->addLayout(bar);
  truth_ = new QLabel(this);
  truth_->setObjectName(QStringLiteral("scanTruth"));
  truth_->setWordWrap(true);
  truth_->setStyleSheet(QStringLiteral("QLabel { color: #5d6d7e; }"));
  layout->addWidget(truth_);
  connect(start_, &QPushButton::clicked, this, [this] { start(); });
  connect(stop_, &QPushButton::clicked, this, &LiveScanRunPage::stop);
  connect(tasks_, &TaskRunner::progressChanged, this, [this](double, const QString& stage) {
    if (stage == QLatin1String("extracting the mesh")) status_->setText(tr("Building the mesh…"));
  });
  connect(tasks_, &TaskRunner::failed, this, [this](const QString&, const QString& m) {
    status_->setText(tr("The scan failed: %1").arg(m));
    // A function of the language, so the line is re-translated after a switch.
    wizard_->context().log->error([m] { return tr("The scan failed: %1").arg(m); });
  });
  connect(tasks_, &TaskRunner::cancelled, this,
          [this] { status_->setText(tr("Scan cancelled; nothing kept.")); });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    start_->setEnabled(true);
    // After a scan, Start scans afresh (its mesh is replaced): say so.
    start_->setText(wizard_->mesh ? tr("Scan again") : tr("Start"));
    stop_->setEnabled(false);
    emit completeChanged();
  });
}

void LiveScanRunPage::initializePage() {
  wizard_->mesh.reset();
  log_.clear();
  status_->setText(tr("Press Start."));
  tracking_->clear();
  truth_->clear();
  coverage_->setValue(0);
}

void LiveScanRunPage::cleanupPage() {
  tasks_->cancel();
}

bool LiveScanRunPage::isComplete() const {
  return !tasks_->busy() && wizard_->mesh != nullptr;
}

void LiveScanRunPage::stop() {
  if (stop_flag_) stop_flag_->store(true);
}

bool LiveScanRunPage::start() {
  if (tasks_->busy()) return false;
  const LiveScanSettings settings = wizard_->settings();
  stop_flag_ = std::make_shared<std::atomic<bool>>(false);
  auto stopFlag = stop_flag_;
  auto mutex = preview_mutex_;
  auto preview = preview_;
  auto pending = preview_pending_;
  QPointer<LiveScanRunPage> self(this);
  shown_ = 0;
  log_.clear();
  wizard_->mesh.reset();
  start_->setEnabled(false);
  stop_->setEnabled(true);
  coverage_->setValue(0);
  truth_->clear();
  status_->setText(tr("Preparing the simulator…"));
  return tasks_->run<ScanResult>(
      tr("Scanning"),
      [settings, stopFlag, mutex, preview, pending, self](const Progress& progress) {
        const sim::SimulationOptions options = simulationOptions(settings);
        sim::SubjectChoice subject = sim::loadSubject(options, progress.sub(0, 0.05));
        sim::ScanSimulation simulation(options, std::move(subject.mesh), subject.head_height_m,
                                       subject.source);
        sim::SimulatedKinect camera(simulation);
        // The board's streams as the simulator records them; a live robot
        // delivers the same samples over its serial link as time passes,
        // and each is fed once to the running causal estimator.
        const SessionManifest manifest = simulation.manifest();
        const std::vector<ImuSample>& board_imu = simulation.imu().samples;
        const std::vector<OdometrySample>& board_odometry = simulation.trajectory().odometry();
        fusion::HardwarePoseOptions hardware_options;
        hardware_options.mode = fusion::HardwarePoseMode::Causal;
        fusion::HardwarePoseStream hardware(manifest, hardware_options);
        std::size_t imu_in = 0, odometry_in = 0;
        const fusion::FusionParams params =
            liveFusionParams(settings, simulation.scene().look_target);
        fusion::KinectFusion kf(params, camera.intrinsics());
        // Before the first samples the rig's start pose, as the estimator's world has it.
        const fusion::RobotRig rig = fusion::RobotRig::fromJson(manifest.robot, "simulated robot");
        kf.setInitialPose(fusion::cameraPoseOfBase(rig, rig.startPose()));
        const Eigen::Vector3d centre = simulation.scene().look_target;
        double first_angle = 0, angle = 0, swept = 0, truth_sq = 0;
        int truth_n = 0;
        ScanResult result;
        QElapsedTimer clock;
        clock.start();
        const int total = simulation.frameCount();
        // Every keep_every-th fused frame's depth and pose (about 300 frames
        // at most) for the measured hole filling after the loop.
        const int keep_every = std::max(1, (total + 299) / 300);
        std::vector<std::pair<DepthImage, Pose>> kept;
        int done = 0;
        std::optional<double> previous_t;  // the last frame given a hardware pose
        while (auto frame = camera.next()) {
          progress.checkCancelled();
          if (stopFlag->load()) break;
          // The simulator's truth is taken off the frame before anything else sees it.
          const std::optional<Pose> truth = std::move(frame->ground_truth);
          frame->ground_truth.reset();
          QElapsedTimer hardware_clock;
          hardware_clock.start();
          for (; imu_in < board_imu.size() && board_imu[imu_in].t <= frame->t; ++imu_in)
            hardware.addImu(board_imu[imu_in]);
          for (; odometry_in < board_odometry.size() && board_odometry[odometry_in].t <= frame->t;
               ++odometry_in)
            hardware.addOdometry(board_odometry[odometry_in]);
          // The pose with its absolute sigma (the anchor) and the motion's
          // sigma since the last frame that had one (the prior), as
          // `reconstruct` gives them from the offline estimator.
          const fusion::HardwarePoseStream::FrameHardware hw =
              hardware.frameAt(frame->t, previous_t);
          const double hardware_ms = hardware_clock.nsecsElapsed() * 1e-6;
          const fusion::FrameResult r =
              kf.processFrame(frame->depth, hw.pose, frame->index, hw.motion_sigma, hw.sigma);
          if (hw.pose) previous_t = frame->t;
          if (r.record.state != TrackingState::Rejected && done % keep_every == 0)
            kept.emplace_back(frame->depth, r.pose);
          const std::optional<Pose>& hardware_pose = hw.pose;
          ++done;
          ScanFrameLog entry;
          entry.index = frame->index;
          entry.t = frame->t;
          entry.imu_samples = imu_in;
          entry.odometry_samples = odometry_in;
          entry.hardware_ms = hardware_ms;
          entry.hardware = hardware_pose;
          entry.hardware_sigma = hw.sigma;
          entry.motion_sigma = hw.motion_sigma;
          entry.fused = r.pose;
          entry.truth = truth;
          entry.state = static_cast<int>(r.record.state);
          result.log.push_back(entry);
          if (truth) {
            truth_sq += (r.pose.translation() - truth->translation()).squaredNorm();
            ++truth_n;
          }
          const Eigen::Vector3d c = r.pose.translation() - centre;
          const double a = std::atan2(c.y(), c.x());
          if (done == 1) first_angle = angle = a;
          angle += std::remainder(a - angle, 2 * M_PI);
          swept = std::max(swept, std::abs(angle - first_angle));
          progress.sub(0.05, 0.95).report(double(done) / total, "fusing frames");
          // Only build images when the GUI has taken the previous ones.
          if (!pending->exchange(true)) {
            ScanPreview p;
            p.depth = depthImage(frame->depth);
            p.model = modelImage(kf.modelNormals(), kf.modelPose());
            p.frame = done;
            p.frames = total;
            p.fps = done / std::max(1e-3, clock.elapsed() / 1000.0);
            p.state = static_cast<int>(r.record.state);
            p.coverage = std::min(1.0, swept / (2 * M_PI));
            p.truth_rms_m = truth_n > 0 ? std::sqrt(truth_sq / truth_n) : 0.0;
            {
              std::lock_guard lock(*mutex);
              *preview = std::move(p);
            }
            QMetaObject::invokeMethod(
                self.data(),
                [self] {
                  if (self) self->showPreview();
                },
                Qt::QueuedConnection);
          }
        }
        progress.report(0.95, "extracting the mesh");
        result.mesh = std::make_shared<TriangleMesh>(
            fusion::extractMesh(kf.volume(), progress.sub(0.95, 0.97)));
        std::size_t next = 0;
        fusion::fillMeasuredHoles(
            *result.mesh, params.fill, fusion::PinholeF::from(camera.intrinsics()),
            [&](fusion::DepthMap& depth, Pose& T) {
              if (next == kept.size()) return false;
              fusion::depthToMetres(kept[next].first, depth);
              T = kept[next].second;
              ++next;
              return true;
            },
            static_cast<int>(kept.size()), progress.sub(0.97, 1.0));
        if (result.mesh->empty())
          throw InputError(std::string("scan"), "the fused volume holds no surface");
        return result;
      },
      [this](ScanResult& result) {
        wizard_->mesh = result.mesh;
        log_ = std::move(result.log);
        status_->setText(
            tr("Done: %n frame(s) fused, mesh of %1 triangles. Finish adds it to the document.",
               nullptr, int(log_.size()))
                .arg(locale().toString(qulonglong(result.mesh->faces.size()))));
      });
}

void LiveScanRunPage::showPreview() {
  ScanPreview p;
  {
    std::lock_guard lock(*preview_mutex_);
    p = *preview_;
  }
  preview_pending_->store(false);
  shown_ = p.frame;
  depth_->setPixmap(QPixmap::fromImage(p.depth).scaled(depth_->size(), Qt::KeepAspectRatio,
                                                       Qt::SmoothTransformation));
  model_->setPixmap(QPixmap::fromImage(p.model).scaled(model_->size(), Qt::KeepAspectRatio,
                                                       Qt::SmoothTransformation));
  static const char* colours[] = {"#1e8449", "#c0392b", "#b9770e", "#7f8c8d"};
  const QString names[] = {tr("Tracking: good"), tr("Tracking: LOST"), tr("Tracking: recovered"),
                           tr("Frame rejected")};
  const int s = std::clamp(p.state, 0, 3);
  tracking_->setText(names[s]);
  tracking_->setStyleSheet(
      QStringLiteral(
          "QLabel { color: white; background: %1; padding: 3px 8px; border-radius: 3px; }")
          .arg(QString::fromLatin1(colours[s])));
  const QLocale l = locale();
  status_->setText(tr("Frame %1 of %2 · %3 frames/s")
                       .arg(l.toString(p.frame), l.toString(p.frames), l.toString(p.fps, 'f', 1)));
  coverage_->setValue(int(std::lround(p.coverage * 100)));
  truth_->setText(tr("Simulator truth (not used by the scan): camera position error so far %1 mm "
                     "RMS.")
                      .arg(l.toString(p.truth_rms_m * 1000, 'f', 1)));
}

}  // namespace headscan::studio
