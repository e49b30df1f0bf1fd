#include "widgets/wizards/wizards.h"

#include <QWizard>

#include "widgets/wizards/device_check_wizard.h"
#include "widgets/wizards/hausdorff_wizard.h"
#include "widgets/wizards/head_crop_wizard.h"
#include "widgets/wizards/live_scan_wizard.h"
#include "widgets/wizards/robot_loop_wizard.h"
#include "widgets/wizards/scale_wizard.h"

namespace headscan::studio {

QStringList wizardNames() {
  return {QStringLiteral("device-check"),     QStringLiteral("robot-loop"),
          QStringLiteral("live-scan"),        QStringLiteral("head-crop"),
          QStringLiteral("scale-to-printer"), QStringLiteral("hausdorff")};
}

QWizard* createWizard(const QString& name, const StudioContext& context, QWidget* parent) {
  QWizard* w = nullptr;
  if (name == QLatin1String("hausdorff"))
    w = new HausdorffWizard(context, parent);
  else if (name == QLatin1String("head-crop"))
    w = new HeadCropWizard(context, parent);
  else if (name == QLatin1String("scale-to-printer"))
    w = new ScaleWizard(context, parent);
  else if (name == QLatin1String("device-check"))
    w = new DeviceCheckWizard(context, parent);
  else if (name == QLatin1String("robot-loop"))
    w = new RobotLoopWizard(context, parent);
  else if (name == QLatin1String("live-scan"))
    w = new LiveScanWizard(context, parent);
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
