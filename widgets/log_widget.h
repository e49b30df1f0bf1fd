#pragma once
// The log: engine warnings, task results and errors, time-stamped, shown in
// a dock. `Log` is the sink anyone may write to; `LogWidget` shows it.
// The level word ("info", "avertissement") follows the language, lines
// already written included; a message keeps the language it was written in
// (the studio's own messages are translated when written; the engine's
// messages, InputError texts for example, are English).

#include <QList>
#include <QObject>
#include <QPlainTextEdit>
#include <QStringList>
#include <QTime>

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
  /// Every line so far, "hh:mm:ss level: text" in the present language
  /// (tests, copy to clipboard).
  QStringList lines() const;
  /// One line as lines() writes it.
  struct Entry {
    Level level;
    QTime time;
    QString text;
  };
  const QList<Entry>& entries() const { return entries_; }
  static QString format(const Entry& e);

 signals:
  void added(int level, const QString& line);

 private:
  QList<Entry> entries_;
};

class LogWidget : public QPlainTextEdit {
  Q_OBJECT
 public:
  explicit LogWidget(Log* log, QWidget* parent = nullptr);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void append(int level, const QString& line);
  void rebuild();
  Log* log_;
};

}  // namespace headscan::studio
