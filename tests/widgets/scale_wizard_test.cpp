// The scale-to-printer wizard: the procedural bust fitted into a bundled
// printer's build volume, the printable STL written, read back and checked
// to fit; a given height gives that height; a size too large is refused.

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QRegularExpression>
#include <QUndoStack>
#include <cmath>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/subject/procedural_bust.h"
#include "tests/widgets/gui_test.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
#include "widgets/view3d.h"
#include "widgets/wizards/scale_export_page.h"
#include "widgets/wizards/scale_setup_page.h"
#include "widgets/wizards/scale_wizard.h"
#include "widgets/wizards/wizards.h"

using namespace headscan;
using namespace headscan::studio;

class ScaleWizardTest : public QObject {
  Q_OBJECT
  Document doc_;
  Log log_;
  std::unique_ptr<StudioSettings> settings_;
  QString scratch_;

  ScaleWizard* open(std::unique_ptr<QWizard>& holder) {
    holder.reset(
        createWizard(QStringLiteral("scale-to-printer"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<ScaleWizard*>(holder.get());
    w->resize(1280, 800);
    w->show();
    return w;
  }

 private slots:
  void initTestCase() {
    scratch_ = QString::fromStdString(test::scratchDir("studio-scale").string());
    settings_ = std::make_unique<StudioSettings>(scratch_ + QStringLiteral("/settings.ini"));
    installLanguage(QStringLiteral("en"));
    BustParams bp;
    bp.voxel_m = 0.003;
    Layer l;
    l.name = QStringLiteral("bust");
    l.mesh = std::make_shared<TriangleMesh>(makeProceduralBust(bp));
    doc_.undoStack()->push(new AddLayerCommand(&doc_, l));
  }

  void fitsThePrinterAndWritesAnStlThatFits() {
    settings_->setPrinterHost(QStringLiteral("Prusa MK4"), QStringLiteral("http://prusa.local"),
                              QStringLiteral("KEY-NOT-SHOWN"));
    std::unique_ptr<QWizard> holder;
    ScaleWizard* w = open(holder);
    QVERIFY(QTest::qWaitForWindowExposed(w));
    auto* setup = w->setupPage();
    QVERIFY(setup->printerCombo()->count() > 0);
    // The smallest build volume among the bundled printers makes the test strictest.
    int smallest = 0;
    setup->printerCombo()->setCurrentIndex(smallest);
    QCOMPARE(setup->modeCombo()->currentData().toInt(), int(ScaleMode::Fit));
    QVERIFY(setup->isComplete());
    const QString sizeText = setup->sizeLabel()->text();
    QVERIFY(sizeText.contains(QStringLiteral("mm")));
    QVERIFY2(sizeText.contains(QStringLiteral(" × ")) && !sizeText.contains(QStringLiteral(" x ")),
             qPrintable(sizeText));
    // The page says how the printable shell will differ from this size.
    QVERIFY(setup->sizeNote()->text().contains(QStringLiteral("lower")));
    test::saveScreenshot(w, QStringLiteral("scale-1-setup"));
    w->next();
    auto* out = w->exportPage();
    // The preview is never empty: the scaled model stands on the bed before the shell exists.
    QVERIFY(out->view()->drawnTriangles() >= w->state().mesh->faces.size());
    // The stored host is offered (its key is not shown anywhere).
    QCOMPARE(out->hostCombo()->count(), 1);
    QCOMPARE(out->hostCombo()->currentText(), QStringLiteral("Prusa MK4"));
    QVERIFY(out->hostCombo()->isEnabled() && out->hasHost());
    const QString stl = scratch_ + QStringLiteral("/bust.stl");
    out->setPath(stl);
    // The path is elided in the middle when it does not fit, never cut at its start.
    const QString shown = out->pathLabel()->shownText();
    QVERIFY2(shown == stl ||
                 (shown.contains(QChar(0x2026)) && shown.endsWith(QStringLiteral("bust.stl")) &&
                  shown.startsWith(stl.left(3))),
             qPrintable(shown));
    QCOMPARE(out->pathLabel()->toolTip(), stl);
    QVERIFY(!out->isComplete());
    QVERIFY(out->writeStl());
    QVERIFY(test::waitIdle(out->tasks(), 300000));
    QVERIFY2(out->isComplete(), qPrintable(out->resultLabel()->text()));
    const TriangleMesh back = readMesh(stl.toStdString());
    const Eigen::Vector3d volume = w->state().printer.build_volume_mm;
    const Vec3d size = back.bounds().size();
    QVERIFY2((size.array() <= volume.array()).all(), qPrintable(out->resultLabel()->text()));
    QVERIFY(size.z() >
            0.5 * (volume.z() -
                   2 * ScaleParams{}.margin_mm));  // scaled up to the volume, not left tiny
    QVERIFY(back.bounds().min.z() > -1e-3);        // on the bed
    QVERIFY(computeMeshStats(back).watertight);
    QVERIFY(out->resultLabel()->text().contains(QStringLiteral("It fits")));
    QVERIFY(out->view()->drawnTriangles() >= w->state().printable->faces.size());
    // What page 1 announced: the shell is the base cut lower and otherwise
    // within a voxel of the scaled model's box.
    const ScaleDecision& d = w->state().decision;
    const PrintableParams pp = printableParams(w->state());
    const double voxel = d.size_mm.maxCoeff() / pp.resolution;
    QVERIFY2(std::abs(size.z() - (d.size_mm.z() - pp.base_cut)) <= voxel,
             qPrintable(QStringLiteral("%1 vs %2").arg(size.z()).arg(d.size_mm.z())));
    QVERIFY(std::abs(size.x() - d.size_mm.x()) <= voxel);
    QVERIFY(std::abs(size.y() - d.size_mm.y()) <= voxel);
    test::saveScreenshot(w, QStringLiteral("scale-2-export"));
    const int before = doc_.count();
    w->accept();
    QCOMPARE(doc_.count(), before + 1);
    QCOMPARE(doc_.at(doc_.count() - 1).units, QStringLiteral("mm"));
    doc_.undoStack()->undo();
  }

  void aGivenHeightAndATooLargeSize() {
    std::unique_ptr<QWizard> holder;
    ScaleWizard* w = open(holder);
    auto* setup = w->setupPage();
    setup->modeCombo()->setCurrentIndex(setup->modeCombo()->findData(int(ScaleMode::Height)));
    setup->heightSpin()->setValue(90);
    QVERIFY(setup->isComplete());
    QVERIFY(std::abs(w->state().decision.size_mm.z() - 90.0) < 1e-6);
    // Five metres tall fits no bundled printer: refused, with the reason shown.
    setup->heightSpin()->setValue(2000);
    QVERIFY(!setup->isComplete());
    QVERIFY(setup->sizeLabel()->text().contains(QStringLiteral("Too large")));
  }

  void withoutAHostThePlaceholderShows() {
    settings_->removePrinterHost(QStringLiteral("Prusa MK4"));
    std::unique_ptr<QWizard> holder;
    ScaleWizard* w = open(holder);
    QVERIFY(QTest::qWaitForWindowExposed(w));
    w->next();
    auto* out = w->exportPage();
    QVERIFY(!out->hasHost());
    QVERIFY(!out->hostCombo()->isEnabled());
    QVERIFY(out->hostCombo()->currentText().contains(QStringLiteral("Settings")));
    QVERIFY(!out->send());
  }

  void frenchNumbers() {
    QVERIFY(installLanguage(QStringLiteral("fr")));
    std::unique_ptr<QWizard> holder(
        createWizard(QStringLiteral("scale-to-printer"), {&doc_, settings_.get(), &log_}, nullptr));
    auto* w = qobject_cast<ScaleWizard*>(holder.get());
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    const QString text = w->setupPage()->sizeLabel()->text();
    installLanguage(QStringLiteral("en"));
    // A decimal comma, the translated words, no English left in the line.
    QVERIFY2(text.contains(QRegularExpression(QStringLiteral("\\d,\\d"))), qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("scale")) && !text.contains(QStringLiteral("Printed")),
             qPrintable(text));
  }

  void screenshotsInFrenchAndChinese() {
    settings_->setPrinterHost(QStringLiteral("Prusa MK4"), QStringLiteral("http://prusa.local"),
                              QStringLiteral("KEY-NOT-SHOWN"));
    test::saveWizardInLanguages(
        [&] {
          return createWizard(QStringLiteral("scale-to-printer"), {&doc_, settings_.get(), &log_},
                              nullptr);
        },
        QStringLiteral("scale"), 2);
  }
};

HEADSCAN_GUI_TEST_MAIN(ScaleWizardTest)
#include "scale_wizard_test.moc"
