#pragma once
// Hausdorff wizard, page 2: alignment of A onto B. Automatic (principal
// axes, then trimmed point-to-plane ICP), by point pairs picked on both
// meshes (Umeyama, optionally refined by ICP), or none. The preview shows A
// (orange) over the reference (grey, translucent).

#include <QWizardPage>
#include <vector>

#include "engine/core/mesh.h"

class QButtonGroup;
class QCheckBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QWidget;

namespace headscan::studio {

class HausdorffWizard;
class TaskRunner;
class View3D;

class HausdorffAlignPage : public QWizardPage {
  Q_OBJECT
 public:
  enum Mode { None = 0, Automatic = 1, PointPairs = 2 };
  explicit HausdorffAlignPage(HausdorffWizard* wizard);
  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;

  void setMode(Mode mode);
  Mode mode() const;
  /// Starts the alignment on a worker (the Align button).
  bool runAlignment();
  /// Adds a picked point on A or on B (what a click in the pair views does).
  void addPairPoint(bool on_a, const Vec3d& p);
  View3D* preview() const { return preview_; }
  TaskRunner* tasks() const { return tasks_; }
  QLabel* resultLabel() const { return result_; }

 private:
  void invalidate();
  void showPreview();
  void refreshPairs();

  HausdorffWizard* wizard_;
  QButtonGroup* mode_;
  QCheckBox* scale_;
  QCheckBox* refine_;
  QPushButton* align_;
  QLabel* result_;
  View3D* preview_;
  QWidget* pairs_box_;
  View3D* pick_a_;
  View3D* pick_b_;
  QTableWidget* pairs_;
  std::vector<Vec3d> points_a_, points_b_;
  TaskRunner* tasks_;
  bool done_ = false;
};

}  // namespace headscan::studio
