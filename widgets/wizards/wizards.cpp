#include "widgets/wizards/wizards.h"

#include <QAbstractButton>
#include <QApplication>
#include <QEvent>
#include <QFontMetrics>
#include <QFormLayout>
#include <QLabel>
#include <QPointer>
#include <QScreen>
#include <QTimer>
#include <QVariant>
#include <QWizard>
#include <algorithm>
#include <functional>

#include "widgets/wizards/device_check_wizard.h"
#include "widgets/wizards/hausdorff_wizard.h"
#include "widgets/wizards/head_crop_wizard.h"
#include "widgets/wizards/live_scan_wizard.h"
#include "widgets/wizards/robot_loop_wizard.h"
#include "widgets/wizards/scale_wizard.h"

namespace headscan::studio {

namespace {

/// Calls `redo` (queued: the pages retranslate in their own handlers of the
/// same event, in no set order) when `watched` changes language, font or style.
class RelayoutOnChange : public QObject {
 public:
  RelayoutOnChange(QObject* watched, std::function<void()> redo, bool language_only = false)
      : QObject(watched), redo_(std::move(redo)), language_only_(language_only) {
    watched->installEventFilter(this);
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    const auto t = event->type();
    const bool relevant =
        t == QEvent::LanguageChange ||
        (!language_only_ && (t == QEvent::FontChange || t == QEvent::StyleChange));
    if (relevant && !pending_) {
      pending_ = true;
      QTimer::singleShot(0, this, [this] {
        pending_ = false;
        redo_();
      });
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  std::function<void()> redo_;
  bool language_only_ = false;
  bool pending_ = false;
};

const char* const kButtonsFilter = "headscanWizardButtons";
const char* const kPaddingFilter = "headscanButtonPadding";

/// What padButton() asks of a button's width.
int paddedWidth(const QAbstractButton* b) {
  // "&&" is a literal ampersand; a single '&' marks the mnemonic, not drawn.
  QString text = b->text();
  text.replace(QLatin1String("&&"), QString(QChar(0x1)));
  text.remove(QLatin1Char('&'));
  text.replace(QChar(0x1), QLatin1Char('&'));
  const QFontMetrics fm(b->font());
  const int margin = std::max(kButtonTextMargin, fm.height());
  int width = fm.horizontalAdvance(text) + 2 * margin;
  if (!b->icon().isNull()) width += b->iconSize().width() + fm.horizontalAdvance(QLatin1Char(' '));
  return std::max(width, b->sizeHint().width());
}

/// Keeps padButton()'s width as the button's text, font or language
/// changes. A text set by setText() sends the button no event of its own,
/// but it repaints: a paint that finds the width stale asks for the new one
/// on the next event-loop turn (never inside the paint).
class ButtonPadding : public QObject {
 public:
  explicit ButtonPadding(QAbstractButton* button) : QObject(button), button_(button) {
    setObjectName(QLatin1String(kPaddingFilter));
    button->installEventFilter(this);
  }
  void apply() {
    pending_ = false;
    const int width = paddedWidth(button_);
    if (button_->minimumWidth() != width) button_->setMinimumWidth(width);
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    switch (event->type()) {
      case QEvent::LanguageChange:
      case QEvent::FontChange:
      case QEvent::StyleChange:
      case QEvent::Show:
        schedule();
        break;
      case QEvent::Paint:
        if (!pending_ && button_->minimumWidth() != paddedWidth(button_)) schedule();
        break;
      default:
        break;
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  void schedule() {
    if (pending_) return;
    pending_ = true;
    QTimer::singleShot(0, this, [this] { apply(); });
  }
  QAbstractButton* button_;
  bool pending_ = false;
};
// Where sizeDialogToScreen() leaves its rule, for dialogSizeOn().
const char* const kComfortable = "headscanDialogComfortable";
const char* const kFraction = "headscanDialogFraction";

QList<QLabel*> formLabels(const QList<QPointer<QFormLayout>>& forms) {
  QList<QLabel*> labels;
  for (const auto& form : forms) {
    if (!form) continue;
    for (int row = 0; row < form->rowCount(); ++row) {
      QLayoutItem* item = form->itemAt(row, QFormLayout::LabelRole);
      if (auto* label = item ? qobject_cast<QLabel*>(item->widget()) : nullptr)
        labels.append(label);
    }
  }
  return labels;
}

void alignNow(const QList<QPointer<QFormLayout>>& forms) {
  const QList<QLabel*> labels = formLabels(forms);
  int width = 0;
  for (QLabel* label : labels)
    width = std::max(width, label->sizeHint().width());
  for (QLabel* label : labels)
    label->setMinimumWidth(width);
}

}  // namespace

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
  if (w) {
    translateWizardButtons(w);
    // The wizards' own constructors size them for a 1280x800 screen; the
    // screen they open on decides (issue 7: not stuck at 1280x800 on 1920x1080).
    sizeDialogToScreen(w);
  }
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
  const QString sheet = QStringLiteral("QGroupBox { font-weight: bold; }");
  if (wizard->styleSheet() != sheet) wizard->setStyleSheet(sheet);
  wizard->setOption(QWizard::NoBackButtonOnStartPage, true);
  // QWizard gives its buttons a common width from the English texts; longer
  // translations ("< Précédent") touched the frame. Each button is made at
  // least as wide as its own text plus the style's padding on both sides.
  for (const auto which : {QWizard::BackButton, QWizard::NextButton, QWizard::CommitButton,
                           QWizard::FinishButton, QWizard::CancelButton, QWizard::HelpButton})
    padButton(wizard->button(which));
  if (!wizard->findChild<QObject*>(QLatin1String(kButtonsFilter), Qt::FindDirectChildrenOnly)) {
    QPointer<QWizard> guard(wizard);
    // Language changes only: translateWizardButtons() itself sets the style
    // sheet, whose style change must not start it again.
    auto* filter = new RelayoutOnChange(
        wizard,
        [guard] {
          if (guard) translateWizardButtons(guard);
        },
        true);
    filter->setObjectName(QLatin1String(kButtonsFilter));
  }
}

void padButton(QAbstractButton* button) {
  if (!button) return;
  // ButtonPadding has no meta-object of its own: found by its unique name.
  QObject* found =
      button->findChild<QObject*>(QLatin1String(kPaddingFilter), Qt::FindDirectChildrenOnly);
  auto* padding = found ? static_cast<ButtonPadding*>(found) : new ButtonPadding(button);
  padding->apply();
}

QSize dialogSizeFor(QSize available, QSize minimum, QSize comfortable, double fraction) {
  const auto side = [fraction](int avail, int min, int comf) {
    int s = std::max(int(fraction * avail), std::min(comf, avail));
    s = std::max(s, min);
    return std::min(s, avail);
  };
  return {side(available.width(), minimum.width(), comfortable.width()),
          side(available.height(), minimum.height(), comfortable.height())};
}

void sizeDialogToScreen(QWidget* dialog, QSize comfortable, double fraction) {
  QScreen* screen = dialog->screen();
  if (dialog->parentWidget() && dialog->parentWidget()->window()->isVisible())
    screen = dialog->parentWidget()->window()->screen();
  if (!screen) screen = QApplication::primaryScreen();
  if (!screen) return;
  dialog->setProperty(kComfortable, comfortable);
  dialog->setProperty(kFraction, fraction);
  const QRect area = screen->availableGeometry();
  const QSize size = dialogSizeFor(area.size(), dialog->minimumSizeHint(), comfortable, fraction);
  dialog->resize(size);
  dialog->move(area.center() - QPoint(size.width() / 2, size.height() / 2));
}

QSize dialogSizeOn(const QWidget* dialog, QSize available) {
  const QVariant comfortable = dialog->property(kComfortable);
  if (!comfortable.isValid()) return dialog->size().boundedTo(available);
  return dialogSizeFor(available, dialog->minimumSizeHint(), comfortable.toSize(),
                       dialog->property(kFraction).toDouble());
}

void alignFormLabels(const QList<QFormLayout*>& forms) {
  QList<QPointer<QFormLayout>> guarded;
  for (QFormLayout* f : forms)
    if (f) guarded.append(f);
  if (guarded.isEmpty()) return;
  alignNow(guarded);
  if (QWidget* holder = guarded.first()->parentWidget())
    new RelayoutOnChange(holder, [guarded] { alignNow(guarded); });
}

}  // namespace headscan::studio
