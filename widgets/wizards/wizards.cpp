#include "widgets/wizards/wizards.h"

#include <QWizard>

#include "widgets/studio_features.h"

#ifdef HEADSCAN_STUDIO_HAUSDORFF
#include "widgets/wizards/hausdorff_wizard.h"
#endif
#ifdef HEADSCAN_STUDIO_HEAD_CROP
#include "widgets/wizards/head_crop_wizard.h"
#endif
#ifdef HEADSCAN_STUDIO_SCALE
#include "widgets/wizards/scale_wizard.h"
#endif
#ifdef HEADSCAN_STUDIO_DEVICE_CHECK
#include "widgets/wizards/device_check_wizard.h"
#endif
#ifdef HEADSCAN_STUDIO_ROBOT_LOOP
#include "widgets/wizards/robot_loop_wizard.h"
#endif
#ifdef HEADSCAN_STUDIO_LIVE_SCAN
#include "widgets/wizards/live_scan_wizard.h"
#endif

namespace headscan::studio {

QStringList wizardNames() {
  return {QStringLiteral("device-check"),     QStringLiteral("robot-loop"),
          QStringLiteral("live-scan"),        QStringLiteral("head-crop"),
          QStringLiteral("scale-to-printer"), QStringLiteral("hausdorff")};
}

bool wizardAvailable(const QString& name) {
#ifdef HEADSCAN_STUDIO_HAUSDORFF
  if (name == QLatin1String("hausdorff")) return true;
#endif
#ifdef HEADSCAN_STUDIO_HEAD_CROP
  if (name == QLatin1String("head-crop")) return true;
#endif
#ifdef HEADSCAN_STUDIO_SCALE
  if (name == QLatin1String("scale-to-printer")) return true;
#endif
#ifdef HEADSCAN_STUDIO_DEVICE_CHECK
  if (name == QLatin1String("device-check")) return true;
#endif
#ifdef HEADSCAN_STUDIO_ROBOT_LOOP
  if (name == QLatin1String("robot-loop")) return true;
#endif
#ifdef HEADSCAN_STUDIO_LIVE_SCAN
  if (name == QLatin1String("live-scan")) return true;
#endif
  (void)name;
  return false;
}

QWizard* createWizard(const QString& name, const StudioContext& context, QWidget* parent) {
  QWizard* w = nullptr;
#ifdef HEADSCAN_STUDIO_HAUSDORFF
  if (name == QLatin1String("hausdorff")) w = new HausdorffWizard(context, parent);
#endif
#ifdef HEADSCAN_STUDIO_HEAD_CROP
  if (name == QLatin1String("head-crop")) w = new HeadCropWizard(context, parent);
#endif
#ifdef HEADSCAN_STUDIO_SCALE
  if (name == QLatin1String("scale-to-printer")) w = new ScaleWizard(context, parent);
#endif
#ifdef HEADSCAN_STUDIO_DEVICE_CHECK
  if (name == QLatin1String("device-check")) w = new DeviceCheckWizard(context, parent);
#endif
#ifdef HEADSCAN_STUDIO_ROBOT_LOOP
  if (name == QLatin1String("robot-loop")) w = new RobotLoopWizard(context, parent);
#endif
#ifdef HEADSCAN_STUDIO_LIVE_SCAN
  if (name == QLatin1String("live-scan")) w = new LiveScanWizard(context, parent);
#endif
  (void)name;
  (void)context;
  (void)parent;
  if (w) translateWizardButtons(w);
  return w;
}

void translateWizardButtons(QWizard* wizard) {
  wizard->setButtonText(QWizard::BackButton, QWizard::tr("< &Back"));
  wizard->setButtonText(QWizard::NextButton, QWizard::tr("&Next >"));
  wizard->setButtonText(QWizard::CommitButton, QWizard::tr("Commit"));
  wizard->setButtonText(QWizard::FinishButton, QWizard::tr("&Finish"));
  wizard->setButtonText(QWizard::CancelButton, QWizard::tr("Cancel"));
  wizard->setButtonText(QWizard::HelpButton, QWizard::tr("&Help"));
  wizard->setWizardStyle(QWizard::ClassicStyle);
  // Fusion sizes a group box title with the normal font but draws it bold,
  // which clips its last letter; a bold font on the box itself (children
  // keep theirs: style sheet fonts do not propagate) makes the two agree.
  wizard->setStyleSheet(QStringLiteral("QGroupBox { font-weight: bold; }"));
  wizard->setOption(QWizard::NoBackButtonOnStartPage, true);
}

}  // namespace headscan::studio
