#pragma once
// What a verb prints: results on stdout (JSON with --json, text otherwise),
// messages and the progress bar on stderr.

#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/core/progress.h"

namespace headscan::cli {

class Console : public ProgressSink {
 public:
  explicit Console(bool json, bool quiet = false);
  ~Console() override;

  bool json() const { return json_; }
  /// The machine-readable result; printed on stdout with --json.
  void result(const nlohmann::json& value);
  /// A line for people on stdout (skipped with --json, where stdout is JSON only).
  void text(std::string_view line);
  /// A message for people on stderr (always, unless --quiet).
  void info(std::string_view line);
  void warn(std::string_view line);

  /// ProgressSink: a bar on stderr when it is a terminal, one line per stage otherwise.
  void report(double fraction, std::string_view stage) override;
  bool cancelled() const override;
  /// Ends a bar that is on screen.
  void finishProgress();

 private:
  bool json_;
  bool quiet_;
  bool tty_;
  std::mutex mutex_;
  std::string stage_;
  int lastPercent_ = -1;
  bool barOpen_ = false;
  std::chrono::steady_clock::time_point lastDraw_{};
  std::chrono::steady_clock::time_point stageStart_{};
};

/// `v` with `digits` decimals, for the numbers verbs print to people.
std::string fixed(double v, int digits);

/// True once SIGINT arrived; long verbs stop cleanly at the next progress poll.
bool interruptRequested();

}  // namespace headscan::cli
