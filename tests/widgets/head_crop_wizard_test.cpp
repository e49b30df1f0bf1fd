// The head crop wizard on the procedural bust (seated algorithm, the camera
// loop assumed above the crown): the automatic selection crops, moving the
// plane changes the crop, undo restores it exactly, reset returns to the
// automatic selection, Finish adds the head as a layer.

#include <QDoubleSpinBox>
#include <QLabel>
#include <QUndoStack>
#include <cmath>

#include "engine/subject/procedural_bust.h"
#include "tests/widgets/gui_test.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
#include "widgets/view3d.h"
#include "widgets/wizards/head_crop_edit_page.h"
#include "widgets/wizards/head_crop_source_page.h"
#include "widgets/wizards/head_crop_wizard.h"
#include "widgets/wizards/wizards.h"

using namespace headscan;
using namespace headscan::studio;

class HeadCropWizardTest : public QObject {
  Q_OBJECT
  Document doc_;
  Log log_;
  std::unique_ptr<StudioSettings> settings_;

 private slots:
  void initTestCase() {
    settings_ = std::make_unique<StudioSettings>(
        QString::fromStdString((test::scratchDir("studio-crop") / "settings.ini").string()));
    installLanguage(QStringLiteral("en"));
    BustParams bp;
    bp.voxel_m = 0.003;  // coarser than the default: the test is about the wizard
    Layer l;
    l.name = QStringLiteral("bust");
    l.mesh = std::make_shared<TriangleMesh>(makeProceduralBust(bp));
    doc_.undoStack()->push(new AddLayerCommand(&doc_, l));
  }

