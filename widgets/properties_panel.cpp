#include "widgets/properties_panel.h"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "widgets/document.h"

namespace headscan::studio {

namespace {

/// A box's three sides with one unit: millimetres for metre layers.
QString boxSize(const Vec3d& s, const QString& units) {
  const QLocale locale;
  if (units == QLatin1String("m"))
    return PropertiesPanel::tr("%1 × %2 × %3 mm")
        .arg(locale.toString(s.x() * 1000.0, 'f', 1), locale.toString(s.y() * 1000.0, 'f', 1),
             locale.toString(s.z() * 1000.0, 'f', 1));
  return QStringLiteral("%1 × %2 × %3 %4")
      .arg(locale.toString(s.x(), 'g', 5), locale.toString(s.y(), 'g', 5),
           locale.toString(s.z(), 'g', 5), units);
}
}  // namespace

PropertiesPanel::PropertiesPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* outer = new QVBoxLayout(this);
  empty_ = new QLabel(tr("No layer selected."), this);
  empty_->setWordWrap(true);
  outer->addWidget(empty_);
  form_ = new QFormLayout();
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form_->setLabelAlignment(Qt::AlignLeft);
  outer->addLayout(form_);
  colour_ = new QPushButton(tr("Colour…"), this);
  colour_->setObjectName(QStringLiteral("layerColour"));
  outer->addWidget(colour_);
  outer->addStretch(1);
  connect(colour_, &QPushButton::clicked, this, [this] {
    if (shown_) emit colourRequested(shown_);
  });
  connect(doc, &Document::currentLayerChanged, this, &PropertiesPanel::showLayer);
  connect(doc, &Document::layerChanged, this, [this](int id, int) {
    if (id == shown_) showLayer(id);
  });
  connect(&stats_, &QFutureWatcher<MeshStats>::finished, this, [this] {
    const Layer* l = doc_ ? doc_->find(shown_) : nullptr;
    if (!l || l->mesh != stats_mesh_) return;  // a newer layer is shown
    const MeshStats s = stats_.result();
    setRow(QStringLiteral("area"), tr("Area"),
           l->units == QLatin1String("m")
               ? tr("%1 cm²").arg(QLocale().toString(s.area * 1e4, 'f', 1))
               : QLocale().toString(s.area, 'g', 5));
    // The enclosed volume is only defined for a closed surface.
    setRow(QStringLiteral("volume"), tr("Volume"),
           !s.watertight ? tr("not closed")
           : l->units == QLatin1String("m")
               ? tr("%1 cm³").arg(QLocale().toString(s.volume * 1e6, 'f', 1))
               : QLocale().toString(s.volume, 'g', 5));
    setRow(QStringLiteral("components"), tr("Components"),
           QLocale().toString(qulonglong(s.components)));
    setRow(QStringLiteral("watertight"), tr("Watertight"), s.watertight ? tr("yes") : tr("no"));
    setRow(QStringLiteral("boundary"), tr("Boundary edges"),
           QLocale().toString(qulonglong(s.boundary_edges)));
    emit statsReady();
  });
  stats_delay_.setSingleShot(true);
  stats_delay_.setInterval(400);
  connect(&stats_delay_, &QTimer::timeout, this, [this] {
    const Layer* l = doc_ ? doc_->find(shown_) : nullptr;
    if (!l || !l->mesh || l->mesh != stats_mesh_) return;
    auto mesh = l->mesh;
    stats_.setFuture(QtConcurrent::run([mesh] { return computeMeshStats(*mesh); }));
  });
  showLayer(doc->currentLayer());
}

void PropertiesPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    empty_->setText(tr("No layer selected."));
    colour_->setText(tr("Colour…"));
    showLayer(shown_);
  }
  QWidget::changeEvent(event);
}

QString PropertiesPanel::value(const QString& key) const {
  auto it = rows_.find(key);
  return it == rows_.end() ? QString() : it->second.second->text();
}

void PropertiesPanel::clearRows() {
  while (form_->rowCount() > 0)
    form_->removeRow(0);
  rows_.clear();
}

void PropertiesPanel::setRow(const QString& key, const QString& label, const QString& text) {
  if (auto it = rows_.find(key); it != rows_.end()) {
    it->second.second->setText(text);
    return;
  }
  auto* l = new QLabel(label, this);
  auto* v = new QLabel(text, this);
  v->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->setWordWrap(true);
  form_->addRow(l, v);
  rows_[key] = {l, v};
}

void PropertiesPanel::showLayer(int id) {
  shown_ = id;
  clearRows();
  const Layer* l = doc_ ? doc_->find(id) : nullptr;
  empty_->setVisible(!l);
  colour_->setVisible(l != nullptr);
  if (!l) return;
  setRow(QStringLiteral("name"), tr("Name"), l->name);
  setRow(QStringLiteral("kind"), tr("Kind"), layerKindName(l->kind));
  if (!l->source.isEmpty()) setRow(QStringLiteral("source"), tr("Source"), l->source);
  setRow(QStringLiteral("units"), tr("Units"),
         l->units == QLatin1String("m") ? tr("metres") : l->units);
  AxisBox box;
  if (l->mesh) {
    setRow(QStringLiteral("vertices"), tr("Vertices"),
           QLocale().toString(qulonglong(l->mesh->vertices.size())));
    setRow(QStringLiteral("faces"), tr("Triangles"),
           QLocale().toString(qulonglong(l->mesh->faces.size())));
    box = l->mesh->bounds();
  } else if (l->cloud) {
    setRow(QStringLiteral("points"), tr("Points"),
           QLocale().toString(qulonglong(l->cloud->points.size())));
    box = l->cloud->bounds();
  }
  if (!box.empty()) {
    const Vec3d s = box.size();
    // One unit for the three sides ("200.0 × 50.0 × 100.0 mm"): short
    // enough for the dock at 1280x800, where three units did not fit.
    setRow(QStringLiteral("size"), tr("Size (x × y × z)"), boxSize(s, l->units));
  }
  if (const auto& c = l->comparison) {
    setRow(QStringLiteral("reference"), tr("Reference"), c->reference);
    setRow(QStringLiteral("hausdorff"), tr("Hausdorff distance"),
           tr("%1 mm").arg(QLocale().toString(c->hausdorff_mm, 'f', 3)));
    if (c->hausdorff_every_point_mm >= 0)
      setRow(QStringLiteral("hausdorff_every_point"), tr("Hausdorff, every point"),
             tr("%1 mm").arg(QLocale().toString(c->hausdorff_every_point_mm, 'f', 3)));
    setRow(QStringLiteral("mean"), tr("Mean (A → B)"),
           tr("%1 mm").arg(QLocale().toString(c->a_to_b_mean_mm, 'f', 3)));
    setRow(QStringLiteral("rms"), tr("RMS (A → B)"),
           tr("%1 mm").arg(QLocale().toString(c->a_to_b_rms_mm, 'f', 3)));
  }
  if (l->mesh && !l->mesh->empty()) {
    setRow(QStringLiteral("watertight"), tr("Watertight"), tr("computing…"));
    stats_mesh_ = l->mesh;
    // Started a moment later, so that on start-up the statistics of the bust
    // do not take a processor from its first frame.
    stats_delay_.start();
  }
}

}  // namespace headscan::studio
