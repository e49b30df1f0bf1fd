#pragma once
// Head crop wizard, page 1: the reconstruction to crop, where the camera
// poses come from (a session layer, or an assumed 1 m loop round the mesh
// for a mesh without one), the algorithm (table or seated), and the
// automatic selection, run on a worker.

#include <QWizardPage>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QRadioButton;

namespace headscan::studio {

class HeadCropWizard;
class TaskRunner;

class HeadCropSourcePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit HeadCropSourcePage(HeadCropWizard* wizard);
  void initializePage() override;
  bool isComplete() const override;
  /// Runs the automatic selection; Next waits for it.
  bool validatePage() override;

  QComboBox* meshCombo() const { return mesh_; }
  QComboBox* posesCombo() const { return poses_; }
  void setSeated(bool seated);
  TaskRunner* tasks() const { return tasks_; }
  /// The bust depth of Algorithm 2 (enabled only while it is chosen).
  QDoubleSpinBox* bustDepthSpin() const { return offset_; }

 private:
  void fill();

  HeadCropWizard* wizard_;
  QComboBox* mesh_;
  QComboBox* poses_;
  QRadioButton* table_;
  QRadioButton* seated_;
  QDoubleSpinBox* offset_;
  QDoubleSpinBox* loop_height_;
  QLabel* status_;
  TaskRunner* tasks_;
  bool selected_ = false;
};

}  // namespace headscan::studio
