#include "widgets/log_widget.h"

#include <QEvent>
#include <QFontDatabase>
#include <algorithm>

namespace headscan::studio {

QString Log::format(const Entry& e) {
  QString tag;
  switch (e.level) {
    case Info:
      tag = tr("info");
      break;
    case Warning:
      tag = tr("warning");
      break;
    case Error:
      tag = tr("error");
      break;
  }
  //: A log line: time, level, message ("14:02:11 info: Saved bust").
  return tr("%1 %2: %3").arg(e.time.toString(QStringLiteral("HH:mm:ss")), tag, e.message());
}

void Log::add(Level level, const QString& text) {
  entries_.append({level, QTime::currentTime(), text, {}});
  emit added(level, format(entries_.last()));
}

void Log::add(Level level, LogText text) {
  const QString now = text ? text() : QString();
  entries_.append({level, QTime::currentTime(), now, std::move(text)});
  emit added(level, format(entries_.last()));
}

QStringList Log::lines() const {
  QStringList out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_)
    out << format(e);
  return out;
}

LogWidget::LogWidget(Log* log, QWidget* parent) : QPlainTextEdit(parent), log_(log) {
  setReadOnly(true);
  setMaximumBlockCount(5000);
  setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  rebuild();
  connect(log, &Log::added, this, &LogWidget::append);
}

void LogWidget::append(int level, const QString& line) {
  if (level == Log::Info) {
    appendPlainText(line);
  } else {
    const QString colour =
        level == Log::Error ? QStringLiteral("#c0392b") : QStringLiteral("#b9770e");
    appendHtml(
        QStringLiteral("<span style=\"color:%1\">%2</span>").arg(colour, line.toHtmlEscaped()));
  }
}

void LogWidget::rebuild() {
  clear();
  const auto& entries = log_->entries();
  // The widget keeps the last maximumBlockCount() lines anyway.
  const int first = std::max(0, int(entries.size()) - maximumBlockCount());
  for (int i = first; i < entries.size(); ++i)
    append(entries[i].level, Log::format(entries[i]));
}

void LogWidget::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) rebuild();
  QPlainTextEdit::changeEvent(event);
}

}  // namespace headscan::studio
