#include "app/cli/console.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

namespace headscan::cli {

namespace {
std::atomic<bool> g_interrupted{false};
void onSigint(int) {
  g_interrupted.store(true);
}
}  // namespace

bool interruptRequested() {
  return g_interrupted.load();
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

Console::Console(bool json, bool quiet)
    : json_(json), quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {
  std::signal(SIGINT, onSigint);
}

Console::~Console() {
  finishProgress();
}

void Console::result(const nlohmann::json& value) {
  finishProgress();
  if (json_) std::cout << value.dump(2) << std::endl;
}

void Console::text(std::string_view line) {
  finishProgress();
  if (!json_) std::cout << line << '\n';
}

void Console::info(std::string_view line) {
  if (quiet_) return;
  std::lock_guard lock(mutex_);
  if (barOpen_) {
    std::cerr << '\n';
    barOpen_ = false;
  }
  std::cerr << line << std::endl;
}

void Console::warn(std::string_view line) {
  std::lock_guard lock(mutex_);
  if (barOpen_) {
    std::cerr << '\n';
    barOpen_ = false;
  }
  std::cerr << "warning: " << line << std::endl;
}

void Console::report(double fraction, std::string_view stage) {
  if (quiet_) return;
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (fraction < 0) fraction = 0;
  if (fraction > 1) fraction = 1;
  const int percent = static_cast<int>(fraction * 100.0);
  const bool newStage = stage != stage_;
  if (newStage) {
    if (barOpen_) std::cerr << '\n';
    barOpen_ = false;
    stage_ = std::string(stage);
    stageStart_ = now;
    lastPercent_ = -1;
  }
  if (!tty_) {
    // Logs and CI: a line when a stage starts and at every 25%, no carriage returns.
    if (newStage || percent / 25 != lastPercent_ / 25)
      std::cerr << stage_ << ": " << percent << "%\n";
    lastPercent_ = percent;
    return;
  }
  if (percent == lastPercent_ && now - lastDraw_ < std::chrono::milliseconds(200)) return;
  lastPercent_ = percent;
  lastDraw_ = now;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const double seconds = std::chrono::duration<double>(now - stageStart_).count();
  char tail[64];
  std::snprintf(tail, sizeof tail, "] %3d%%  %.1f s", percent, seconds);
  std::cerr << '\r' << stage_ << " [" << std::string(filled, '#')
            << std::string(kWidth - filled, '.') << tail << std::flush;
  barOpen_ = true;
}

bool Console::cancelled() const {
  return interruptRequested();
}

void Console::finishProgress() {
  std::lock_guard lock(mutex_);
  if (barOpen_) {
    std::cerr << '\n';
    barOpen_ = false;
  }
}

}  // namespace headscan::cli
