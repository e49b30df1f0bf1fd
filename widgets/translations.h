#pragma once
// The studio's languages: English (the source), French, Simplified Chinese.
// The .qm files are built from translations/*.ts by lrelease.

#include <QString>
#include <QStringList>

namespace headscan::studio {

/// Language codes the studio offers: "en", "fr", "zh_CN".
QStringList availableLanguages();
/// The language's own name ("Français", "简体中文").
QString languageName(const QString& code);
/// The language's name in the present language ("French", "法语"), for
/// sentences; languageName() is for the language menu.
QString translatedLanguageName(const QString& code);
/// Replaces the installed studio translation with `code`'s ("en" removes it).
/// Returns false when its .qm file is not found (the UI stays in English).
bool installLanguage(const QString& code);
/// The code currently installed ("en" when none).
QString installedLanguage();

}  // namespace headscan::studio
