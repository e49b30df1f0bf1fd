#include "widgets/log_widget.h"

#include <QFontDatabase>
#include <QTime>

namespace headscan::studio {

void Log::add(Level level, const QString& text) {
  QString tag;
  switch (level) {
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
  const QString line =
      QStringLiteral("%1 %2: %3")
          .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), tag, text);
  lines_ << line;
  emit added(level, line);
}

LogWidget::LogWidget(Log* log, QWidget* parent) : QPlainTextEdit(parent) {
  setReadOnly(true);
  setMaximumBlockCount(5000);
  setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  for (const auto& line : log->lines())
    appendPlainText(line);
  connect(log, &Log::added, this, [this](int level, const QString& line) {
    if (level == Log::Info) {
      appendPlainText(line);
    } else {
      const QString colour =
          level == Log::Error ? QStringLiteral("#c0392b") : QStringLiteral("#b9770e");
      appendHtml(
          QStringLiteral("<span style=\"color:%1\">%2</span>").arg(colour, line.toHtmlEscaped()));
    }
  });
}

}  // namespace headscan::studio
