#pragma once
// Robot loop, page 1: radius, wheel speeds, sensor height, and what they give.

#include <QWizardPage>

#include "widgets/wizards/robot_loop_wizard.h"

class QDoubleSpinBox;
class QLabel;

namespace headscan::studio {

class RobotLoopSetupPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit RobotLoopSetupPage(RobotLoopWizard* wizard);
  bool isComplete() const override;
  bool validatePage() override;
  QDoubleSpinBox* leftRpm() const { return left_; }
  QDoubleSpinBox* rightRpm() const { return right_; }
  QLabel* summary() const { return summary_; }

 private:
  void update();
  /// The wizard's settings with this page's values.
  RobotLoopSettings current() const;
  RobotLoopWizard* wizard_;
  QDoubleSpinBox* radius_;
  QDoubleSpinBox* left_;
  QDoubleSpinBox* right_;
  QDoubleSpinBox* height_;
  QLabel* summary_;
  bool ok_ = true;
};

}  // namespace headscan::studio
