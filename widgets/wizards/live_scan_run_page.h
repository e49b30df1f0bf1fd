#pragma once
// Live scan wizard, page 2: the scan running. Start runs the camera and the
// fusion on a worker; each frame's depth image and model raycast come back
// as images (the newest wins, none queue up), with the tracking state, the
// frame rate and the loop coverage. Stop ends the loop and extracts the
// mesh; the wizard's Cancel drops the run.
//
// The hardware pose of each frame is what a live robot gives: the IMU and
// odometry samples the board has sent up to the frame's time (the
// simulator's robot and IMU, as `headscan simulate` records them) through
// the engine's causal hardware pose (fusion::HardwarePoseStream, fed each
// sample once), given to KinectFusion with its sigmas as `reconstruct`
// gives the offline one: the motion's as ICP's prior, the absolute one as
// the anchor (liveFusionParams, kLiveAnchorScale).
// The simulator's ground truth never reaches the fusion: it is taken off
// each frame and only measures the "simulator truth" figure shown apart.

#include <QImage>
#include <QWizardPage>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "engine/core/camera.h"
#include "engine/fusion/pose_blend.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace headscan::studio {

class LiveScanWizard;
class TaskRunner;

/// What the worker shows after each frame.
struct ScanPreview {
  QImage depth, model;
  int frame = 0, frames = 0;
  double fps = 0;
  int state = 0;           // TrackingState: 0 good, 1 lost, 2 recovered, 3 rejected
  double coverage = 0;     // fraction of the full turn round the subject the camera has swept
  double truth_rms_m = 0;  // simulator truth: RMS camera position error of the frames so far
};

/// One fused frame, as the fusion saw it (tests and the log).
struct ScanFrameLog {
  int index = 0;
  double t = 0;                 // the frame's time (session clock)
  std::size_t imu_samples = 0;  // IMU samples received by then (a prefix of the board's)
  std::size_t odometry_samples = 0;
  double hardware_ms = 0;        // feeding the new samples and asking the pose (processor-bound)
  std::optional<Pose> hardware;  // the hardware pose fed to KinectFusion (none: not yet)
  std::optional<fusion::PoseSigma> hardware_sigma;  // its absolute 1-sigma (the anchor's)
  std::optional<fusion::PoseSigma> motion_sigma;    // the motion's since the previous pose
  Pose fused = Pose::Identity();                    // the pose KinectFusion used
  std::optional<Pose> truth;  // the simulator's, kept apart (never fed to the fusion)
  int state = 0;
};

class LiveScanRunPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit LiveScanRunPage(LiveScanWizard* wizard);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;

  bool start();
  /// Ends the loop after the current frame and extracts the mesh.
  void stop();
  TaskRunner* tasks() const { return tasks_; }
  /// Frames shown so far and the last tracking state (tests).
  int framesShown() const { return shown_; }
  /// The frames of the last completed scan, in order (empty before one ends).
  const std::vector<ScanFrameLog>& frameLog() const { return log_; }
  QLabel* statusLabel() const { return status_; }
  QLabel* truthLabel() const { return truth_; }
  QProgressBar* coverageBar() const { return coverage_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* stopButton() const { return stop_; }

 private:
  void showPreview();

  LiveScanWizard* wizard_;
  QLabel* depth_;
  QLabel* model_;
  QLabel* status_;
  QLabel* tracking_;
  QLabel* truth_;
  QProgressBar* coverage_;
  QPushButton* start_;
  QPushButton* stop_;
  TaskRunner* tasks_;
  std::shared_ptr<std::atomic<bool>> stop_flag_;
  std::shared_ptr<std::mutex> preview_mutex_;
  std::shared_ptr<ScanPreview> preview_;
  std::shared_ptr<std::atomic<bool>> preview_pending_;
  std::vector<ScanFrameLog> log_;
  int shown_ = 0;
};

}  // namespace headscan::studio
