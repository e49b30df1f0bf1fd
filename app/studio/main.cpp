// headscan-studio: the technician's workstation. main() only sets up what
// must precede QApplication (the OpenGL format VTK needs, high-DPI), picks
// the language and opens the files named on the command line.

#include <QVTKOpenGLNativeWidget.h>
#include <sys/resource.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QIcon>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <cstring>

#include "widgets/document.h"
#include "widgets/main_window.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/translations.h"
#include "widgets/view3d.h"

namespace {
QElapsedTimer& startClock() {
  static QElapsedTimer t;
  return t;
}
bool& timingOn() {
  static bool on = false;
  return on;
}
/// One "timing: <ms> <what>" line on stderr (bench/studio parses them).
void mark(const char* what) {
  if (timingOn()) {
    // Processor time of all threads too: on a loaded machine the wall time
    // mostly measures the other processes.
    // The GUI thread's own share is what the first frames wait for.
    auto ms = [](const rusage& u) {
      return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
             (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
    };
    rusage all{}, gui{};
    getrusage(RUSAGE_SELF, &all);
    getrusage(RUSAGE_THREAD, &gui);
    std::fprintf(stderr, "timing: %8.1f ms wall %8.1f ms cpu %8.1f ms gui-cpu  %s\n",
                 double(startClock().nsecsElapsed()) / 1e6, ms(all), ms(gui), what);
  }
}
}  // namespace

int main(int argc, char** argv) {
  startClock().start();
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--timing") == 0) timingOn() = true;
  // VTK renders into a QOpenGLWidget: the default format must be VTK's
  // before the application exists (design sketch, known traps).
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  mark("QApplication");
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
  QCommandLineOption timing(
      QStringLiteral("timing"),
      QApplication::translate("main", "Print start-up timestamps (ms since main) on stderr."));
  QCommandLineOption quitWhenShown(
      QStringLiteral("quit-when-shown"),
      QApplication::translate("main", "Quit once the opened layers are drawn (benchmarks)."));
  parser.addOption(language);
  parser.addOption(bust);
  parser.addOption(timing);
  parser.addOption(quitWhenShown);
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
  mark("language installed");

  headscan::studio::MainWindow window(std::move(settings));
  mark("main window built");
  // The first frame and the frame that shows every requested layer are what
  // the technician waits for; --quit-when-shown ends there (bench/studio).
  const int wanted =
      (parser.isSet(bust) ? 1 : 0) + static_cast<int>(parser.positionalArguments().size());
  const bool quit = parser.isSet(quitWhenShown);
  bool first = true;
  QObject::connect(window.view(), &headscan::studio::View3D::frameRendered, &app, [&](double ms) {
    if (timingOn()) {
      const std::string what = "frame drawn in " + std::to_string(int(ms)) + " ms";
      mark(what.c_str());
    }
    if (first) {
      first = false;
      mark("first frame drawn");
      if (timingOn()) std::fprintf(stderr, "timing: first frame took %.1f ms\n", ms);
    }
    if (window.document()->count() >= wanted && window.document()->count() > 0) {
      static bool shown = false;
      if (shown) return;
      shown = true;
      mark("layers shown");
      if (quit) QTimer::singleShot(0, &app, &QApplication::quit);
    }
  });
  QObject::connect(window.tasks(), &headscan::studio::TaskRunner::succeeded, &app,
                   [](const QString& title) {
                     if (timingOn()) mark(("task applied: " + title.toStdString()).c_str());
                   });
  // The bust and the files start on a worker before the window's first
  // paint, so that building them overlaps with setting up OpenGL.
  if (parser.isSet(bust)) window.addProceduralBust();
  for (const QString& f : parser.positionalArguments())
    window.openPath(f);
  window.show();
  mark("window shown");
  if (quit && wanted == 0)
    QObject::connect(window.view(), &headscan::studio::View3D::frameRendered, &app,
                     &QApplication::quit, Qt::QueuedConnection);
  const int rc = app.exec();
  mark("event loop left");
  return rc;
}
