#pragma once
// Progress and cancellation for long work. The CLI implements it with a bar
// on stderr, the studio with a progress bar and a cancel button; engine code
// only sees this interface (CCCoreLib's GenericProgressCallback habit).

#include <atomic>
#include <string_view>

namespace headscan {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// `fraction` in [0, 1] for the stage named `stage`. Called from the
  /// worker thread; implementations must be thread-safe and cheap.
  virtual void report(double fraction, std::string_view stage) = 0;
  /// Polled by the worker; true stops the work with `Cancelled`.
  virtual bool cancelled() const { return false; }
};

/// A sink that ignores progress, for callers that do not care.
class NullProgress final : public ProgressSink {
 public:
  void report(double, std::string_view) override {}
};

/// Wraps an optional sink so algorithms can call it unconditionally, and maps
/// a sub-range [begin, end] of the parent's progress onto [0, 1] of a step.
class Progress {
 public:
  explicit Progress(ProgressSink* sink = nullptr, double begin = 0.0, double end = 1.0)
      : sink_(sink), begin_(begin), end_(end) {}

  void report(double fraction, std::string_view stage) const {
    if (sink_) sink_->report(begin_ + (end_ - begin_) * fraction, stage);
  }
  bool cancelled() const { return sink_ && sink_->cancelled(); }
  /// Throws `Cancelled` when the user asked to stop.
  void checkCancelled() const;
  /// The part [a, b] (fractions of this range) as its own Progress.
  Progress sub(double a, double b) const {
    return Progress(sink_, begin_ + (end_ - begin_) * a, begin_ + (end_ - begin_) * b);
  }
  ProgressSink* sink() const { return sink_; }

 private:
  ProgressSink* sink_;
  double begin_;
  double end_;
};

/// A cancel flag that another thread raises (the GUI's cancel button).
class CancelFlag {
 public:
  void raise() { flag_.store(true, std::memory_order_relaxed); }
  bool raised() const { return flag_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
};

}  // namespace headscan
