#pragma once
// The log: engine warnings, task results and errors, time-stamped, shown in
// a dock. `Log` is the sink anyone may write to; `LogWidget` shows it.
// Lines already written follow a language change: the level word ("info",
// "avertissement") always, and the message when it was written as a
// function of the present language (LogText: `[=] { return tr("Saved
// %1").arg(path); }` keeps its source text and arguments, so it is
// translated again). A message given as a plain string stays as written:
// that is what the engine's messages (InputError texts, exceptions' what(),
// warnings from engine/) are, and they are English.

#include <QList>
#include <QObject>
#include <QPlainTextEdit>
#include <QStringList>
#include <QTime>
#include <functional>

namespace headscan::studio {

class Log : public QObject {
  Q_OBJECT
 public:
  enum Level { Info, Warning, Error };
  /// A message written in the present language each time it is called.
  using LogText = std::function<QString()>;
  explicit Log(QObject* parent = nullptr) : QObject(parent) {}
  /// A fixed text (engine messages): shown as written in every language.
  void info(const QString& text) { add(Info, text); }
  void warning(const QString& text) { add(Warning, text); }
  void error(const QString& text) { add(Error, text); }
  void add(Level level, const QString& text);
  /// A translated text: `text` is called now and again on every language change.
  void info(LogText text) { add(Info, std::move(text)); }
  void warning(LogText text) { add(Warning, std::move(text)); }
  void error(LogText text) { add(Error, std::move(text)); }
  void add(Level level, LogText text);
  /// Every line so far, "hh:mm:ss level: text" in the present language
  /// (tests, copy to clipboard).
  QStringList lines() const;
  /// One line as lines() writes it.
  struct Entry {
    Level level;
    QTime time;
    QString text;       // as written
    LogText translate;  // empty for a fixed text
    /// The message in the present language.
    QString message() const { return translate ? translate() : text; }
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
