#pragma once
// Live scan wizard, page 2: the scan running. Start runs the camera and the
// fusion on a worker; each frame's depth image and model raycast come back
// as images (the newest wins, none queue up), with the tracking state, the
// frame rate and the loop coverage. Stop ends the loop and extracts the
// mesh; Cancel (in the progress bar) drops the run.

#include <QImage>
#include <QWizardPage>
#include <atomic>
#include <memory>
#include <mutex>

class QLabel;
class QPushButton;

namespace headscan::studio {

class LiveScanWizard;
class TaskRunner;

/// What the worker shows after each frame.
struct ScanPreview {
  QImage depth, model;
  int frame = 0, frames = 0;
  double fps = 0;
  int state = 0;        // TrackingState: 0 good, 1 lost, 2 recovered, 3 rejected
  double coverage = 0;  // fraction of the loop's 10-degree sectors seen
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
  QLabel* statusLabel() const { return status_; }

 private:
  void showPreview();

  LiveScanWizard* wizard_;
  QLabel* depth_;
  QLabel* model_;
  QLabel* status_;
  QLabel* tracking_;
  QPushButton* start_;
  QPushButton* stop_;
  TaskRunner* tasks_;
  std::shared_ptr<std::atomic<bool>> stop_flag_;
  std::shared_ptr<std::mutex> preview_mutex_;
  std::shared_ptr<ScanPreview> preview_;
  std::shared_ptr<std::atomic<bool>> preview_pending_;
  int shown_ = 0;
};

}  // namespace headscan::studio
