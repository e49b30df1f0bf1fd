#include "widgets/wizards/robot_loop_setup_page.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>
#include <cmath>

#include "engine/robot/differential_drive.h"
#include "widgets/wizards/robot_loop_wizard.h"

namespace headscan::studio {

RobotLoopSetupPage::RobotLoopSetupPage(RobotLoopWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Robot and loop"));
  setSubTitle(
      tr("The wheels turn at constant, different speeds, so the robot drives a circle round the "
         "subject."));
  auto* layout = new QVBoxLayout(this);
  auto* box = new QGroupBox(tr("Loop"), this);
  auto* form = new QFormLayout(box);
  auto spin = [box](double lo, double hi, double v, int dec, const QString& suffix) {
    auto* s = new QDoubleSpinBox(box);
    s->setRange(lo, hi);
    s->setDecimals(dec);
    s->setValue(v);
    s->setSuffix(suffix);
    return s;
  };
  const auto& s = wizard->settings();
  radius_ = spin(0.3, 3.0, s.radius_m, 2, tr(" m"));
  left_ = spin(1, 60, s.left_rpm, 1, tr(" rpm"));
  left_->setObjectName(QStringLiteral("leftRpm"));
  right_ = spin(1, 60, s.right_rpm, 1, tr(" rpm"));
  right_->setObjectName(QStringLiteral("rightRpm"));
  height_ = spin(0.3, 2.5, s.sensor_height_m, 2, tr(" m"));
  form->addRow(tr("Circle radius:"), radius_);
  form->addRow(tr("Left (inner) wheel:"), left_);
  form->addRow(tr("Right (outer) wheel:"), right_);
  form->addRow(tr("Sensor height:"), height_);
  layout->addWidget(box);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("loopSummary"));
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  layout->addStretch(1);
  for (QDoubleSpinBox* sp : {radius_, left_, right_, height_})
    connect(sp, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &RobotLoopSetupPage::update);
  update();
}

RobotLoopSettings RobotLoopSetupPage::current() const {
  RobotLoopSettings s = wizard_->settings();
  s.radius_m = radius_->value();
  s.left_rpm = left_->value();
  s.right_rpm = right_->value();
  s.sensor_height_m = height_->value();
  return s;
}

void RobotLoopSetupPage::update() {
  ok_ = left_->value() < right_->value();
  if (!ok_) {
    summary_->setText(
        tr("The outer (right) wheel must turn faster than the inner one, or the robot does not "
           "circle."));
  } else {
    const RobotLoopSettings s = current();
    const WheelGeometry g = loopWheels(s);
    const QLocale l = locale();
    summary_->setText(
        tr("Axle track for this radius: %1 mm. One loop takes %2 s (%3 m driven); "
           "the encoders give %4 ticks per wheel turn, %5 mm of floor per tick.")
            .arg(l.toString(g.track_m * 1000, 'f', 1), l.toString(loopPeriodS(s), 'f', 1),
                 l.toString(2 * M_PI * s.radius_m, 'f', 2), l.toString(g.ticks_per_rev),
                 l.toString(g.metresPerTick() * 1000, 'f', 3)));
  }
  emit completeChanged();
}

bool RobotLoopSetupPage::isComplete() const {
  return ok_;
}

bool RobotLoopSetupPage::validatePage() {
  if (ok_) wizard_->settings() = current();
  return ok_;
}

}  // namespace headscan::studio
