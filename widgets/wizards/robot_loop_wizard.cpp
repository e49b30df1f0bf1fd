#include "widgets/wizards/robot_loop_wizard.h"

#include "widgets/wizards/robot_loop_run_page.h"
#include "widgets/wizards/robot_loop_setup_page.h"

namespace headscan::studio {

RobotLoopWizard::RobotLoopWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("robotLoopWizard"));
  setWindowTitle(tr("Robot loop"));
  setup_ = new RobotLoopSetupPage(this);
  run_ = new RobotLoopRunPage(this);
  setPage(SetupPage, setup_);
  setPage(RunPage, run_);
  resize(1100, 760);
}

RobotLoopWizard::~RobotLoopWizard() = default;

}  // namespace headscan::studio
