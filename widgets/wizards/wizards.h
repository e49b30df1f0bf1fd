#pragma once
// The wizards the studio offers, by name: "device-check", "robot-loop",
// "live-scan", "head-crop", "scale-to-printer", "hausdorff". Each drives one
// engine stage (or the devices) and is built lazily, when first asked for.

#include <QString>
#include <QStringList>

#include "widgets/studio_context.h"

class QWidget;
class QWizard;

namespace headscan::studio {

QStringList wizardNames();
/// A new wizard working on `context`, or nullptr for a name not in wizardNames().
QWizard* createWizard(const QString& name, const StudioContext& context, QWidget* parent);

/// Sets the translated texts of QWizard's buttons (Qt's own translations
/// are not installed with the studio).
void translateWizardButtons(QWizard* wizard);

}  // namespace headscan::studio
