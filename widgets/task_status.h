#pragma once
// A running task as the status bar (or a wizard page) shows it: its title
// and stage, a progress bar and a cancel button. Hidden while idle.

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace headscan::studio {

class TaskRunner;

class TaskStatus : public QWidget {
  Q_OBJECT
 public:
  explicit TaskStatus(TaskRunner* runner, QWidget* parent = nullptr);
  QToolButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return bar_; }
  /// The running task's title (and the engine's stage), in the present language.
  QLabel* label() const { return label_; }

 protected:
  /// The title follows a language change while the task runs; the stage
  /// is the engine's (English) word and stays as reported.
  void changeEvent(QEvent* event) override;

 private:
  void showTitle();
  TaskRunner* runner_;
  QString stage_;
  bool cancelling_ = false;
  QLabel* label_;
  QProgressBar* bar_;
  QToolButton* cancel_;
};

}  // namespace headscan::studio
