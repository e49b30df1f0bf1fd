#pragma once
// The log: engine warnings, task results and errors, time-stamped, shown in
// a dock. `Log` is the sink anyone may write to; `LogWidget` shows it.

#include <QObject>
#include <QPlainTextEdit>
#include <QStringList>

namespace headscan::studio {

class Log : public QObject {
  Q_OBJECT
 public:
  enum Level { Info, Warning, Error };
  explicit Log(QObject* parent = nullptr) : QObject(parent) {}
  void info(const QString& text) { add(Info, text); }
  void warning(const QString& text) { add(Warning, text); }
  void error(const QString& text) { add(Error, text); }
  void add(Level level, const QString& text);
  /// Every line so far, "hh:mm:ss level: text" (tests, copy to clipboard).
  const QStringList& lines() const { return lines_; }

 signals:
  void added(int level, const QString& line);

 private:
  QStringList lines_;
};

class LogWidget : public QPlainTextEdit {
  Q_OBJECT
 public:
  explicit LogWidget(Log* log, QWidget* parent = nullptr);
};

}  // namespace headscan::studio
