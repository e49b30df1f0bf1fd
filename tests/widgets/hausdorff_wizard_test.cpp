// The Hausdorff wizard end to end: a known offset (two concentric spheres
// 5% apart) measured without alignment, a real scan (Max Planck) moved by a
// known rigid motion and brought back by the automatic alignment, the
// figures of the table against the engine's own call (what `headscan
// compare` prints), the report export, and Finish adding the coloured layer.

#include <QComboBox>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QRegularExpression>
#include <QTableWidget>
#include <QUndoStack>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/compare/distance.h"
#include "engine/io/mesh_io.h"
#include "tests/widgets/gui_test.h"
#include "widgets/colour_bar.h"
#include "widgets/document.h"
#include "widgets/histogram_widget.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
#include "widgets/wizards/hausdorff_align_page.h"
#include "widgets/wizards/hausdorff_pick_page.h"
#include "widgets/wizards/hausdorff_result_page.h"
#include "widgets/wizards/hausdorff_wizard.h"
#include "widgets/wizards/wizards.h"

using namespace headscan;
using namespace headscan::studio;

namespace {
/// UV sphere of `radius` (metres) built here so the test knows its geometry.
std::shared_ptr<TriangleMesh> sphere(double radius, int rings) {
  auto m = std::make_shared<TriangleMesh>();
  const int segs = 2 * rings;
  m->vertices.emplace_back(0.f, 0.f, float(radius));
  for (int i = 1; i < rings; ++i) {
    const double th = M_PI * i / rings;
    for (int j = 0; j < segs; ++j) {
      const double ph = 2 * M_PI * j / segs;
      m->vertices.emplace_back(float(radius * std::sin(th) * std::cos(ph)),
                               float(radius * std::sin(th) * std::sin(ph)),
                               float(radius * std::cos(th)));
    }
  }
  m->vertices.emplace_back(0.f, 0.f, float(-radius));
  const int south = int(m->vertices.size()) - 1;
  auto idx = [segs](int ring, int j) { return 1 + (ring - 1) * segs + (j % segs); };
  for (int j = 0; j < segs; ++j)
    m->faces.emplace_back(0, idx(1, j), idx(1, j + 1));
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segs; ++j) {
      m->faces.emplace_back(idx(i, j), idx(i + 1, j), idx(i + 1, j + 1));
      m->faces.emplace_back(idx(i, j), idx(i + 1, j + 1), idx(i, j + 1));
    }
  for (int j = 0; j < segs; ++j)
    m->faces.emplace_back(idx(rings - 1, j), south, idx(rings - 1, j + 1));
  return m;
}

int addMesh(Document& doc, const QString& name, std::shared_ptr<TriangleMesh> mesh,
            const QString& units) {
  Layer l;
  l.name = name;
  l.mesh = std::move(mesh);
  l.units = units;
  auto* cmd = new AddLayerCommand(&doc, l);
  doc.undoStack()->push(cmd);
  return cmd->layerId();
}

/// The figure a cell shows, read back in the table's language.
double cell(QTableWidget* t, int row, int col) {
  bool ok = false;
  const double v = t->locale().toDouble(t->item(row, col)->text(), &ok);
  return ok ? v : std::nan("");
}

/// Scientific notation ("3e-05", "1.2E+03") anywhere in `text`.
bool scientific(const QString& text) {
  return text.contains(QRegularExpression(QStringLiteral("\\d[eE][+-]?\\d")));
}

/// The bar, the histogram and the summary share one maximum and one unit.
void checkOneAxis(HausdorffResultPage* result) {
  const DistanceAxis& bar = result->colourBar()->axis();
  const DistanceAxis& hist = result->histogram()->axis();
  QCOMPARE(hist.hi_mm, result->colourBar()->hi());
  QCOMPARE(hist.lo_mm, result->colourBar()->lo());
  QCOMPARE(hist.unit(), bar.unit());
  const QString end = result->histogram()->axisEndText();
  QCOMPARE(end, bar.text(result->colourBar()->hi(), result->colourBar()->locale()));
  QVERIFY2(result->summary()->text().contains(end), qPrintable(result->summary()->text()));
  QVERIFY2(!scientific(end) && !scientific(result->summary()->text()), qPrintable(end));
  // The maximum is written with digits that say something, not as zeros.
  QVERIFY2(bar.number(result->colourBar()->hi(), QLocale::c()).toDouble() > 0, qPrintable(end));
}
}  // namespace

