#include "widgets/wizards/robot_loop_wizard.h"

#include <QLocale>

#include "widgets/translations.h"

#include "widgets/wizards/robot_loop_run_page.h"
#include "widgets/wizards/robot_loop_setup_page.h"

namespace headscan::studio {

WheelGeometry loopWheels(const RobotLoopSettings& s) {
  WheelGeometry g;
  g.track_m = trackForRadius(s.radius_m, s.left_rpm, s.right_rpm);
  return g;
}

double loopPeriodS(const RobotLoopSettings& s) {
  return loopPeriod(loopWheels(s), s.left_rpm, s.right_rpm);
}

RobotLoopWizard::RobotLoopWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("robotLoopWizard"));
  setWindowTitle(tr("Robot loop"));
  // Numbers in the language's own form (a decimal comma in French), in the
  // spin boxes and the texts alike (pages format with locale()).
  setLocale(QLocale(installedLanguage()));
  setup_ = new RobotLoopSetupPage(this);
  run_ = new RobotLoopRunPage(this);
  setPage(SetupPage, setup_);
  setPage(RunPage, run_);
  resize(1100, 760);
}

RobotLoopWizard::~RobotLoopWizard() = default;

void RobotLoopWizard::reject() {
  run_->cleanupPage();
  QWizard::reject();
}

}  // namespace headscan::studio
