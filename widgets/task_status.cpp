#include "widgets/task_status.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QStyle>
#include <QToolButton>
#include <cmath>

#include "widgets/task_runner.h"

namespace headscan::studio {

TaskStatus::TaskStatus(TaskRunner* runner, QWidget* parent) : QWidget(parent), runner_(runner) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  label_ = new QLabel(this);
  bar_ = new QProgressBar(this);
  bar_->setRange(0, 1000);
  bar_->setTextVisible(true);
  bar_->setMinimumWidth(160);
  cancel_ = new QToolButton(this);
  cancel_->setObjectName(QStringLiteral("cancelTask"));
  cancel_->setIcon(style()->standardIcon(QStyle::SP_DialogCancelButton));
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Cancel the running task (Esc)"));
  cancel_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  hide();
  connect(cancel_, &QToolButton::clicked, runner, &TaskRunner::cancel);
  connect(runner, &TaskRunner::started, this, [this](const QString&) {
    stage_.clear();
    cancelling_ = false;
    showTitle();
    bar_->setValue(0);
    cancel_->setEnabled(true);
    show();
  });
  connect(runner, &TaskRunner::progressChanged, this, [this](double f, const QString& stage) {
    bar_->setValue(static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * 1000)));
    stage_ = stage;
    showTitle();
  });
  connect(cancel_, &QToolButton::clicked, this, [this] {
    cancel_->setEnabled(false);
    cancelling_ = true;
    showTitle();
  });
  connect(runner, &TaskRunner::finished, this, &QWidget::hide);
}

void TaskStatus::showTitle() {
  if (cancelling_)
    label_->setText(tr("Cancelling…"));
  else
    label_->setText(stage_.isEmpty() ? runner_->title()
                                     : tr("%1: %2").arg(runner_->title(), stage_));
}

void TaskStatus::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    cancel_->setText(tr("Cancel"));
    cancel_->setToolTip(tr("Cancel the running task (Esc)"));
    if (runner_->busy()) showTitle();
  }
  QWidget::changeEvent(event);
}

}  // namespace headscan::studio
