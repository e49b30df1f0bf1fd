#include "widgets/wizards/live_scan_setup_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

#include "widgets/wizards/live_scan_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

LiveScanSetupPage::LiveScanSetupPage(LiveScanWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Camera and reconstruction"));
  setSubTitle(tr(
      "The robot carries the camera once round the subject; the frames are fused as they arrive."));
  auto* layout = new QVBoxLayout(this);
  auto* cam = new QGroupBox(tr("Camera"), this);
  auto* cf = new QFormLayout(cam);
  source_ = new QComboBox(cam);
  source_->setObjectName(QStringLiteral("scanSource"));
  source_->addItem(tr("Simulated Kinect v2: head model on a table"), false);
  source_->addItem(tr("Simulated Kinect v2: seated person"), true);
  frames_ = new QSpinBox(cam);
  frames_->setRange(10, 4000);
  frames_->setValue(wizard->settings().frames);
  cf->addRow(tr("Depth camera:"), source_);
  cf->addRow(tr("Frames over the loop:"), frames_);
  auto* note =
      new QLabel(tr("Live Kinect v2 cameras appear here once the Device check finds one."), cam);
  note->setWordWrap(true);
  cf->addRow(note);
  layout->addWidget(cam);
  auto* rec = new QGroupBox(tr("Reconstruction (KinectFusion)"), this);
  auto* rf = new QFormLayout(rec);
  resolution_ = new QSpinBox(rec);
  resolution_->setRange(64, 512);
  resolution_->setSingleStep(64);
  resolution_->setValue(wizard->settings().resolution);
  voxel_ = new QDoubleSpinBox(rec);
  voxel_->setRange(0.5, 10);
  voxel_->setDecimals(1);
  voxel_->setValue(wizard->settings().voxel_mm);
  voxel_->setSuffix(tr(" mm"));
  weight_ = new QDoubleSpinBox(rec);
  weight_->setRange(0, 1);
  weight_->setSingleStep(0.05);
  weight_->setValue(wizard->settings().icp_weight);
  rf->addRow(tr("Volume (voxels per side):"), resolution_);
  rf->addRow(tr("Voxel size:"), voxel_);
  rf->addRow(tr("Weight of the ICP pose (the rest: IMU and odometry):"), weight_);
  layout->addWidget(rec);
  layout->addStretch(1);
  alignFormLabels({cf, rf});
}

bool LiveScanSetupPage::validatePage() {
  auto& s = wizard_->settings();
  s.seated = source_->currentData().toBool();
  s.frames = frames_->value();
  s.resolution = resolution_->value() / 8 * 8;
  s.voxel_mm = voxel_->value();
  s.icp_weight = weight_->value();
  return true;
}

}  // namespace headscan::studio
