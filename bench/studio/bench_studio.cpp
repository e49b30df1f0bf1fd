// bench_studio: the two figures the studio promises (issue 7).
//  1. Start-up: wall time from launching `headscan-studio --bust
//     --quit-when-shown --timing` to its "layers shown" line (the frame that
//     shows the procedural bust), median of --runs launches, with the
//     studio's own stage timestamps of the median run.
//  2. Orbiting a 1M-triangle mesh: frame times (render plus glFinish) at
//     full detail and with the interaction proxy the view draws while the
//     mouse drags, median of --frames frames each.
// Needs a display: xvfb-run -a -s "-screen 0 1920x1080x24" bench_studio.
// Usage: bench_studio [--runs N] [--frames N] [--skip-startup] [--skip-frames]

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "engine/meshing/primitives.h"
#include "widgets/document.h"
#include "widgets/undo_commands.h"
#include "widgets/view3d.h"

using namespace headscan;
using namespace headscan::studio;

namespace {

/// Processes events until `done` or `timeout_ms`; false on timeout.
template <class F>
bool waitFor(F done, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms) return false;
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Launch {
  double wall_ms = -1;   // launch to "layers shown", measured here
  QString timing_lines;  // the studio's own timestamps
};

Launch launchOnce(const QString& config_dir) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  // A settings folder of its own: no saved window state, language or recent files.
  env.insert(QStringLiteral("XDG_CONFIG_HOME"), config_dir);
  env.insert(QStringLiteral("HEADSCAN_TRANSLATIONS_DIR"),
             QStringLiteral(HEADSCAN_STUDIO_TRANSLATIONS_DIR));
  p.setProcessEnvironment(env);
  Launch r;
  QElapsedTimer t;
  t.start();
  p.start(QStringLiteral(HEADSCAN_STUDIO_EXE),
          {QStringLiteral("--bust"), QStringLiteral("--quit-when-shown"),
           QStringLiteral("--timing"), QStringLiteral("--language"), QStringLiteral("en")});
  QString err;
  while (p.state() != QProcess::NotRunning || p.bytesAvailable() > 0) {
    p.waitForReadyRead(20);
    err += QString::fromLocal8Bit(p.readAllStandardError());
    if (r.wall_ms < 0 && err.contains(QStringLiteral("layers shown")))
      r.wall_ms = double(t.nsecsElapsed()) / 1e6;
    if (t.elapsed() > 120000) {
      p.kill();
      break;
    }
    if (p.state() == QProcess::NotRunning) {
      err += QString::fromLocal8Bit(p.readAllStandardError());
      break;
    }
  }
  p.waitForFinished(10000);
  if (r.wall_ms < 0 && err.contains(QStringLiteral("layers shown")))
    r.wall_ms = double(t.nsecsElapsed()) / 1e6;
  for (const QString& line : err.split(QLatin1Char('\n')))
    if (line.startsWith(QStringLiteral("timing:"))) r.timing_lines += line + QLatin1Char('\n');
  return r;
}

void benchStartup(int runs) {
  std::printf("== start-up: headscan-studio --bust until the bust is drawn (%d launches)\n", runs);
  std::vector<Launch> launches;
  for (int i = 0; i < runs; ++i) {
    QTemporaryDir config;
    launches.push_back(launchOnce(config.path()));
    std::printf("  launch %d: %.0f ms\n", i + 1, launches.back().wall_ms);
    std::fflush(stdout);
  }
  std::vector<double> ms;
  for (const Launch& l : launches)
    ms.push_back(l.wall_ms);
  const double m = median(ms);
  std::printf("start-up to bust shown: median %.0f ms, min %.0f ms, max %.0f ms\n", m,
              *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()));
  // The stage timestamps of the launch closest to the median.
  const auto closest = std::min_element(launches.begin(), launches.end(), [m](auto& a, auto& b) {
    return std::abs(a.wall_ms - m) < std::abs(b.wall_ms - m);
  });
  std::printf("stages of the median launch (ms since main()):\n%s",
              qPrintable(closest->timing_lines));
}

std::shared_ptr<TriangleMesh> millionTriangles() {
  // The same wavy sheet as the GUI test: (n-1)^2 * 2 = 1,002,528 triangles.
  return std::make_shared<TriangleMesh>(heightFieldGrid(709, 0.001, {0, 0}, [](double x, double y) {
    return 0.02 * std::sin(x * 50) * std::cos(y * 50);
  }));
}

void benchFrames(int frames) {
  std::printf("== orbiting a 1M-triangle mesh in a 1280x800 view (%d frames each)\n", frames);
  Document doc;
  View3D view;
  view.resize(1280, 800);
  view.setDocument(&doc);
  view.show();
  waitFor([&] { return view.isVisible(); }, 10000);
  QElapsedTimer settle;
  settle.start();
  waitFor([&] { return settle.elapsed() > 500; }, 1000);  // the first paint
  Layer layer;
  layer.name = QStringLiteral("million");
  layer.mesh = millionTriangles();
  QElapsedTimer t;
  t.start();
  doc.undoStack()->push(new AddLayerCommand(&doc, layer));
  view.waitForFrame();
  const double add_ms = double(t.nsecsElapsed()) / 1e6;
  const int id = doc.at(0).id;
  waitFor([&] { return view.hasProxy(id); }, 60000);
  const double proxy_ms = double(t.nsecsElapsed()) / 1e6;
  std::printf("layer added and first frame drawn: %.0f ms; proxy ready after %.0f ms\n", add_ms,
              proxy_ms);

  auto measure = [&](bool interacting) {
    view.setInteracting(interacting);
    view.orbit(1.0);  // warm-up: buffers uploaded, shaders built
    view.waitForFrame();
    const std::size_t drawn = view.drawnTriangles();
    std::vector<double> ms;
    for (int k = 0; k < frames; ++k) {
      QElapsedTimer f;
      f.start();
      view.orbit(360.0 / frames, k % 2 ? 2.0 : -2.0);
      view.waitForFrame();
      ms.push_back(double(f.nsecsElapsed()) / 1e6);
      QApplication::processEvents();
    }
    const double m = median(ms);
    std::printf(
        "%-26s %9zu triangles drawn: median %7.1f ms per frame (%.1f frames/s), max %.1f ms\n",
        interacting ? "while dragging (proxy):" : "at rest (full mesh):", drawn, m, 1000.0 / m,
        *std::max_element(ms.begin(), ms.end()));
    std::fflush(stdout);
  };
  measure(false);
  measure(true);
  view.setInteracting(false);
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  int runs = 5, frames = 20;
  bool startup = true, orbit = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--frames" && i + 1 < argc)
      frames = std::max(2, std::atoi(argv[++i]));
    else if (a == "--skip-startup")
      startup = false;
    else if (a == "--skip-frames")
      orbit = false;
    else {
      std::fprintf(stderr,
                   "usage: bench_studio [--runs N] [--frames N] [--skip-startup] "
                   "[--skip-frames]\n");
      return 2;
    }
  }
  if (startup) benchStartup(runs);
  if (orbit) benchFrames(frames);
  return 0;
}
