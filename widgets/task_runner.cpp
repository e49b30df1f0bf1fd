#include "widgets/task_runner.h"

#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include "engine/core/error.h"

namespace headscan::studio {

void QtProgressSink::report(double fraction, std::string_view stage) {
  {
    std::lock_guard lock(mutex_);
    fraction_ = fraction;
    if (stage != stage_) stage_.assign(stage);
  }
  // Only one queued report at a time: a worker reporting per voxel slab must
  // not flood the GUI's event queue.
  if (!pending_.exchange(true)) post_();
}

void QtProgressSink::take(double& fraction, QString& stage) {
  pending_.store(false);
  std::lock_guard lock(mutex_);
  fraction = fraction_;
  stage = QString::fromStdString(stage_);
}

TaskRunner::TaskRunner(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<std::function<void()>>::finished, this,
          &TaskRunner::onFinished);
}

TaskRunner::~TaskRunner() {
  if (sink_) {
    sink_->cancel();
    watcher_.waitForFinished();
  }
}

bool TaskRunner::start(const QString& title, Work work) {
  return start(TitleText([title] { return title; }), std::move(work));
}

bool TaskRunner::start(TitleText title, Work work) {
  if (busy()) return false;
  title_ = title ? std::move(title) : TitleText([] { return QString(); });
  QPointer<TaskRunner> self(this);
  // The post function needs the sink itself; it reaches it through a weak
  // holder so that the sink does not own itself.
  auto holder = std::make_shared<std::weak_ptr<QtProgressSink>>();
  auto sink = std::make_shared<QtProgressSink>([self, holder] {
    QMetaObject::invokeMethod(
        self.data(),
        [self, holder] {
          auto s = holder->lock();
          if (!self || !s || s != self->sink_) return;
          double f = 0;
          QString stage;
          s->take(f, stage);
          emit self->progressChanged(f, stage);
        },
        Qt::QueuedConnection);
  });
  *holder = sink;
  sink_ = sink;
  error_ = std::make_shared<std::string>();
  was_cancelled_ = std::make_shared<std::atomic<bool>>(false);
  auto error = error_;
  auto cancelledFlag = was_cancelled_;
  watcher_.setFuture(QtConcurrent::run([work = std::move(work), sink, error, cancelledFlag]() {
    try {
      return work(Progress(sink.get()));
    } catch (const Cancelled&) {
      cancelledFlag->store(true);
    } catch (const std::exception& e) {
      *error = e.what();
      if (error->empty()) *error = "unknown error";
    } catch (...) {
      *error = "unknown error";
    }
    return std::function<void()>();
  }));
  emit started(this->title());
  emit progressChanged(0.0, QString());
  return true;
}

void TaskRunner::cancel() {
  if (sink_) sink_->cancel();
}

void TaskRunner::onFinished() {
  auto apply = watcher_.result();
  const bool userCancelled = sink_ && sink_->cancelled();
  sink_.reset();
  const QString title = this->title();
  if (was_cancelled_->load() || (userCancelled && !apply)) {
    emit cancelled(title);
  } else if (!error_->empty()) {
    emit failed(title, QString::fromStdString(*error_));
  } else if (userCancelled) {
    // The work finished before it saw the flag; the user still asked for the
    // document to stay as it was.
    emit cancelled(title);
  } else {
    try {
      if (apply) apply();
      emit succeeded(title);
    } catch (const std::exception& e) {
      emit failed(title, QString::fromUtf8(e.what()));
    }
  }
  emit finished();
}

}  // namespace headscan::studio
