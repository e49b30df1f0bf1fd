#pragma once
// Live scan wizard, page 1: the camera and the reconstruction settings.

#include <QWizardPage>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace headscan::studio {

class LiveScanWizard;

class LiveScanSetupPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit LiveScanSetupPage(LiveScanWizard* wizard);
  bool validatePage() override;
  QSpinBox* framesSpin() const { return frames_; }
  QSpinBox* resolutionSpin() const { return resolution_; }
  QDoubleSpinBox* voxelSpin() const { return voxel_; }
  QComboBox* sourceCombo() const { return source_; }

 private:
  LiveScanWizard* wizard_;
  QComboBox* source_;
  QSpinBox* frames_;
  QSpinBox* resolution_;
  QDoubleSpinBox* voxel_;
  QDoubleSpinBox* weight_;
};

}  // namespace headscan::studio