class HausdorffWizardTest : public QObject {
  Q_OBJECT
  Document doc_;
  Log log_;
  std::unique_ptr<StudioSettings> settings_;
  QString scratch_;

  StudioContext context() { return {&doc_, settings_.get(), &log_}; }

 private slots:
  void initTestCase() {
    scratch_ = QString::fromStdString(test::scratchDir("studio-hausdorff").string());
    settings_ = std::make_unique<StudioSettings>(scratch_ + QStringLiteral("/settings.ini"));
    installLanguage(QStringLiteral("en"));
  }

  void knownOffsetWithoutAlignment() {
    const int a = addMesh(doc_, QStringLiteral("inner"), sphere(0.100, 48), QStringLiteral("m"));
    const int b = addMesh(doc_, QStringLiteral("outer"), sphere(0.105, 48), QStringLiteral("m"));
    std::unique_ptr<QWizard> base(createWizard(QStringLiteral("hausdorff"), context(), nullptr));
    auto* w = qobject_cast<HausdorffWizard*>(base.get());
    QVERIFY(w);
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    auto* pick = w->pickPage();
    pick->meshCombo()->setCurrentIndex(pick->meshCombo()->findData(a));
    pick->referenceCombo()->setCurrentIndex(pick->referenceCombo()->findData(b));
    QCOMPARE(pick->unitsCombo()->currentData().toDouble(), 1000.0);  // metres, from the layer
    QVERIFY(pick->isComplete());
    test::saveScreenshot(w, QStringLiteral("hausdorff-1-pick"));
    w->next();
    QCOMPARE(w->currentId(), int(HausdorffWizard::AlignPage));
    w->alignPage()->setMode(HausdorffAlignPage::None);
    QVERIFY(w->alignPage()->isComplete());
    w->next();
    QCOMPARE(w->currentId(), int(HausdorffWizard::ResultPage));
    auto* result = w->resultPage();
    QVERIFY(test::waitIdle(result->tasks()));
    QVERIFY(result->isComplete());
    QTableWidget* t = result->table();
    // Both directions, Hausdorff, Hausdorff as % of the diagonal, Hausdorff
    // over every point.
    QCOMPARE(t->rowCount(), 5);
    QCOMPARE(result->tableAxis().unit(), QStringLiteral("mm"));
    // 5 mm on a diagonal of 2 x 100 mm x sqrt(3): about 1.44 %.
    QVERIFY2(
        std::abs(t->locale().toDouble(t->item(3, 2)->text().remove(QLatin1Char('%')).trimmed()) -
                 100.0 * cell(t, 2, 2) / (200.0 * std::sqrt(3.0))) < 0.01,
        qPrintable(t->item(3, 2)->text()));
    checkOneAxis(result);
    // Vertices of the inner sphere are exactly 5 mm inside the outer one's
    // vertices; the outer one's faces are at most the chord sag closer.
    const double sag_mm = 105.0 * (1 - std::cos(M_PI / 96));
    QVERIFY2(std::abs(cell(t, 0, 2) - 5.0) < sag_mm + 0.01, qPrintable(t->item(0, 2)->text()));
    QVERIFY(std::abs(cell(t, 0, 1) - 5.0) < sag_mm + 0.01);
    QVERIFY(std::abs(cell(t, 2, 2) - 5.0) < sag_mm + 0.01);  // Hausdorff
    // The farthest point: never short of the samples' farthest (beyond the
    // 0.01 mm it is searched to) and still within the chord sag of 5 mm.
    QVERIFY2(cell(t, 4, 2) >= cell(t, 2, 2) - 0.011, qPrintable(t->item(4, 2)->text()));
    QVERIFY(std::abs(cell(t, 4, 2) - 5.0) < sag_mm + 0.01);
    QVERIFY(result->colourBar()->hi() > 4.0 && result->colourBar()->hi() < 5.5);

    // The command line gives the same figures for the same meshes.
    const auto inner = test::scratchDir("studio-hausdorff-cli") / "inner.ply";
    const auto outer = inner.parent_path() / "outer.ply";
    writeMesh(inner, *doc_.find(a)->mesh);
    writeMesh(outer, *doc_.find(b)->mesh);
    const auto cli = test::runCli("compare '" + inner.string() + "' '" + outer.string() +
                                  "' --units m --exact-max --json -q");
    QVERIFY2(cli.exit_code == 0, cli.err.c_str());
    const auto j = nlohmann::json::parse(cli.out);
    auto r3 = [](double v) { return std::round(v * 1000) / 1000; };
    QCOMPARE(cell(t, 2, 2), r3(j["hausdorff_mm"].get<double>()));
    QCOMPARE(cell(t, 0, 3), r3(j["a_to_b"]["mm"]["mean"].get<double>()));
    QCOMPARE(cell(t, 0, 4), r3(j["a_to_b"]["mm"]["rms"].get<double>()));
    QCOMPARE(cell(t, 1, 2), r3(j["b_to_a"]["mm"]["max"].get<double>()));
    QCOMPARE(cell(t, 4, 2), r3(j["exact_max"]["mm"]["hausdorff"].get<double>()));
    test::saveScreenshot(w, QStringLiteral("hausdorff-3-result-spheres"));
    w->reject();
  }

