#pragma once
// The wizards the studio offers, by name: "device-check", "robot-loop",
// "live-scan", "head-crop", "scale-to-printer", "hausdorff". Each drives one
// engine stage (or the devices) and is built lazily, when first asked for.
// Also the layout helpers every wizard page and studio dialog shares.

#include <QList>
#include <QSize>
#include <QString>
#include <QStringList>

#include "widgets/studio_context.h"

class QAbstractButton;
class QFormLayout;
class QWidget;
class QWizard;

namespace headscan::studio {

QStringList wizardNames();
/// A new wizard working on `context`, or nullptr for a name not in wizardNames().
/// The wizard gets translated buttons sized to their text and a size
/// proportional to the screen it opens on (sizeDialogToScreen).
QWizard* createWizard(const QString& name, const StudioContext& context, QWidget* parent);

/// Sets the translated texts of QWizard's buttons (Qt's own translations
/// are not installed with the studio) and makes each button at least as
/// wide as its text; done again by itself when the language changes.
void translateWizardButtons(QWizard* wizard);

/// Gives `button` room round its text: its minimum width becomes the width
/// of its text (mnemonic '&' left out) and icon plus a margin of
/// max(12 px, the font's height) on each side, never less than the style's
/// own size hint. It follows the button from then on: whenever the text,
/// font or language has changed (a page's retranslate, "Start" becoming
/// "Resume") the width is worked out again before the next paint settles,
/// so pages call it once, after creating the button. The wizards' own
/// buttons get it from translateWizardButtons(). Safe to call twice.
void padButton(QAbstractButton* button);

/// The smallest margin padButton() leaves on each side of a button's text, in pixels.
constexpr int kButtonTextMargin = 12;

/// The size a dialog opens at on a screen whose available area is
/// `available`: `fraction` of it in each direction (0.75 for the wizards),
/// at least `minimum` (the dialog's minimumSizeHint) and at least
/// `comfortable` where the screen has room, never more than `available`.
/// Pure, so that the GUI tests can ask what a dialog gets on a screen they
/// do not have.
QSize dialogSizeFor(QSize available, QSize minimum, QSize comfortable = QSize(1180, 720),
                    double fraction = 0.75);

/// Resizes `dialog` to dialogSizeFor() the available area of the screen it
/// (or its parent) is on, and centres it there. The dialog stays resizable.
void sizeDialogToScreen(QWidget* dialog, QSize comfortable = QSize(1180, 720),
                        double fraction = 0.75);

/// The size `dialog` would open at on a screen of `available` size: the
/// rule sizeDialogToScreen() gave it, or its present size capped to
/// `available` for a dialog never passed to sizeDialogToScreen (GUI tests).
QSize dialogSizeOn(const QWidget* dialog, QSize available);

/// Aligns the label columns of stacked form layouts (for example one per
/// QGroupBox, one above the other): every label gets the minimum width of
/// the widest label of all `forms`, so the fields start at the same x.
/// Done again by itself when the language, font or style of the widget that
/// holds the first form changes (the labels' texts change width then).
/// Precondition: the forms are already filled and installed on widgets.
void alignFormLabels(const QList<QFormLayout*>& forms);

}  // namespace headscan::studio
