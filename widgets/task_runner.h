#pragma once
// Long work off the GUI thread. A task runs on Qt's global thread pool
// (QtConcurrent); it reports through a ProgressSink whose reports are
// coalesced and marshalled to the GUI thread as signals, and is stopped by
// the sink's cancel flag (engine code polls it and throws Cancelled). The
// task returns a continuation that runs on the GUI thread and applies the
// result (usually by pushing an undo command), so a cancelled or failed
// task leaves the document exactly as it was.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "engine/core/progress.h"

namespace headscan::studio {

/// The ProgressSink the engine sees; thread-safe, cheap to call often.
class QtProgressSink final : public ProgressSink {
 public:
  /// `post` is called (from the worker) when a new report is waiting and no
  /// earlier one is still queued; it should queue a call of `take` on the GUI thread.
  explicit QtProgressSink(std::function<void()> post) : post_(std::move(post)) {}
  void report(double fraction, std::string_view stage) override;
  bool cancelled() const override { return cancel_.raised(); }
  void cancel() { cancel_.raise(); }
  /// GUI thread: the latest report; re-arms posting.
  void take(double& fraction, QString& stage);

 private:
  std::function<void()> post_;
  CancelFlag cancel_;
  std::mutex mutex_;
  double fraction_ = 0;
  std::string stage_;
  std::atomic<bool> pending_{false};
};

class TaskRunner : public QObject {
  Q_OBJECT
 public:
  /// Runs on a worker; returns what to run on the GUI thread when it succeeded.
  using Work = std::function<std::function<void()>(const Progress&)>;

  explicit TaskRunner(QObject* parent = nullptr);
  /// Cancels a running task and waits for it (its result is dropped).
  ~TaskRunner() override;

  /// A title given as the function that writes it in the present language
  /// (`[] { return tr("Building the bust"); }`), so that what the log and
  /// the status bar say of the task follows a language change.
  using TitleText = std::function<QString()>;

  /// Starts `work` unless a task is running (then returns false).
  bool start(const QString& title, Work work);
  bool start(TitleText title, Work work);

  /// Typed form: `work` computes an R on the worker, `apply` takes it on the GUI thread.
  template <class R>
  bool run(TitleText title, std::function<R(const Progress&)> work, std::function<void(R&)> apply) {
    return start(std::move(title),
                 [work = std::move(work), apply = std::move(apply)](const Progress& p) {
                   auto result = std::make_shared<R>(work(p));
                   return std::function<void()>([apply, result] { apply(*result); });
                 });
  }
  template <class R>
  bool run(const QString& title, std::function<R(const Progress&)> work,
           std::function<void(R&)> apply) {
    return run<R>(TitleText([title] { return title; }), std::move(work), std::move(apply));
  }

  bool busy() const { return sink_ != nullptr; }
  /// The running (or last) task's title in the present language.
  QString title() const { return title_ ? title_() : QString(); }
  /// The running (or last) task's title as a function (valid in the
  /// handlers of started, succeeded, cancelled and failed).
  TitleText titleText() const { return title_; }

 public slots:
  /// Asks the running task to stop; it ends with `cancelled()`.
  void cancel();

 signals:
  void started(const QString& title);
  void progressChanged(double fraction, const QString& stage);
  /// The task's result was applied.
  void succeeded(const QString& title);
  void cancelled(const QString& title);
  void failed(const QString& title, const QString& message);
  /// After any of the three above.
  void finished();

 private:
  void onFinished();

  QFutureWatcher<std::function<void()>> watcher_;
  std::shared_ptr<QtProgressSink> sink_;
  std::shared_ptr<std::string> error_;  // set by the worker on failure
  std::shared_ptr<std::atomic<bool>> was_cancelled_;
  TitleText title_;
};

}  // namespace headscan::studio