  void realScanRealignedMatchesTheEngine() {
    const auto planck =
        std::make_shared<TriangleMesh>(readMesh(test::dataDir() / "heads/max-planck.obj"));
    auto moved = std::make_shared<TriangleMesh>(*planck);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.35, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
    moved->transform(R, Eigen::Vector3d(0.08, -0.05, 0.12));
    const int a = addMesh(doc_, QStringLiteral("moved"), moved, QStringLiteral("file units"));
    const int b = addMesh(doc_, QStringLiteral("max-planck"), planck, QStringLiteral("file units"));
    std::unique_ptr<QWizard> base(createWizard(QStringLiteral("hausdorff"), context(), nullptr));
    auto* w = qobject_cast<HausdorffWizard*>(base.get());
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    w->pickPage()->meshCombo()->setCurrentIndex(w->pickPage()->meshCombo()->findData(a));
    w->pickPage()->referenceCombo()->setCurrentIndex(w->pickPage()->referenceCombo()->findData(b));
    w->next();
    auto* align = w->alignPage();
    align->setMode(HausdorffAlignPage::Automatic);
    QVERIFY(!align->isComplete());
    QVERIFY(align->runAlignment());
    QVERIFY(test::waitIdle(align->tasks()));
    QVERIFY(align->isComplete());
    const auto& st = w->state();
    QVERIFY(st.alignment.has_value());
    // The motion is recovered: its inverse rotation within a small angle.
    QVERIFY2(std::abs(st.alignment->transform.angle() - 0.35) < 0.01,
             qPrintable(QString::number(st.alignment->transform.angle())));
    // One figure per line, the iteration count in the right number.
    const QString text = align->resultLabel()->text();
    const int n = st.alignment->iterations;
    QVERIFY2(text.contains(n == 1 ? QStringLiteral("ICP: 1 iteration,")
                                  : QStringLiteral("ICP: %1 iterations,").arg(n)),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("\nScale: 1.00000\n")), qPrintable(text));  // not solved
    test::saveScreenshot(w, QStringLiteral("hausdorff-2-align"));
    w->next();
    auto* result = w->resultPage();
    QVERIFY(test::waitIdle(result->tasks()));
    QVERIFY(result->isComplete());

