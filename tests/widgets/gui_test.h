#pragma once
// Helpers of the studio's GUI tests (QTest): the main() that sets VTK's
// OpenGL format before QApplication, where screenshots go, and waiting for
// a worker task.

#include <QVTKOpenGLNativeWidget.h>
#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QMainWindow>
#include <QScreen>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QWidget>
#include <QWizard>
#include <filesystem>
#include <functional>
#include <memory>

#include "tests/support/test_support.h"
#include "widgets/task_runner.h"
#include "widgets/translations.h"
#include "widgets/wizards/wizards.h"

namespace headscan::test {

/// <build>/screenshots (the build directory is scratchDir's grandparent).
inline QString screenshotDir() {
  const auto build = scratchDir("screenshot-probe").parent_path().parent_path();
  const QString dir = QString::fromStdString((build / "screenshots").string());
  QDir().mkpath(dir);
  return dir;
}

/// Saves what `w` shows (OpenGL views included: the window is read back
/// from the X server, where Mesa drew them) as screenshots/<name>.png.
inline QImage saveScreenshotAs(QWidget* w, const QString& name) {
  QApplication::processEvents();
  QTest::qWait(150);
  QImage image = w->grab().toImage();
  const QString path = screenshotDir() + QLatin1Char('/') + name + QStringLiteral(".png");
  image.save(path);
  return image;
}

/// The screen sizes every screenshot is taken at (issue 7: readable at both).
inline const QList<QSize>& screenshotSizes() {
  static const QList<QSize> sizes{QSize(1920, 1080), QSize(1280, 800)};
  return sizes;
}

/// Saves `w` at each of screenshotSizes() as screenshots/<name>-<WxH>-<lang>.png
/// (lang: the installed language); a window is shown at the full size, a
/// dialog at the size it opens at on that screen (studio::dialogSizeOn:
/// the studio's rule, not the size the test gave it). Returns the last
/// image; `w` gets its size back.
inline QImage saveScreenshot(QWidget* w, const QString& name) {
  const QSize before = w->size();
  const bool window = qobject_cast<QMainWindow*>(w) != nullptr;
  QImage image;
  for (const QSize& screen : screenshotSizes()) {
    // The screen less a title bar and a task bar is what a dialog may use.
    const QSize size = window ? screen : headscan::studio::dialogSizeOn(w, screen - QSize(0, 40));
    w->resize(size);
    image = saveScreenshotAs(w, QStringLiteral("%1-%2x%3-%4")
                                    .arg(name)
                                    .arg(screen.width())
                                    .arg(screen.height())
                                    .arg(headscan::studio::installedLanguage()));
  }
  w->resize(before);
  return image;
}

/// For each of French and Chinese: `make` builds the wizard in that language,
/// its first `pages` pages are saved (pressing Next between them, where the
/// page lets it), and it is closed; English is installed again at the end.
inline void saveWizardInLanguages(const std::function<QWizard*()>& make, const QString& name,
                                  int pages = 1) {
  for (const QString& code : {QStringLiteral("fr"), QStringLiteral("zh_CN")}) {
    QVERIFY(headscan::studio::installLanguage(code));
    std::unique_ptr<QWizard> w(make());
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    for (int p = 1; p <= pages; ++p) {
      saveScreenshot(w.get(), QStringLiteral("%1-%2").arg(name).arg(p));
      if (p == pages || !w->button(QWizard::NextButton)->isEnabled()) break;
      w->next();
    }
    w->reject();
  }
  headscan::studio::installLanguage(QStringLiteral("en"));
}
/// Waits (processing events) until `runner` is idle; false on timeout.
inline bool waitIdle(const headscan::studio::TaskRunner* runner, int timeout_ms = 120000) {
  return QTest::qWaitFor([runner] { return !runner->busy(); }, timeout_ms);
}

}  // namespace headscan::test

/// main() for a QTest class: VTK's surface format first (design sketch, known traps).
#define HEADSCAN_GUI_TEST_MAIN(TestClass)                                      \
  int main(int argc, char** argv) {                                            \
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()); \
    QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);                   \
    QApplication app(argc, argv);                                              \
    TestClass test;                                                            \
    return QTest::qExec(&test, argc, argv);                                    \
  }
