// The scale-to-printer wizard: the procedural bust fitted into a bundled
// printer's build volume, the printable STL written, read back and checked
// to fit; a given height gives that height; a size too large is refused.

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QUndoStack>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/subject/procedural_bust.h"
#include "tests/widgets/gui_test.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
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
    QVERIFY(setup->sizeLabel()->text().contains(QStringLiteral("mm")));
    test::saveScreenshot(w, QStringLiteral("scale-1-setup"));
    w->next();
    auto* out = w->exportPage();
    const QString stl = scratch_ + QStringLiteral("/bust.stl");
    out->pathEdit()->setText(stl);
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
    QVERIFY(out->resultLabel()->text().contains(QStringLiteral("fits")));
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

  void screenshotsInFrenchAndChinese() {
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