  void cropsMovesUndoesAndFinishes() {
    std::unique_ptr<QWizard> base(
        createWizard(QStringLiteral("head-crop"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<HeadCropWizard*>(base.get());
    QVERIFY(w);
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    // The bust depth belongs to Algorithm 2 only.
    QVERIFY(!w->sourcePage()->bustDepthSpin()->isEnabled());
    w->sourcePage()->setSeated(true);
    QVERIFY(w->sourcePage()->bustDepthSpin()->isEnabled());
    test::saveScreenshot(w, QStringLiteral("head-crop-1-source"));
    w->next();  // starts the automatic selection; the page moves on when it is done
    QVERIFY(test::waitIdle(w->sourcePage()->tasks()));
    QVERIFY2(w->state().automatic.has_value(), qPrintable(log_.lines().join(QLatin1Char('\n'))));
    QTRY_COMPARE_WITH_TIMEOUT(w->currentId(), int(HeadCropWizard::EditPage), 10000);
    auto* edit = w->editPage();
    QVERIFY(test::waitIdle(edit->tasks()));
    QVERIFY(edit->isComplete());
    const auto automatic = w->state().cropped;
    QVERIFY(automatic && !automatic->empty());
    const std::size_t fullFaces = doc_.at(0).mesh->faces.size();
    QVERIFY(automatic->faces.size() < fullFaces);  // the prism cut something off
    // The spin boxes show the prism as it is: the seated bust depth (300 mm)
    // below the crown plane, not an offset of 0.
    const Selection& sel = *w->state().automatic;
    QCOMPARE(edit->bottomSpin()->value(), std::round(sel.bottom_m * 10000) / 10);
    QCOMPARE(edit->bottomSpin()->value(), -300.0);
    QCOMPARE(edit->topSpin()->value(), std::round(sel.top_m * 10000) / 10);
    const QString report = edit->reportLabel()->text();
    QVERIFY2(!report.contains(QStringLiteral("1 pieces")), qPrintable(report));
    if (w->state().report.components_in_prism == 1)
      QVERIFY2(report.contains(QStringLiteral("1 piece)")), qPrintable(report));
    // The camera is framed on the kept part: all of it in the view, and
    // large (the whole plane and loop used to make it a 60 px figure).
    const AxisBox kept = edit->keptBounds();
    QVERIFY(!kept.empty());
    QVERIFY(kept.size().z() < doc_.at(0).mesh->bounds().size().z());  // not the whole bust
    const QRectF onScreen = edit->view()->projectedBox(kept);
    const QRectF viewRect(QPointF(0, 0), QSizeF(edit->view()->size()));
    QVERIFY2(viewRect.adjusted(-2, -2, 2, 2).contains(onScreen),
             qPrintable(QStringLiteral("%1,%2 %3x%4 in %5x%6")
                            .arg(onScreen.x())
                            .arg(onScreen.y())
                            .arg(onScreen.width())
                            .arg(onScreen.height())
                            .arg(viewRect.width())
                            .arg(viewRect.height())));
    QVERIFY2(
        onScreen.height() > 0.4 * viewRect.height(),
        qPrintable(QStringLiteral("%1 of %2 px").arg(onScreen.height()).arg(viewRect.height())));
    test::saveScreenshot(w, QStringLiteral("head-crop-2-edit"));

    // The prism's bottom, as a height: 100 mm less bust is 100 mm less below the plane.
    edit->bottomSpin()->setValue(-200.0);
    QVERIFY(test::waitIdle(edit->tasks()));
    QCOMPARE(w->state().adjustment.bottom_mm, 100.0);
    QCOMPARE(w->state().adjustment.top_mm, 0.0);  // untouched by the rounding of its box
    QVERIFY(w->state().cropped->faces.size() < automatic->faces.size());
    w->edits()->undo();
    QVERIFY(test::waitIdle(edit->tasks()));
    QCOMPARE(edit->bottomSpin()->value(), -300.0);
    QCOMPARE(w->state().cropped->faces.size(), automatic->faces.size());

    // Raise the crown plane by 60 mm: the prism's bottom rises with it, less is kept.
    edit->planeHeight()->setValue(60.0);
    QVERIFY(test::waitIdle(edit->tasks()));
    QVERIFY(edit->isComplete());
    const auto moved = w->state().cropped;
    QVERIFY(moved != automatic);
    QVERIFY2(moved->faces.size() < automatic->faces.size(),
             qPrintable(
                 QStringLiteral("%1 vs %2").arg(moved->faces.size()).arg(automatic->faces.size())));
    // The view still holds the kept part and the prism as drawn (its walls
    // clipped round the kept part), after the move as before it.
    {
      const AxisBox drawn = edit->drawnSelectionBounds();
      QVERIFY(!drawn.empty());
      // Clipped: the seated prism reaches 300 mm below the plane, the drawing less far.
      QVERIFY(drawn.size().z() < 0.6);
      const QRectF viewRect(QPointF(0, 0), QSizeF(edit->view()->size()));
      for (const AxisBox& box : {drawn, edit->keptBounds()}) {
        const QRectF r = edit->view()->projectedBox(box);
        QVERIFY2(viewRect.contains(r), qPrintable(QStringLiteral("%1,%2 %3x%4 in %5x%6")
                                                      .arg(r.x())
                                                      .arg(r.y())
                                                      .arg(r.width())
                                                      .arg(r.height())
                                                      .arg(viewRect.width())
                                                      .arg(viewRect.height())));
      }
    }
    test::saveScreenshot(w, QStringLiteral("head-crop-3-moved"));

    w->edits()->undo();
    QCOMPARE(edit->planeHeight()->value(), 0.0);
    QVERIFY(test::waitIdle(edit->tasks()));
    QCOMPARE(w->state().cropped->faces.size(), automatic->faces.size());
    QCOMPARE(w->state().cropped->vertices.size(), automatic->vertices.size());
    w->edits()->redo();
    QVERIFY(test::waitIdle(edit->tasks()));
    QCOMPARE(w->state().cropped->faces.size(), moved->faces.size());
    edit->reset();
    QVERIFY(test::waitIdle(edit->tasks()));
    QCOMPARE(w->state().cropped->faces.size(), automatic->faces.size());

    // The result is in the plane frame: z up, the crown plane at z = 0.
    QVERIFY(edit->planeFrame());
    QVERIFY(w->state().cropped->bounds().max.z() < 0.06);

    const int before = doc_.count();
    w->accept();
    QCOMPARE(doc_.count(), before + 1);
    QCOMPARE(doc_.at(doc_.count() - 1).kind, LayerKind::Selection);
    QCOMPARE(doc_.at(doc_.count() - 1).mesh->faces.size(), automatic->faces.size());
    doc_.undoStack()->undo();
    QCOMPARE(doc_.count(), before);
  }

  void screenshotsInFrenchAndChinese() {
    test::saveWizardInLanguages(
        [&] {
          return createWizard(QStringLiteral("head-crop"), {&doc_, settings_.get(), &log_},
                              nullptr);
        },
        QStringLiteral("head-crop"), 1);
  }
};

HEADSCAN_GUI_TEST_MAIN(HeadCropWizardTest)
#include "head_crop_wizard_test.moc"
