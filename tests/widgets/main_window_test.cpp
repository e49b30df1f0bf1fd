// The main window end to end: opening real scans, layers and their undo,
// saving and reopening, measuring, standard views, cancelling a long task,
// settings (printer keys never shown), recent files, drag and drop, the
// language menu; screenshots at 1920x1080 and 1280x800 in English and French.

#include <QAction>
#include <QDialog>
#include <QDragEnterEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFontDatabase>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMimeData>
#include <QScrollBar>
#include <QSet>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUrl>
#include <cmath>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/meshing/primitives.h"
#include "tests/widgets/gui_test.h"
#include "widgets/document.h"
#include "widgets/layer_panel.h"
#include "widgets/log_widget.h"
#include "widgets/main_window.h"
#include "widgets/properties_panel.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
#include "widgets/view3d.h"

using namespace headscan;
using namespace headscan::studio;

namespace {
QString dataFile(const char* rel) {
  return QString::fromStdString((test::dataDir() / rel).string());
}

/// Fraction of pixels that differ between two images of the same size.
double imageDifference(const QImage& a, const QImage& b) {
  if (a.size() != b.size() || a.isNull()) return 1.0;
  std::size_t diff = 0;
  for (int y = 0; y < a.height(); y += 2)
    for (int x = 0; x < a.width(); x += 2)
      if (a.pixel(x, y) != b.pixel(x, y)) ++diff;
  return double(diff) / (double(a.width() / 2) * (a.height() / 2));
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> w_;
  QString scratch_;

  Document* doc() { return w_->document(); }

 private slots:
  void initTestCase() {
    scratch_ = QString::fromStdString(test::scratchDir("studio-main-window").string());
    installLanguage(QStringLiteral("en"));
    QElapsedTimer timer;
    timer.start();
    w_ = std::make_unique<MainWindow>(
        std::make_unique<StudioSettings>(scratch_ + QStringLiteral("/settings.ini")));
    w_->resize(1920, 1080);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    qInfo("studio window shown in %lld ms", static_cast<long long>(timer.elapsed()));
  }

  void cleanupTestCase() { w_.reset(); }

  void englishHasPluralForms() {
    // English is the source language, but "%n frame(s)" needs its plural
    // forms from headscan_en.ts (the studio's own translator strips the
    // namespace from the context, as for every language).
    QVERIFY(installLanguage(QStringLiteral("en")));
    const char* context = "headscan::studio::LiveScanRunPage";
    const char* source =
        "Done: %n frame(s) fused, mesh of %1 triangles. Finish adds it to the document.";
    const QString one = QCoreApplication::translate(context, source, nullptr, 1);
    const QString many = QCoreApplication::translate(context, source, nullptr, 36);
    QVERIFY2(one.startsWith(QStringLiteral("Done: 1 frame fused")), qPrintable(one));
    QVERIFY2(many.startsWith(QStringLiteral("Done: 36 frames fused")), qPrintable(many));
  }

  void opensARealScanAsALayer() {
    const QString file = dataFile("heads/max-planck.obj");
    QVERIFY(w_->openPath(file));
    QVERIFY(w_->tasks()->busy());
    QVERIFY(test::waitIdle(w_->tasks()));
    QCOMPARE(doc()->count(), 1);
    const Layer& l = doc()->at(0);
    QVERIFY(l.mesh);
    QCOMPARE(l.mesh->faces.size(), std::size_t(19996));
    QCOMPARE(l.kind, LayerKind::Mesh);
    QCOMPARE(doc()->currentLayer(), l.id);
    QCOMPARE(w_->layerPanel()->tree()->topLevelItemCount(), 1);
    QCOMPARE(w_->layerPanel()->tree()->topLevelItem(0)->text(0), QStringLiteral("max-planck"));
    QSignalSpy stats(w_->propertiesPanel(), &PropertiesPanel::statsReady);
    QVERIFY(stats.wait(20000) ||
            !w_->propertiesPanel()->value(QStringLiteral("components")).isEmpty());
    QCOMPARE(w_->propertiesPanel()->value(QStringLiteral("faces")), QLocale().toString(19996));
    QVERIFY(!w_->propertiesPanel()->value(QStringLiteral("watertight")).isEmpty());
    QCOMPARE(w_->settings()->recentFiles().value(0), QDir::cleanPath(file));
    QCOMPARE(w_->view()->actorCount(), 1);
  }

  void badFileIsReportedNotCrashed() {
    const QString bad = scratch_ + QStringLiteral("/broken.ply");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float "
        "x\nend_header\n\x01\x02");
    f.close();
    QSignalSpy failed(w_->tasks(), &TaskRunner::failed);
    QVERIFY(w_->openPath(bad));
    QVERIFY(test::waitIdle(w_->tasks()));
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.at(0).at(1).toString().contains(QStringLiteral("broken.ply")),
             qPrintable(failed.at(0).at(1).toString()));
    QCOMPARE(doc()->count(), 1);
    QVERIFY(!w_->openPath(scratch_ + QStringLiteral("/notes.txt")));  // not a mesh format
  }

  void visibilityColourRenameAndDeleteUndo() {
    const int id = doc()->at(0).id;
    QUndoStack* undo = doc()->undoStack();
    // Visibility through the layer panel's check box, as a user clicks it.
    QTreeWidgetItem* item = w_->layerPanel()->tree()->topLevelItem(0);
    item->setCheckState(0, Qt::Unchecked);
    QVERIFY(!doc()->find(id)->visible);
    undo->undo();
    QVERIFY(doc()->find(id)->visible);
    QCOMPARE(w_->layerPanel()->tree()->topLevelItem(0)->checkState(0), Qt::Checked);
    undo->redo();
    QVERIFY(!doc()->find(id)->visible);
    undo->undo();

    const QColor before = doc()->find(id)->colour;
    undo->push(new SetColourCommand(doc(), id, QColor(200, 40, 40)));
    undo->push(
        new SetColourCommand(doc(), id, QColor(40, 200, 40)));  // merges with the previous pick
    QCOMPARE(doc()->find(id)->colour, QColor(40, 200, 40));
    undo->undo();
    QCOMPARE(doc()->find(id)->colour, before);

    w_->layerPanel()->tree()->topLevelItem(0)->setText(0, QStringLiteral("Planck"));
    QCOMPARE(doc()->find(id)->name, QStringLiteral("Planck"));
    undo->undo();
    QCOMPARE(doc()->find(id)->name, QStringLiteral("max-planck"));

    const auto mesh = doc()->find(id)->mesh;
    doc()->setCurrentLayer(id);
    w_->action(QStringLiteral("deleteLayer"))->trigger();
    QCOMPARE(doc()->count(), 0);
    QCOMPARE(w_->view()->actorCount(), 0);
    undo->undo();
    QCOMPARE(doc()->count(), 1);
    QCOMPARE(doc()->at(0).id, id);
    QCOMPARE(doc()->at(0).mesh, mesh);
    QCOMPARE(w_->view()->actorCount(), 1);
  }

  void savesAndReopensEveryWrittenFormat() {
    doc()->setCurrentLayer(doc()->at(0).id);
    const std::size_t faces = doc()->at(0).mesh->faces.size();
    for (const char* ext : {"ply", "stl", "obj", "off"}) {
      const QString path = scratch_ + QStringLiteral("/saved.") + QString::fromLatin1(ext);
      QVERIFY(w_->saveCurrentLayer(path));
      const TriangleMesh back = readMesh(path.toStdString());
      QCOMPARE(back.faces.size(), faces);
    }
    // A layer saved under an unknown extension is refused with the file named.
    QVERIFY(!w_->saveCurrentLayer(scratch_ + QStringLiteral("/saved.xyz")));
    QVERIFY(w_->log()->lines().last().contains(QStringLiteral("saved.xyz")));
  }

  void dropOpensFiles() {
    const int before = doc()->count();
    auto* mime = new QMimeData;
    mime->setUrls({QUrl::fromLocalFile(scratch_ + QStringLiteral("/saved.stl"))});
    QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(100, 100), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w_.get(), &drop);
    QVERIFY(test::waitIdle(w_->tasks()));
    QCOMPARE(doc()->count(), before + 1);
    QCOMPARE(doc()->at(doc()->count() - 1).name, QStringLiteral("saved"));
    delete mime;
    // Back to one layer for the views below.
    doc()->undoStack()->undo();
    QCOMPARE(doc()->count(), before);
  }

  void measuresBetweenPickedPoints() {
    View3D* v = w_->view();
    v->resetCamera();
    v->render();
    QTest::qWait(100);
    // A click in the middle of the view lands on the bust.
    const auto hit = v->pick(v->width() / 2, v->height() / 2);
    QVERIFY(hit.has_value());
    const AxisBox box = doc()->at(0).mesh->bounds();
    QVERIFY(((hit->array() >= box.min.array() - 1e-3) && (hit->array() <= box.max.array() + 1e-3))
                .all());
    w_->action(QStringLiteral("measure"))->trigger();
    QVERIFY(v->measuring());
    v->addMeasurePoint(Vec3d(0, 0, 0));
    QVERIFY(!v->measuredDistance());
    v->addMeasurePoint(Vec3d(0.3, 0.4, 0));
    QVERIFY(v->measuredDistance());
    QCOMPARE(*v->measuredDistance(), 0.5);
    w_->action(QStringLiteral("measure"))->trigger();
    QVERIFY(!v->measuring());
    QVERIFY(!v->measuredDistance());
  }

  // Two clicks on a known surface by screen position: the points are picked
  // on the mesh (a cell picker), not on the focal plane, and the label shows
  // millimetres for a metre layer. Two squares 5 cm apart in depth: a picker
  // of world points on the focal plane would miss the depth and be 10% short.
  void measuresTrueDistanceBetweenClickedSurfacePoints() {
    View3D* v = w_->view();
    const int before = doc()->count();
    for (int id : doc()->ids())
      doc()->setVisible(id, false);
    auto steps = std::make_shared<TriangleMesh>();
    auto square = [&](double x0, double y) {
      const int base = int(steps->vertices.size());
      for (double dz : {0.0, 0.1})
        for (double dx : {0.0, 0.1})
          steps->vertices.push_back(Vec3f(float(x0 + dx), float(y), float(dz)));
      // Wound to face +y (towards the front view's camera).
      steps->faces.push_back(Vec3i(base, base + 2, base + 1));
      steps->faces.push_back(Vec3i(base + 1, base + 2, base + 3));
    };
    square(-0.1, 0.0);
    square(0.0, 0.05);
    steps->computeVertexNormals();
    Layer layer;
    layer.name = QStringLiteral("steps");
    layer.mesh = steps;
    doc()->undoStack()->push(new AddLayerCommand(doc(), layer));
    v->setStandardView(StandardView::Front);
    v->frameBox(steps->bounds());
    v->render();
    QTest::qWait(200);

    const Vec3d a(-0.05, 0.0, 0.05), b(0.05, 0.05, 0.05);
    const double truth = (a - b).norm();  // 0.1118 m
    auto screenOf = [v](const Vec3d& p) {
      AxisBox box;
      box.extend(p);
      return v->projectedBox(box).center().toPoint();
    };
    w_->action(QStringLiteral("measure"))->trigger();
    auto* gl = v->findChild<QVTKOpenGLNativeWidget*>();
    QVERIFY(gl);
    QTest::mouseClick(gl, Qt::LeftButton, Qt::NoModifier, screenOf(a));
    QTest::mouseClick(gl, Qt::LeftButton, Qt::NoModifier, screenOf(b));
    QVERIFY(v->measuredDistance());
    QVERIFY2(std::abs(*v->measuredDistance() - truth) < 0.01 * truth,
             qPrintable(QString::number(*v->measuredDistance())));
    auto* label = v->findChild<QLabel*>(QStringLiteral("measureLabel"));
    QVERIFY(label);
    QCOMPARE(label->text(), View3D::tr("Distance: %1 mm")
                                .arg(QLocale().toString(*v->measuredDistance() * 1000.0, 'f', 1)));
    QVERIFY(label->text().contains(QStringLiteral("111.")));
    // The status bar shows the same reading, both points are on the layer.
    QLabel* status = w_->measureStatus();
    QVERIFY(status->isVisible());
    QCOMPARE(status->text(), label->text());
    const int steps_id = doc()->at(doc()->count() - 1).id;
    QCOMPARE(v->measuredLayers(), (std::vector<int>{steps_id, steps_id}));
    // One unit for the three sides, nothing lost at the end.
    QCOMPARE(w_->propertiesPanel()->value(QStringLiteral("size")),
             QStringLiteral("200.0 × 50.0 × 100.0 mm"));

    // The segment is drawn over the surfaces: at three quarters of the way
    // from a to b it runs behind the nearer square, and its pixels there are
    // still the measurement's yellow (255, 210, 40), as at both ends.
    const QImage frame = v->grabImage();
    auto yellowNear = [&](const Vec3d& p) {
      const QPoint c = screenOf(p) * v->devicePixelRatioF();
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
          const QPoint q = c + QPoint(dx, dy);
          if (!frame.rect().contains(q)) continue;
          const QColor px = frame.pixelColor(q);
          if (px.red() > 200 && px.green() > 160 && px.blue() < 110) return true;
        }
      return false;
    };
    QVERIFY(yellowNear(a));
    QVERIFY(yellowNear(b));
    QVERIFY2(yellowNear(a + 0.75 * (b - a)), "the measured segment is hidden by the mesh");

    test::saveScreenshot(w_.get(), QStringLiteral("main-window-measure"));

    // French: the status bar's reading with a decimal comma and French words.
    w_->setLanguage(QStringLiteral("fr"));
    QApplication::processEvents();
    QVERIFY2(status->text().startsWith(QStringLiteral("Distance : 111,")),
             qPrintable(status->text()));
    QCOMPARE(status->text(), label->text());
    QCOMPARE(w_->propertiesPanel()->value(QStringLiteral("size")),
             QStringLiteral("200,0 × 50,0 × 100,0 mm"));
    test::saveScreenshot(w_.get(), QStringLiteral("main-window-measure"));
    w_->setLanguage(QStringLiteral("zh_CN"));
    QApplication::processEvents();
    QCOMPARE(status->text(), label->text());
    test::saveScreenshot(w_.get(), QStringLiteral("main-window-measure"));
    w_->setLanguage(QStringLiteral("en"));
    QApplication::processEvents();
    QCOMPARE(status->text(), label->text());
    QVERIFY(status->text().startsWith(QStringLiteral("Distance: 111.")));

    // Undoing the layer's addition takes its measurement (and the status
    // bar's reading) with it.
    doc()->undoStack()->undo();
    QCOMPARE(doc()->count(), before);
    QVERIFY(!v->measuredDistance());
    QVERIFY(!status->isVisible());
    QVERIFY(status->text().isEmpty());
    // So does deleting it.
    doc()->undoStack()->redo();
    QCOMPARE(doc()->count(), before + 1);
    v->addMeasurePoint(a, steps_id);
    v->addMeasurePoint(b, steps_id);
    QVERIFY(status->isVisible());
    doc()->undoStack()->push(new RemoveLayerCommand(doc(), steps_id));
    QVERIFY(!v->measuredDistance());
    QVERIFY(!status->isVisible());
    // A point on no layer (or on a layer that stays) keeps its measurement.
    v->addMeasurePoint(a);
    v->addMeasurePoint(b);
    doc()->undoStack()->undo();  // the removal: the layer comes back
    QVERIFY(v->measuredDistance());
    w_->action(QStringLiteral("measure"))->trigger();
    QVERIFY(!status->isVisible());
    doc()->undoStack()->undo();  // the addition
    QCOMPARE(doc()->count(), before);
    for (int id : doc()->ids())
      doc()->setVisible(id, true);
    v->resetCamera();
  }

  void standardViewsShowDifferentSides() {
    View3D* v = w_->view();
    v->setStandardView(StandardView::Front);
    const QImage front = v->grabImage();
    v->setStandardView(StandardView::Left);
    const QImage left = v->grabImage();
    v->setStandardView(StandardView::Top);
    const QImage top = v->grabImage();
    // The mesh is drawn: hiding its layer changes the picture.
    const int id = doc()->at(0).id;
    doc()->undoStack()->push(new SetVisibilityCommand(doc(), id, false));
    v->setStandardView(StandardView::Front);
    const QImage hidden = v->grabImage();
    doc()->undoStack()->undo();
    v->setStandardView(StandardView::Front);
    QVERIFY(imageDifference(front, hidden) > 0.02);
    QCOMPARE(imageDifference(front, v->grabImage()), 0.0);  // and showing it again restores it
    QVERIFY(imageDifference(front, left) > 0.02);
    QVERIFY(imageDifference(left, top) > 0.02);
    QVERIFY(w_->saveScreenshot(scratch_ + QStringLiteral("/view.png")));
    QVERIFY(!QImage(scratch_ + QStringLiteral("/view.png")).isNull());
    v->resetCamera();
  }

  void cancellingALongTaskLeavesTheDocumentAsItWas() {
    const int layers = doc()->count();
    const int commands = doc()->undoStack()->count();
    QSignalSpy cancelled(w_->tasks(), &TaskRunner::cancelled);
    // A task that would run for minutes unless cancelled.
    QVERIFY(
        w_->tasks()->start(QStringLiteral("long"), [](const Progress& p) -> std::function<void()> {
          for (int i = 0; i < 600000; ++i) {
            p.report(i / 600000.0, "working");
            p.checkCancelled();
            QThread::usleep(100);
          }
          return [] {};
        }));
    QTest::qWait(200);
    w_->action(QStringLiteral("cancelTask"))->trigger();
    QVERIFY(test::waitIdle(w_->tasks(), 10000));
    QCOMPARE(cancelled.count(), 1);
    // The procedural bust, cancelled at once: nothing is added.
    QVERIFY(w_->action(QStringLiteral("bust"))->isEnabled());
    QVERIFY(w_->addProceduralBust());
    w_->tasks()->cancel();
    QVERIFY(test::waitIdle(w_->tasks()));
    QCOMPARE(cancelled.count(), 2);
    QCOMPARE(doc()->count(), layers);
    QCOMPARE(doc()->undoStack()->count(), commands);
    QVERIFY(w_->log()->lines().last().contains(QStringLiteral("unchanged")));
  }

  // The status bar's task title follows a language change while it runs.
  void runningTaskTitleFollowsTheLanguage() {
    auto* status = w_->findChild<TaskStatus*>();
    QVERIFY(status);
    QVERIFY(w_->tasks()->start(
        TaskRunner::TitleText([] { return MainWindow::tr("Building the procedural bust"); }),
        [](const Progress& p) -> std::function<void()> {
          for (int i = 0; i < 600000; ++i) {
            p.checkCancelled();
            QThread::usleep(100);
          }
          return [] {};
        }));
    QCOMPARE(status->label()->text(), QStringLiteral("Building the procedural bust"));
    w_->setLanguage(QStringLiteral("fr"));
    QApplication::processEvents();
    QCOMPARE(status->label()->text(), QStringLiteral("Construction du buste procédural"));
    QCOMPARE(status->cancelButton()->text(), QStringLiteral("Annuler"));
    w_->setLanguage(QStringLiteral("en"));
    QApplication::processEvents();
    QCOMPARE(status->label()->text(), QStringLiteral("Building the procedural bust"));
    w_->tasks()->cancel();
    QVERIFY(test::waitIdle(w_->tasks(), 10000));
  }

  void buildsTheProceduralBust() {
    QVERIFY(w_->action(QStringLiteral("bust"))->isEnabled());
    QElapsedTimer timer;
    timer.start();
    QVERIFY(w_->addProceduralBust());
    QVERIFY(test::waitIdle(w_->tasks()));
    qInfo("procedural bust built and shown in %lld ms", static_cast<long long>(timer.elapsed()));
    const Layer& l = doc()->at(doc()->count() - 1);
    QVERIFY(l.mesh);
    QVERIFY(l.mesh->faces.size() > 100000);
    doc()->setCurrentLayer(doc()->at(0).id);
    doc()->undoStack()->push(new SetVisibilityCommand(doc(), doc()->at(0).id, false));
    doc()->setCurrentLayer(l.id);
    w_->view()->setStandardView(StandardView::Front);
  }

  // A figure, not an assertion (speed targets belong to benchmarks): the
  // time per frame while orbiting a million-triangle mesh on this machine's
  // renderer (Mesa under Xvfb in CI).
  // The view draws a layer's mesh from the mesh's own buffers (no copy at
  // start-up): what it draws and picks must be that mesh, the mesh must live
  // as long as it is drawn, and be released once no layer shows it. The
  // software rasteriser's one-sample set-up is chosen before the first frame.
  void drawsTheMeshInPlaceAndReleasesIt() {
    Document doc;
    View3D view;
    view.resize(480, 360);
    view.setDocument(&doc);
    bool software_at_first_frame = false, first = true;
    connect(&view, &View3D::frameRendered, &view, [&](double) {
      if (first) software_at_first_frame = view.softwareRendering();
      first = false;
    });
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(QTest::qWaitFor([&] { return !first; }, 10000));
    // Xvfb draws with Mesa's llvmpipe.
    QVERIFY(software_at_first_frame);

    const double radius = 0.1;
    const Vec3d centre(0.02, -0.01, 0.03);
    auto mesh = std::make_shared<TriangleMesh>(icosphere(4, radius, centre));
    mesh->computeVertexNormals();
    const std::weak_ptr<TriangleMesh> weak = mesh;
    Layer l;
    l.name = QStringLiteral("sphere");
    l.mesh = mesh;
    mesh.reset();
    doc.undoStack()->push(new AddLayerCommand(&doc, l));
    l.mesh.reset();
    view.setStandardView(StandardView::Front);
    const QImage image = view.grabImage();
    QVERIFY(!image.isNull());
    // Rays through the middle and off-centre hit the sphere's surface.
    for (const QPoint px : {QPoint(240, 180), QPoint(270, 160), QPoint(215, 200)}) {
      const auto hit = view.pick(px.x(), px.y());
      QVERIFY2(hit, qPrintable(QStringLiteral("no hit at %1,%2").arg(px.x()).arg(px.y())));
      // An icosphere's flat faces lie inside its sphere by < 0.2 % at 4 subdivisions.
      QVERIFY2(std::abs((*hit - centre).norm() - radius) < 0.002 * radius + 1e-5,
               qPrintable(QString::number((*hit - centre).norm(), 'g', 8)));
    }
    QVERIFY(!weak.expired());  // the document (and the view) hold it
    doc.undoStack()->undo();
    doc.undoStack()->clear();  // nothing left to redo: only the view could hold it
    (void)view.grabImage();
    QVERIFY(weak.expired());
  }

  void reportsTheFrameTimeOfAMillionTriangles() {
    // (709 - 1)^2 * 2 = 1,002,528 triangles: a wavy sheet.
    auto mesh =
        std::make_shared<TriangleMesh>(heightFieldGrid(709, 0.001, {0, 0}, [](double x, double y) {
          return 0.02 * std::sin(x * 50) * std::cos(y * 50);
        }));
    QVERIFY(mesh->faces.size() >= 1000000);
    Layer l;
    l.name = QStringLiteral("million");
    l.mesh = mesh;
    QElapsedTimer timer;
    timer.start();
    doc()->undoStack()->push(new AddLayerCommand(doc(), l));
    const qint64 add_ms = timer.elapsed();
    View3D* v = w_->view();
    v->resetCamera();
    (void)v->grabImage();
    timer.restart();
    const int frames = 10;
    for (int k = 0; k < frames; ++k) {
      v->setStandardView(k % 2 ? StandardView::Left : StandardView::Front);
      (void)v->grabImage();
    }
    qInfo("1M triangles: added and drawn in %lld ms; %.1f ms per orbit frame",
          static_cast<long long>(add_ms), double(timer.elapsed()) / frames);
    // While the camera is dragged the view draws the proxy, a fraction of the
    // triangles, and the full mesh again when the mouse rests.
    const int id = doc()->at(doc()->count() - 1).id;
    QVERIFY(QTest::qWaitFor([&] { return v->hasProxy(id); }, 60000));
    const std::size_t full = v->drawnTriangles();
    QVERIFY(full >= mesh->faces.size());
    v->setInteracting(true);
    const std::size_t proxy = v->drawnTriangles();
    QVERIFY2(proxy > 0 && full - proxy >= mesh->faces.size() * 8 / 10,
             qPrintable(QString::number(proxy)));
    const QImage dragged = v->grabImage();
    v->setInteracting(false);
    QCOMPARE(v->drawnTriangles(), full);
    // The proxy is the same surface: the picture barely changes.
    QVERIFY(imageDifference(dragged, v->grabImage()) < 0.5);
    doc()->undoStack()->undo();
  }

  void printerKeysAreStoredButNeverShown() {
    StudioSettings* s = w_->settings();
    s->setPrinterHost(QStringLiteral("Prusa MK4"), QStringLiteral("http://prusa.local"),
                      QStringLiteral("SECRET-KEY-123"));
    s->setPrinterHost(QStringLiteral("Prusa MK4"), QStringLiteral("http://prusa.lan"),
                      QString());  // keeps the key
    QCOMPARE(s->printerHosts().size(), 1);
    QVERIFY(s->printerHosts()[0].has_key);
    QCOMPARE(s->printerHosts()[0].url, QStringLiteral("http://prusa.lan"));
    QCOMPARE(s->printerHostKey(QStringLiteral("Prusa MK4")), QStringLiteral("SECRET-KEY-123"));
    bool checked = false;
    QTimer::singleShot(300, [&] {
      auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
      if (!dialog) return;
      for (auto* t : dialog->findChildren<QTableWidget*>())
        for (int r = 0; r < t->rowCount(); ++r)
          for (int c = 0; c < t->columnCount(); ++c)
            if (t->item(r, c)) QVERIFY(!t->item(r, c)->text().contains(QStringLiteral("SECRET")));
      for (auto* e : dialog->findChildren<QLineEdit*>())
        QVERIFY(!e->text().contains(QStringLiteral("SECRET")));
      test::saveScreenshot(dialog, QStringLiteral("printer-hosts"));
      checked = true;
      dialog->reject();
    });
    w_->action(QStringLiteral("printerHosts"))->trigger();
    QVERIFY(checked);
  }

  void screenshotsInEnglishFrenchAndChinese() {
    // The bust's properties are shown (and checked for clipping by eye).
    for (int id : doc()->ids())
      if (doc()->find(id)->name == QStringLiteral("Procedural bust")) doc()->setCurrentLayer(id);
    QVERIFY(QTest::qWaitFor(
        [this] {
          return w_->propertiesPanel()->value(QStringLiteral("watertight")) !=
                 PropertiesPanel::tr("computing…");
        },
        30000));
    w_->view()->resetCamera();
    const QImage en = test::saveScreenshot(w_.get(), QStringLiteral("main-window"));
    QCOMPARE(en.size(), QSize(1280, 800) * w_->devicePixelRatio());

    w_->action(QStringLiteral("language-fr"))->trigger();
    QCOMPARE(installedLanguage(), QStringLiteral("fr"));
    QCOMPARE(w_->action(QStringLiteral("open"))->text(), QStringLiteral("&Ouvrir\u2026"));
    QCOMPARE(w_->settings()->language(), QStringLiteral("fr"));
    QApplication::processEvents();
    // Lines written in English before the change are now French: the
    // studio's messages keep their source text and arguments.
    const QStringList fr = w_->log()->lines();
    QVERIFY(fr.filter(QStringLiteral("Démarré : Construction du buste procédural")).size() >= 1);
    QVERIFY(fr.filter(QStringLiteral("Annulé : Construction du buste procédural (le document est "
                                     "inchangé)"))
                .size() >= 1);
    for (const QString& line : fr)
      QVERIFY2(!line.contains(QStringLiteral("Started:")) &&
                   !line.contains(QStringLiteral("Done:")) &&
                   !line.contains(QStringLiteral("procedural bust")) &&
                   !line.contains(QStringLiteral("ready.")),
               qPrintable(line));
    // The widget shows the same lines.
    auto* logView = w_->findChild<LogWidget*>();
    QVERIFY(logView);
    QVERIFY(logView->toPlainText().contains(QStringLiteral("Démarré : Construction du buste")));
    // The History dock: every entry fits its dock (elided, whole text as
    // tooltip), no horizontal scroll bar.
    auto* history = w_->findChild<QListView*>(QStringLiteral("history"));
    QVERIFY(history);
    QVERIFY(!history->horizontalScrollBar()->isVisible());
    for (int r = 0; r < history->model()->rowCount(); ++r) {
      const QRect rect = history->visualRect(history->model()->index(r, 0));
      QVERIFY2(rect.right() <= history->viewport()->width(),
               qPrintable(history->model()->index(r, 0).data().toString()));
    }
    test::saveScreenshot(w_.get(), QStringLiteral("main-window"));

    w_->action(QStringLiteral("language-zh_CN"))->trigger();
    QCOMPARE(installedLanguage(), QStringLiteral("zh_CN"));
    QVERIFY(w_->action(QStringLiteral("open"))->text() != QStringLiteral("&Open\u2026"));
    // The Chinese menus are drawn with a font that has the characters, not
    // as boxes (scripts/install-deps installs one).
    QVERIFY2(!QFontDatabase().families(QFontDatabase::SimplifiedChinese).isEmpty(),
             "no font with Simplified Chinese glyphs: run scripts/install-deps");
    QApplication::processEvents();
    // No French left from the French run, no English from the English one.
    for (const QString& line : w_->log()->lines())
      QVERIFY2(
          !line.contains(QStringLiteral("Langue")) && !line.contains(QStringLiteral("Français")) &&
              !line.contains(QStringLiteral("Démarré")) &&
              !line.contains(QStringLiteral("Started:")) && !line.contains(QStringLiteral("Done:")),
          qPrintable(line));
    test::saveScreenshot(w_.get(), QStringLiteral("main-window"));

    w_->action(QStringLiteral("language-en"))->trigger();
    QCOMPARE(w_->action(QStringLiteral("open"))->text(), QStringLiteral("&Open\u2026"));
    w_->resize(1920, 1080);
  }
};

HEADSCAN_GUI_TEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
