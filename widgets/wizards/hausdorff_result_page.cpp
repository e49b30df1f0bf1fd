#include "widgets/wizards/hausdorff_result_page.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTextStream>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "engine/compare/colormap.h"
#include "widgets/colour_bar.h"
#include "widgets/histogram_widget.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/view3d.h"
#include "widgets/wizards/hausdorff_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

HausdorffResultPage::HausdorffResultPage(HausdorffWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Distances"));
  setSubTitle(tr(
      "Blue is close, red is far. Finish adds the coloured mesh and its figures to the document."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout();
  view_ = new View3D(this);
  view_->setObjectName(QStringLiteral("distanceView"));
  bar_ = new ColourBar(this);
  top->addWidget(view_, 1);
  top->addWidget(bar_);
  auto* side = new QVBoxLayout();
  table_ = new QTableWidget(0, 5, this);
  table_->setObjectName(QStringLiteral("figures"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // The names take what they need, the four figures share the rest.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->setMinimumWidth(480);
  side->addWidget(table_);
  histogram_ = new HistogramWidget(this);
  side->addWidget(histogram_, 1);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  side->addWidget(status_);
  auto* buttons = new QHBoxLayout();
  again_ = new QPushButton(tr("Compute again"), this);
  padButton(again_);
  export_ = new QPushButton(tr("Export report…"), this);
  padButton(export_);
  export_->setObjectName(QStringLiteral("exportReport"));
  buttons->addWidget(again_);
  buttons->addStretch(1);
  buttons->addWidget(export_);
  side->addLayout(buttons);
  side->addWidget(new TaskStatus(tasks_, this));
  top->addLayout(side, 1);
  layout->addLayout(top);

  connect(again_, &QPushButton::clicked, this, [this] { compute(); });
  connect(export_, &QPushButton::clicked, this, [this] {
    auto* settings = wizard_->context().settings;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export comparison report"),
        settings->lastFolder(QStringLiteral("report")) + QStringLiteral("/comparison.json"),
        tr("JSON report (*.json);;CSV table (*.csv)"));
    if (!path.isEmpty() && exportReport(path))
      settings->setLastFolder(QStringLiteral("report"), QFileInfo(path).absolutePath());
  });
  connect(tasks_, &TaskRunner::failed, this, [this](const QString&, const QString& m) {
    status_->setText(tr("The comparison failed: %1").arg(m));
    wizard_->context().log->error([m] { return tr("The comparison failed: %1").arg(m); });
  });
  connect(tasks_, &TaskRunner::cancelled, this,
          [this] { status_->setText(tr("Cancelled. Press Compute again to restart.")); });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    again_->setEnabled(true);
    export_->setEnabled(wizard_->state().result.has_value());
    emit completeChanged();
  });
}

void HausdorffResultPage::initializePage() {
  if (wizard_->state().result)
    showResult();
  else
    compute();
}

void HausdorffResultPage::cleanupPage() {
  tasks_->cancel();
}

bool HausdorffResultPage::isComplete() const {
  return !tasks_->busy() && wizard_->state().result.has_value();
}

bool HausdorffResultPage::compute() {
  auto& s = wizard_->state();
  auto a = s.a_aligned ? s.a_aligned : s.a;
  auto b = s.b;
  if (!a || !b) return false;
  const compare::DistanceParams params = s.distance;
  // 0.01 mm in the meshes' units.
  const double tolerance = 0.01 / s.to_mm;
  struct Out {
    compare::ComparisonResult result;
    std::optional<compare::DirectedHausdorff> exact_a_to_b, exact_b_to_a;
    std::shared_ptr<TriangleMesh> coloured;
    compare::ColourRange range;
  };
  status_->setText(tr("Measuring distances…"));
  again_->setEnabled(false);
  export_->setEnabled(false);
  s.result.reset();
  s.exact_a_to_b.reset();
  s.exact_b_to_a.reset();
  table_->setRowCount(0);
  return tasks_->run<Out>(
      tr("Comparing"),
      [a, b, params, tolerance](const Progress& p) {
        Out out;
        out.result = compare::compareMeshes(*a, *b, params, p.sub(0.0, 0.8));
        out.exact_a_to_b = compare::directedHausdorff(*a, *b, tolerance, p.sub(0.8, 0.9));
        if (params.both_directions)
          out.exact_b_to_a = compare::directedHausdorff(*b, *a, tolerance, p.sub(0.9, 1.0));
        out.coloured = std::make_shared<TriangleMesh>(*a);
        out.range = compare::colourRange(out.result.vertex_distance_a);
        if (out.result.vertex_distance_a.size() == a->vertices.size())
          compare::colourByDistance(*out.coloured, out.result.vertex_distance_a, out.range);
        return out;
      },
      [this](Out& out) {
        auto& st = wizard_->state();
        st.result = std::move(out.result);
        st.exact_a_to_b = out.exact_a_to_b;
        st.exact_b_to_a = out.exact_b_to_a;
        st.coloured = out.coloured;
        st.range = out.range;
        showResult();
        for (const auto& w : st.result->warnings)
          wizard_->context().log->warning(QString::fromStdString(w));
      });
}

void HausdorffResultPage::showResult() {
  const auto& s = wizard_->state();
  if (!s.result) return;
  const auto& r = *s.result;
  const double k = s.to_mm;
  const QLocale loc = locale();
  view_->setOverlayMesh(QStringLiteral("distances"), s.coloured, Qt::white, 1.0, true);
  view_->resetCamera();
  // One axis for the bar, the histogram and the summary: the same maximum,
  // unit and decimals everywhere.
  bar_->setRange(s.range.lo * k, s.range.hi * k);
  const DistanceAxis& axis = bar_->axis();
  const auto& h = r.a_to_b.histogram;
  histogram_->setData(h.counts, h.lower * k, h.bin_width * k, axis);

  // The table's unit follows its largest figure (Hausdorff is the largest;
  // over every point it is at least the samples').
  table_axis_ = DistanceAxis::forValue(std::max(r.hausdorff, exactHausdorff(s)) * k);
  const QString u = table_axis_.unit();
  table_->setRowCount(0);
  table_->setHorizontalHeaderLabels({tr("Direction"), tr("Min (%1)").arg(u), tr("Max (%1)").arg(u),
                                     tr("Mean (%1)").arg(u), tr("RMS (%1)").arg(u)});
  auto num = [&](double v_mm) {
    auto* item = new QTableWidgetItem(table_axis_.number(v_mm, loc));
    item->setData(Qt::UserRole, v_mm);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
  };
  auto addRow = [&](const QString& name, const compare::DistanceStats& d) {
    const int row = table_->rowCount();
    table_->insertRow(row);
    table_->setItem(row, 0, new QTableWidgetItem(name));
    table_->setItem(row, 1, num(d.min * k));
    table_->setItem(row, 2, num(d.max * k));
    table_->setItem(row, 3, num(d.mean * k));
    table_->setItem(row, 4, num(d.rms * k));
  };
  addRow(tr("%1 → %2").arg(s.a_name, s.b_name), r.a_to_b.stats);
  if (s.distance.both_directions) addRow(tr("%1 → %2").arg(s.b_name, s.a_name), r.b_to_a.stats);
  const int row = table_->rowCount();
  table_->insertRow(row);
  auto* hn = new QTableWidgetItem(tr("Hausdorff distance"));
  QFont bold = hn->font();
  bold.setBold(true);
  hn->setFont(bold);
  table_->setItem(row, 0, hn);
  auto* hv = num(r.hausdorff * k);
  hv->setFont(bold);
  table_->setItem(row, 2, hv);
  // The paper also gives it relative to the bust's size: % of A's diagonal,
  // with three significant digits however small.
  const double pct = r.bbox_diagonal_a > 0 ? 100.0 * r.hausdorff / r.bbox_diagonal_a : 0.0;
  // Three significant digits down to 0.001 %; below that the percentage adds
  // nothing to the distance shown above it.
  const bool tiny = pct < 0.001;
  const int pctDecimals =
      tiny ? 3 : std::clamp(2 - static_cast<int>(std::floor(std::log10(pct))), 1, 5);
  table_->insertRow(row + 1);
  table_->setItem(row + 1, 0, new QTableWidgetItem(tr("Hausdorff, % of A's diagonal")));
  auto* pv = new QTableWidgetItem(tiny ? tr("< %1 %").arg(loc.toString(0.001, 'f', 3))
                                       : tr("%1 %").arg(loc.toString(pct, 'f', pctDecimals)));
  pv->setData(Qt::UserRole, pct);
  pv->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  table_->setItem(row + 1, 2, pv);
  if (const double exact = exactHausdorff(s); exact >= 0) {
    // The sampled figures above are MeshLab's; this one is the farthest
    // point itself, which a researcher quoting a maximum needs.
    table_->insertRow(row + 2);
    auto* en = new QTableWidgetItem(tr("Hausdorff, every point (to 0.01 mm)"));
    en->setToolTip(
        tr("The largest distance over every point of the surfaces, searched to "
           "0.01 mm. The samples' maximum above can only fall short of it."));
    table_->setItem(row + 2, 0, en);
    table_->setItem(row + 2, 2, num(exact * k));
  }
  table_->resizeColumnToContents(0);
  fitTableHeight();

  QString summary =
      tr("%1 samples on A, %2 on B; %3 ignored. Colour range %4 to %5.")
          .arg(loc.toString(qulonglong(r.a_to_b.stats.samples)),
               loc.toString(qulonglong(r.b_to_a.stats.samples)),
               loc.toString(qulonglong(r.a_to_b.stats.ignored + r.b_to_a.stats.ignored)),
               axis.text(axis.lo_mm, loc), axis.text(axis.hi_mm, loc));
  // Two strings for the two English forms (no translator picks them in English).
  if (const int beyond = int(histogram_->beyondAxis()); beyond > 0)
    summary +=
        QLatin1Char(' ') +
        (beyond == 1 ? tr("%n sample beyond the colour range (the last bar).", nullptr, beyond)
                     : tr("%n samples beyond the colour range (the last bar).", nullptr, beyond));
  status_->setText(summary);
  export_->setEnabled(true);
}

void HausdorffResultPage::fitTableHeight() {
  // The table is as tall as its rows, so that the histogram gets the rest.
  int h = table_->horizontalHeader()->height() + 2 * table_->frameWidth();
  for (int row = 0; row < table_->rowCount(); ++row)
    h += table_->rowHeight(row);
  table_->setFixedHeight(h);
}

bool HausdorffResultPage::exportReport(const QString& path) {
  const auto& s = wizard_->state();
  if (!s.result) return false;
  const auto& r = *s.result;
  const double k = s.to_mm;
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
    wizard_->context().log->error([path, why = file.errorString()] {
      return tr("%1: cannot be written (%2)").arg(path, why);
    });
    return false;
  }
  auto stats = [k](const compare::DistanceStats& d) {
    return QJsonObject{{QStringLiteral("samples"), qint64(d.samples)},
                       {QStringLiteral("ignored"), qint64(d.ignored)},
                       {QStringLiteral("min_mm"), d.min * k},
                       {QStringLiteral("max_mm"), d.max * k},
                       {QStringLiteral("mean_mm"), d.mean * k},
                       {QStringLiteral("rms_mm"), d.rms * k}};
  };
  if (QFileInfo(path).suffix().toLower() == QLatin1String("json")) {
    QJsonObject o;
    o[QStringLiteral("mesh")] = s.a_name;
    o[QStringLiteral("reference")] = s.b_name;
    o[QStringLiteral("sampling")] =
        QString::fromLatin1(compare::samplingName(s.distance.sampling.method));
    o[QStringLiteral("a_to_b")] = stats(r.a_to_b.stats);
    if (s.distance.both_directions) o[QStringLiteral("b_to_a")] = stats(r.b_to_a.stats);
    o[QStringLiteral("hausdorff_mm")] = r.hausdorff * k;
    if (const double exact = exactHausdorff(s); exact >= 0)
      o[QStringLiteral("hausdorff_every_point_mm")] = exact * k;
    o[QStringLiteral("bbox_diagonal_a_mm")] = r.bbox_diagonal_a * k;
    o[QStringLiteral("bbox_diagonal_b_mm")] = r.bbox_diagonal_b * k;
    if (s.alignment) {
      const auto& t = s.alignment->transform;
      QJsonArray m;
      const Eigen::Matrix4d M = t.matrix();
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          m.append(M(i, j));
      o[QStringLiteral("alignment")] = QJsonObject{
          {QStringLiteral("coarse"), QString::fromStdString(s.alignment->coarse)},
          {QStringLiteral("iterations"), s.alignment->iterations},
          {QStringLiteral("converged"), s.alignment->converged},
          {QStringLiteral("rms_point_to_plane_mm"), s.alignment->rms_point_to_plane * k},
          {QStringLiteral("matrix_row_major"), m}};
    }
    QJsonArray counts;
    for (auto c : r.a_to_b.histogram.counts)
      counts.append(qint64(c));
    o[QStringLiteral("histogram_a_to_b")] =
        QJsonObject{{QStringLiteral("lower_mm"), r.a_to_b.histogram.lower * k},
                    {QStringLiteral("bin_width_mm"), r.a_to_b.histogram.bin_width * k},
                    {QStringLiteral("counts"), counts}};
    file.write(QJsonDocument(o).toJson());
  } else {
    QTextStream out(&file);
    out << "direction,samples,min_mm,max_mm,mean_mm,rms_mm\n";
    auto line = [&](const QString& name, const compare::DistanceStats& d) {
      out << name << ',' << d.samples << ',' << QString::number(d.min * k, 'f', 6) << ','
          << QString::number(d.max * k, 'f', 6) << ',' << QString::number(d.mean * k, 'f', 6) << ','
          << QString::number(d.rms * k, 'f', 6) << '\n';
    };
    line(QStringLiteral("A->B"), r.a_to_b.stats);
    if (s.distance.both_directions) line(QStringLiteral("B->A"), r.b_to_a.stats);
    out << "hausdorff,," << QString::number(r.hausdorff * k, 'f', 6) << ",,,\n";
    if (const double exact = exactHausdorff(s); exact >= 0)
      out << "hausdorff_every_point,," << QString::number(exact * k, 'f', 6) << ",,,\n";
  }
  wizard_->context().log->info([path] { return tr("Comparison report written to %1").arg(path); });
  return true;
}

}  // namespace headscan::studio
