#include "widgets/wizards/scale_setup_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <vector>

#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/view3d.h"
#include "widgets/wizards/scale_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

ScaleSetupPage::ScaleSetupPage(ScaleWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Printer and scale"));
  setSubTitle(
      tr("Choose the printer and how large the bust is printed. The box is the printer's build "
         "volume."));
  auto* layout = new QHBoxLayout(this);
  auto* side = new QVBoxLayout();
  auto* box = new QGroupBox(tr("Model and printer"), this);
  auto* form = new QFormLayout(box);
  mesh_ = new QComboBox(box);
  mesh_->setObjectName(QStringLiteral("scaleMesh"));
  units_ = new QComboBox(box);
  units_->addItem(tr("metres"), 1.0);
  units_->addItem(tr("millimetres"), 0.001);
  units_->addItem(tr("centimetres"), 0.01);
  printer_ = new QComboBox(box);
  printer_->setObjectName(QStringLiteral("printer"));
  form->addRow(tr("Model:"), mesh_);
  form->addRow(tr("Model units:"), units_);
  form->addRow(tr("Printer:"), printer_);
  side->addWidget(box);
  auto* sbox = new QGroupBox(tr("Scale"), this);
  auto* sf = new QFormLayout(sbox);
  mode_ = new QComboBox(sbox);
  mode_->setObjectName(QStringLiteral("scaleMode"));
  mode_->addItem(tr("Fit the build volume"), int(ScaleMode::Fit));
  mode_->addItem(tr("A given height"), int(ScaleMode::Height));
  mode_->addItem(tr("Life size"), int(ScaleMode::LifeSize));
  mode_->addItem(tr("The paper's rule (build volume / camera loop)"), int(ScaleMode::Paper));
  height_ = new QDoubleSpinBox(sbox);
  height_->setRange(5, 2000);
  height_->setValue(120);
  height_->setSuffix(tr(" mm"));
  margin_ = new QDoubleSpinBox(sbox);
  margin_->setRange(0, 200);
  margin_->setValue(ScaleParams{}.margin_mm);
  margin_->setSuffix(tr(" mm"));
  loop_ = new QDoubleSpinBox(sbox);
  loop_->setRange(0.1, 10);
  loop_->setDecimals(2);
  loop_->setValue(2.0);
  loop_->setSuffix(tr(" m"));
  sf->addRow(tr("Rule:"), mode_);
  sf->addRow(tr("Printed height:"), height_);
  sf->addRow(tr("Margin in the volume:"), margin_);
  // The paper names this d_loop (sf = l_vol / d_loop); the label says what it is.
  loop_->setToolTip(
      tr("The largest extent of the camera loop in x or y: the paper's rule scales by "
         "the printer's volume over it."));
  sf->addRow(tr("Camera loop extent:"), loop_);
  side->addWidget(sbox);
  auto* pbox = new QGroupBox(tr("Printable shell"), this);
  auto* pf = new QFormLayout(pbox);
  wall_ = new QDoubleSpinBox(pbox);
  wall_->setRange(0, 50);
  wall_->setDecimals(1);
  wall_->setSpecialValueText(tr("solid"));
  wall_->setSuffix(tr(" mm"));
  resolution_ = new QSpinBox(pbox);
  resolution_->setRange(16, 1024);
  resolution_->setValue(PrintableParams{}.resolution);
  pf->addRow(tr("Hollow, wall thickness:"), wall_);
  pf->addRow(tr("Grid resolution:"), resolution_);
  side->addWidget(pbox);
  alignFormLabels({form, sf, pf});
  size_ = new QLabel(this);
  size_->setObjectName(QStringLiteral("finalSize"));
  size_->setWordWrap(true);
  size_->setMinimumWidth(340);
  QFont f = size_->font();
  f.setPointSizeF(f.pointSizeF() * 1.15);
  f.setBold(true);
  size_->setFont(f);
  side->addWidget(size_);
  size_note_ = new QLabel(this);
  size_note_->setObjectName(QStringLiteral("sizeNote"));
  size_note_->setWordWrap(true);
  side->addWidget(size_note_);
  side->addStretch(1);
  layout->addLayout(side);
  view_ = new View3D(this);
  view_->setObjectName(QStringLiteral("bedView"));
  view_->setUnits(QStringLiteral("mm"));
  layout->addWidget(view_, 1);

  auto changed = [this] { update(); };
  for (QComboBox* c : {mesh_, units_, printer_, mode_})
    connect(c, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
  for (QDoubleSpinBox* s : {height_, margin_, loop_, wall_})
    connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
  connect(resolution_, qOverload<int>(&QSpinBox::valueChanged), this, changed);
}

void ScaleSetupPage::initializePage() {
  const Document* doc = wizard_->context().document;
  QSignalBlocker b1(mesh_), b2(printer_);
  mesh_->clear();
  for (int row = 0; row < doc->count(); ++row) {
    const Layer& l = doc->at(row);
    if (l.mesh && !l.mesh->empty()) mesh_->addItem(l.name, l.id);
  }
  const int i = mesh_->findData(doc->currentLayer());
  if (i >= 0) mesh_->setCurrentIndex(i);
  printer_->clear();
  try {
    profiles_ = listPrinterProfiles();
  } catch (const std::exception& e) {
    wizard_->context().log->error(QString::fromUtf8(e.what()));
    profiles_.clear();
  }
  for (std::size_t k = 0; k < profiles_.size(); ++k) {
    const auto& p = profiles_[k];
    const QLocale loc = locale();
    printer_->addItem(
        tr("%1 (%2 × %3 × %4 mm)")
            .arg(QString::fromStdString(p.name), loc.toString(p.build_volume_mm.x()),
                 loc.toString(p.build_volume_mm.y()), loc.toString(p.build_volume_mm.z())),
        int(k));
  }
  update();
  view_->setStandardView(StandardView::Front);  // the model stands on the bed, z up
}

void ScaleSetupPage::update() {
  ok_ = false;
  const Layer* l = wizard_->context().document->find(mesh_->currentData().toInt());
  const int p = printer_->currentData().toInt();
  const auto mode = static_cast<ScaleMode>(mode_->currentData().toInt());
  height_->setEnabled(mode == ScaleMode::Height);
  margin_->setEnabled(mode == ScaleMode::Fit);
  loop_->setEnabled(mode == ScaleMode::Paper);
  if (!l || !l->mesh || profiles_.empty() || p < 0 || p >= int(profiles_.size())) {
    size_->setText(tr("Choose a model and a printer."));
    size_note_->clear();
    emit completeChanged();
    return;
  }
  auto& s = wizard_->state();
  s.layer = l->id;
  s.name = l->name;
  s.mesh = l->mesh;
  s.printer = profiles_[std::size_t(p)];
  s.to_m = units_->currentData().toDouble();
  s.params = ScaleParams{};
  s.params.mode = mode;
  s.params.height_mm = height_->value();
  s.params.margin_mm = margin_->value();
  s.params.loop_extent_m = loop_->value();
  const Eigen::Vector3d size_m = l->mesh->bounds().size() * s.to_m;
  try {
    s.decision = chooseScale(size_m, s.printer, s.params);
  } catch (const std::exception& e) {
    size_->setText(QString::fromUtf8(e.what()));
    size_note_->clear();
    emit completeChanged();
    return;
  }
  ok_ = s.decision.fits;
  const Eigen::Vector3d v = s.printer.build_volume_mm;
  const QLocale loc = locale();
  const QString size = scaledSizeText(s.decision, loc);
  if (ok_) {
    // What page 2 builds differs from the scaled box in two known ways: the
    // base is cut flat (the shell is that much lower) and the surface is
    // rebuilt on a voxel grid (within a voxel elsewhere).
    s.wall_thickness_mm = wall_->value();
    s.resolution = resolution_->value();
    const PrintableParams pp = printableParams(s);
    const double voxel = s.decision.size_mm.maxCoeff() / pp.resolution;
    size_->setText(tr("Printed size (scaled model): %1").arg(size) + QLatin1Char('\n') +
                   scaleFactorText(s.decision, loc));
    size_note_->setText(
        tr("The printable shell of the next page is %1 mm lower (its base is cut flat) and "
           "within a voxel (%2 mm) of this size otherwise.")
            .arg(loc.toString(pp.base_cut, 'f', 1), loc.toString(voxel, 'f', 2)));
  } else {
    size_->setText(tr("Too large for this printer: %1").arg(size) + QLatin1Char('\n') +
                   scaleFactorText(s.decision, loc));
    size_note_->clear();
  }
  size_->setStyleSheet(ok_ ? QString() : QStringLiteral("color: #c0392b"));
  // The model at print size (mm) on the bed, and the build volume's edges.
  auto placed = std::make_shared<TriangleMesh>(
      placedOnBed(*l->mesh, s.decision.factor * s.to_m * 1000.0, s.decision.rotate_90));
  view_->setOverlayMesh(QStringLiteral("model"), placed,
                        ok_ ? QColor(120, 200, 160) : QColor(230, 110, 90));
  view_->setOverlayLines(QStringLiteral("volume"), buildVolumeEdges(v), QColor(80, 160, 255), 2.0);
  view_->render();
  emit completeChanged();
}

bool ScaleSetupPage::isComplete() const {
  return ok_;
}

bool ScaleSetupPage::validatePage() {
  auto& s = wizard_->state();
  s.wall_thickness_mm = wall_->value();
  s.resolution = resolution_->value();
  s.printable.reset();
  s.slice.reset();
  return ok_;
}

}  // namespace headscan::studio
