#pragma once
// The wizards the studio offers, by name: "device-check", "robot-loop",
// "live-scan", "head-crop", "scale-to-printer", "hausdorff". Each drives one
// engine stage and is built only when that stage is (widgets/CMakeLists.txt).

#include <QString>
#include <QStringList>

#include "widgets/studio_context.h"

class QWidget;
class QWizard;

namespace headscan::studio {

QStringList wizardNames();
bool wizardAvailable(const QString& name);
/// A new wizard working on `context`, or nullptr when this build lacks it.
QWizard* createWizard(const QString& name, const StudioContext& context, QWidget* parent);

/// Sets the translated texts of QWizard's buttons (Qt's own translations
/// are not installed with the studio).
void translateWizardButtons(QWizard* wizard);

}  // namespace headscan::studio
