// headscan-studio: the technician's workstation. main() only sets up what
// must precede QApplication (the OpenGL format VTK needs, high-DPI), picks
// the language and opens the files named on the command line.

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QSurfaceFormat>

#include "widgets/main_window.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"

int main(int argc, char** argv) {
  // VTK renders into a QOpenGLWidget: the default format must be VTK's
  // before the application exists (design sketch, known traps).
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("headscan"));
  QApplication::setApplicationName(QStringLiteral("studio"));
  QApplication::setApplicationDisplayName(QStringLiteral("headscan studio"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/headscan.svg")));

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QApplication::translate("main", "headscan studio: scan, crop, print, compare."));
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption language(
      QStringLiteral("language"),
      QApplication::translate("main", "User interface language (en, fr, zh_CN)."),
      QStringLiteral("code"));
  QCommandLineOption bust(QStringLiteral("bust"),
                          QApplication::translate("main", "Start with the procedural bust."));
  parser.addOption(language);
  parser.addOption(bust);
  parser.addPositionalArgument(
      QStringLiteral("files"),
      QApplication::translate("main", "Meshes, point clouds or session folders to open."));
  parser.process(app);

  auto settings = std::make_unique<headscan::studio::StudioSettings>();
  QString code = parser.isSet(language) ? parser.value(language) : settings->language();
  if (code.isEmpty())
    code = QLocale::system().name().startsWith(QLatin1String("fr")) ? QStringLiteral("fr")
           : QLocale::system().name() == QLatin1String("zh_CN")     ? QStringLiteral("zh_CN")
                                                                    : QStringLiteral("en");
  headscan::studio::installLanguage(code);

  headscan::studio::MainWindow window(std::move(settings));
  window.show();
  if (parser.isSet(bust)) window.addProceduralBust();
  for (const QString& f : parser.positionalArguments())
    window.openPath(f);
  return app.exec();
}
