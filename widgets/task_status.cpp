#include "widgets/task_status.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QStyle>
#include <QToolButton>
#include <cmath>

#include "widgets/task_runner.h"

namespace headscan::studio {

TaskStatus::TaskStatus(TaskRunner* runner, QWidget* parent) : QWidget(parent) {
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
  connect(runner, &TaskRunner::started, this, [this](const QString& title) {
    label_->setText(title);
    bar_->setValue(0);
    cancel_->setEnabled(true);
    show();
  });
  connect(runner, &TaskRunner::progressChanged, this,
          [this, runner](double f, const QString& stage) {
            bar_->setValue(static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * 1000)));
            label_->setText(stage.isEmpty() ? runner->title()
                                            : tr("%1: %2").arg(runner->title(), stage));
          });
  connect(cancel_, &QToolButton::clicked, this, [this] {
    cancel_->setEnabled(false);
    label_->setText(tr("Cancelling…"));
  });
  connect(runner, &TaskRunner::finished, this, &QWidget::hide);
}

}  // namespace headscan::studio
