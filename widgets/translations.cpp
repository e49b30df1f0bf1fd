#include "widgets/translations.h"

#include <QCoreApplication>
#include <QDir>
#include <QLocale>
#include <QTranslator>
#include <cstring>
#include <memory>

namespace headscan::studio {

namespace {
bool installTranslation(const QString& code);
/// lupdate (Qt 5.15) does not read C++17 nested namespace definitions, so
/// the .ts files name the studio's classes without "headscan::studio::",
/// while tr() asks with the full class name. This translator drops the
/// prefix before the lookup.
class StudioTranslator final : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* disambiguation = nullptr,
                    int n = -1) const override {
    static const char kPrefix[] = "headscan::studio::";
    if (context && std::strncmp(context, kPrefix, sizeof(kPrefix) - 1) == 0)
      context += sizeof(kPrefix) - 1;
    return QTranslator::translate(context, source, disambiguation, n);
  }
};

std::unique_ptr<QTranslator>& translator() {
  static std::unique_ptr<QTranslator> t;
  return t;
}
QString& current() {
  static QString code = QStringLiteral("en");
  return code;
}

QStringList searchDirs() {
  QStringList dirs;
  const QString env = qEnvironmentVariable("HEADSCAN_TRANSLATIONS_DIR");
  if (!env.isEmpty()) dirs << env;
  const QString app = QCoreApplication::applicationDirPath();
  dirs << app + QStringLiteral("/translations") << app + QStringLiteral("/../translations")
       << app + QStringLiteral("/../share/headscan/translations")
       << QStringLiteral(HEADSCAN_STUDIO_BUILD_TRANSLATIONS_DIR);
  return dirs;
}
}  // namespace

QStringList availableLanguages() {
  return {QStringLiteral("en"), QStringLiteral("fr"), QStringLiteral("zh_CN")};
}

QString languageName(const QString& code) {
  if (code == QLatin1String("fr")) return QStringLiteral("Français");
  if (code == QLatin1String("zh_CN")) return QStringLiteral("简体中文");
  return QStringLiteral("English");
}

QString translatedLanguageName(const QString& code) {
  if (code == QLatin1String("fr")) return QCoreApplication::translate("Languages", "French");
  if (code == QLatin1String("zh_CN"))
    return QCoreApplication::translate("Languages", "Simplified Chinese");
  return QCoreApplication::translate("Languages", "English");
}

namespace {
/// Numbers written with QLocale() follow the language ("111,9 mm" in
/// French); widgets built earlier keep theirs, the studio's texts that are
/// rebuilt on a language change ask QLocale() again.
void setDefaultLocale(const QString& code) {
  if (code == QLatin1String("fr"))
    QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  else if (code == QLatin1String("zh_CN"))
    QLocale::setDefault(
        QLocale(QLocale::Chinese, QLocale::SimplifiedChineseScript, QLocale::China));
  else
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}
}  // namespace

bool installLanguage(const QString& code) {
  const bool ok = installTranslation(code);
  setDefaultLocale(current());
  return ok;
}

namespace {
bool installTranslation(const QString& code) {
  if (translator()) {
    QCoreApplication::removeTranslator(translator().get());
    translator().reset();
  }
  current() = QStringLiteral("en");
  const bool english = code.isEmpty() || code == QLatin1String("en");
  auto t = std::make_unique<StudioTranslator>();
  for (const QString& dir : searchDirs()) {
    // English is the source language; its file holds only the plural forms
    // of the %n strings, so without it the texts are still English.
    if (t->load(QStringLiteral("headscan_") + (english ? QStringLiteral("en") : code), dir)) {
      QCoreApplication::installTranslator(t.get());
      translator() = std::move(t);
      current() = english ? QStringLiteral("en") : code;
      return true;
    }
  }
  return english;
}
}  // namespace

QString installedLanguage() {
  return current();
}

}  // namespace headscan::studio
