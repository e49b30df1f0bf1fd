// The head crop wizard on the procedural bust (seated algorithm, the camera
// loop assumed above the crown): the automatic selection crops, moving the
// plane changes the crop, undo restores it exactly, reset returns to the
// automatic selection, Finish adds the head as a layer.

#include <QDoubleSpinBox>
#include <QUndoStack>

#include "engine/subject/procedural_bust.h"
#include "tests/widgets/gui_test.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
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
    w->sourcePage()->setSeated(true);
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
    test::saveScreenshot(w, QStringLiteral("head-crop-2-edit"));

    // Raise the crown plane by 60 mm: the prism's bottom rises with it, less is kept.
    edit->planeHeight()->setValue(60.0);
    QVERIFY(test::waitIdle(edit->tasks()));
    QVERIFY(edit->isComplete());
    const auto moved = w->state().cropped;
    QVERIFY(moved != automatic);
    QVERIFY2(moved->faces.size() < automatic->faces.size(),
             qPrintable(
                 QStringLiteral("%1 vs %2").arg(moved->faces.size()).arg(automatic->faces.size())));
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