    // The table shows what the engine computes for the aligned mesh (the
    // call `headscan compare` makes), in the chosen units.
    const auto direct = compare::compareMeshes(*st.a_aligned, *planck, st.distance);
    const double k = st.to_mm;
    QTableWidget* t = result->table();
    // Near-identical meshes: the distances are far under a micrometre, so
    // the table is in micrometres with digits that are not all zeros.
    const DistanceAxis& ax = result->tableAxis();
    QCOMPARE(ax.micrometres, direct.hausdorff * k < 0.1);
    const QLocale loc = t->locale();
    QCOMPARE(t->item(0, 2)->text(), ax.number(direct.a_to_b.stats.max * k, loc));
    QCOMPARE(t->item(0, 3)->text(), ax.number(direct.a_to_b.stats.mean * k, loc));
    QCOMPARE(t->item(1, 4)->text(), ax.number(direct.b_to_a.stats.rms * k, loc));
    QCOMPARE(t->item(2, 2)->text(), ax.number(direct.hausdorff * k, loc));
    QVERIFY2(cell(t, 2, 2) > 0, qPrintable(t->item(2, 2)->text()));
    QVERIFY(t->horizontalHeaderItem(2)->text().contains(ax.unit()));
    checkOneAxis(result);
    // The columns fill the table's width (no empty strip on the right).
    int columns = 0;
    for (int c = 0; c < t->columnCount(); ++c)
      columns += t->columnWidth(c);
    QVERIFY2(std::abs(columns - t->viewport()->width()) <= 2,
             qPrintable(QStringLiteral("%1 vs %2").arg(columns).arg(t->viewport()->width())));
    // Every figure fits its cell (none elided, none spilling into the next).
    for (int row = 0; row < t->rowCount(); ++row)
      for (int c = 0; c < t->columnCount(); ++c)
        if (const QTableWidgetItem* item = t->item(row, c))
          QVERIFY2(
              QFontMetrics(item->font()).horizontalAdvance(item->text()) + 6 <= t->columnWidth(c),
              qPrintable(item->text()));
    // Well aligned: under 1% of the bust's size.
    QVERIFY(direct.hausdorff < 0.01 * planck->bounds().diagonal());
    std::size_t histogramTotal = 0;
    for (auto c : result->histogram()->counts())
      histogramTotal += c;
    QCOMPARE(histogramTotal, direct.a_to_b.stats.samples);

    const QString report = scratch_ + QStringLiteral("/report.json");
    QVERIFY(result->exportReport(report));
    QFile f(report);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(o.value(QStringLiteral("hausdorff_mm")).toDouble(), direct.hausdorff * k);
    QVERIFY(result->exportReport(scratch_ + QStringLiteral("/report.csv")));
    QVERIFY(!result->exportReport(scratch_ + QStringLiteral("/no/such/dir/report.csv")));
    test::saveScreenshot(w, QStringLiteral("hausdorff-3-result"));

    const int before = doc_.count();
    w->accept();
    QCOMPARE(doc_.count(), before + 1);
    const Layer& l = doc_.at(doc_.count() - 1);
    QCOMPARE(l.kind, LayerKind::Comparison);
    QVERIFY(l.use_vertex_colours && l.mesh->hasColors());
    QVERIFY(l.comparison);
    QCOMPARE(l.comparison->hausdorff_mm, direct.hausdorff * k);
    doc_.undoStack()->undo();
    QCOMPARE(doc_.count(), before);
  }

  void cancellingTheComparisonAddsNothing() {
    std::unique_ptr<QWizard> base(createWizard(QStringLiteral("hausdorff"), context(), nullptr));
    auto* w = qobject_cast<HausdorffWizard*>(base.get());
    w->show();
    w->next();
    w->alignPage()->setMode(HausdorffAlignPage::None);
    const int layers = doc_.count(), commands = doc_.undoStack()->count();
    w->next();
    w->resultPage()->tasks()->cancel();
    QVERIFY(test::waitIdle(w->resultPage()->tasks()));
    QVERIFY(!w->resultPage()->isComplete());
    w->reject();
    QCOMPARE(doc_.count(), layers);
    QCOMPARE(doc_.undoStack()->count(), commands);
  }

  void screenshotsInFrenchAndChinese() {
    test::saveWizardInLanguages(
        [&] { return createWizard(QStringLiteral("hausdorff"), context(), nullptr); },
        QStringLiteral("hausdorff"), 2);
  }
};

HEADSCAN_GUI_TEST_MAIN(HausdorffWizardTest)
#include "hausdorff_wizard_test.moc"
