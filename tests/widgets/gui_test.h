#pragma once
// Helpers of the studio's GUI tests (QTest): the main() that sets VTK's
// OpenGL format before QApplication, where screenshots go, and waiting for
// a worker task.

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QScreen>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QWidget>
#include <filesystem>

#include "tests/support/test_support.h"
#include "widgets/task_runner.h"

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
inline QImage saveScreenshot(QWidget* w, const QString& name) {
  QApplication::processEvents();
  QTest::qWait(150);
  QImage image = w->grab().toImage();
  const QString path = screenshotDir() + QLatin1Char('/') + name + QStringLiteral(".png");
  image.save(path);
  return image;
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
