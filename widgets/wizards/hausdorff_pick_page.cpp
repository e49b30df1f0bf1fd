#include "widgets/wizards/hausdorff_pick_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <vector>

#include "widgets/document.h"
#include "widgets/file_formats.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/undo_commands.h"
#include "widgets/wizards/hausdorff_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

HausdorffPickPage::HausdorffPickPage(HausdorffWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Meshes to compare"));
  setSubTitle(
      tr("The distance is measured from the samples of the mesh (A) to the surface of the "
         "reference (B), "
         "and back."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QVBoxLayout(this);

  auto* meshes = new QGroupBox(tr("Meshes"), this);
  auto* form = new QFormLayout(meshes);
  a_ = new QComboBox(meshes);
  a_->setObjectName(QStringLiteral("meshA"));
  b_ = new QComboBox(meshes);
  b_->setObjectName(QStringLiteral("meshB"));
  a_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  b_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  auto* bRow = new QHBoxLayout();
  bRow->addWidget(b_, 1);
  auto* open = new QPushButton(tr("Open reference file…"), meshes);
  padButton(open);
  bRow->addWidget(open);
  form->addRow(tr("Mesh (A, sampled):"), a_);
  form->addRow(tr("Reference (B):"), bRow);
  units_ = new QComboBox(meshes);
  units_->setObjectName(QStringLiteral("units"));
  units_->addItem(tr("metres"), 1000.0);
  units_->addItem(tr("millimetres"), 1.0);
  units_->addItem(tr("centimetres"), 10.0);
  units_->addItem(tr("inches"), 25.4);
  form->addRow(tr("Coordinates are in:"), units_);
  layout->addWidget(meshes);

  auto* sampling = new QGroupBox(tr("Sampling (as MeshLab's Hausdorff filter)"), this);
  auto* sform = new QFormLayout(sampling);
  sampling_ = new QComboBox(sampling);
  sampling_->setObjectName(QStringLiteral("sampling"));
  sampling_->addItem(tr("Vertices"), QStringLiteral("vertex"));
  sampling_->addItem(tr("Faces (Monte Carlo)"), QStringLiteral("face"));
  sampling_->addItem(tr("Metro (vertices, edges and faces)"), QStringLiteral("metro"));
  sampling_->addItem(tr("Edges"), QStringLiteral("edge"));
  samples_ = new QSpinBox(sampling);
  samples_->setRange(0, 50'000'000);
  samples_->setSingleStep(10000);
  samples_->setSpecialValueText(tr("as many as A has vertices"));
  both_ = new QCheckBox(tr("Both directions (A → B and B → A)"), sampling);
  both_->setChecked(true);
  sform->addRow(tr("Samples on:"), sampling_);
  sform->addRow(tr("Number of samples:"), samples_);
  sform->addRow(QString(), both_);
  layout->addWidget(sampling);
  alignFormLabels({form, sform});

  note_ = new QLabel(this);
  note_->setWordWrap(true);
  layout->addWidget(note_);
  layout->addWidget(new TaskStatus(tasks_, this));
  layout->addStretch(1);

  connect(a_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    guessUnits();
    emit completeChanged();
  });
  connect(b_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { emit completeChanged(); });
  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open reference"), wizard_->context().settings->lastFolder(QStringLiteral("open")),
        openFilter());
    if (!path.isEmpty()) openReference(path);
  });
  connect(tasks_, &TaskRunner::failed, this,
          [this](const QString&, const QString& m) { wizard_->context().log->error(m); });
  connect(tasks_, &TaskRunner::finished, this, &QWizardPage::completeChanged);
  connect(wizard_->context().document, &Document::layerInserted, this, [this] { fillCombos(); });
  connect(wizard_->context().document, &Document::layerRemoved, this, [this] { fillCombos(); });
  fillCombos();
}

void HausdorffPickPage::fillCombos() {
  const Document* doc = wizard_->context().document;
  const int a = a_->currentData().toInt(), b = b_->currentData().toInt();
  for (QComboBox* c : {a_, b_}) {
    QSignalBlocker block(c);
    c->clear();
    for (int row = 0; row < doc->count(); ++row) {
      const Layer& l = doc->at(row);
      if (l.mesh && !l.mesh->empty()) c->addItem(l.name, l.id);
    }
  }
  // Defaults: the current layer is compared with the first other mesh.
  const int current = doc->currentLayer();
  auto select = [](QComboBox* c, int id) {
    const int i = c->findData(id);
    if (i >= 0) c->setCurrentIndex(i);
    return i >= 0;
  };
  if (!select(a_, a)) select(a_, current);
  if (!select(b_, b))
    for (int i = 0; i < b_->count(); ++i)
      if (b_->itemData(i).toInt() != a_->currentData().toInt()) {
        b_->setCurrentIndex(i);
        break;
      }
  guessUnits();
  emit completeChanged();
}

void HausdorffPickPage::guessUnits() {
  const Layer* l = wizard_->context().document->find(a_->currentData().toInt());
  if (!l || !l->mesh) return;
  // A head is about 0.25 m: a diagonal under 5 means metres, over 50 millimetres.
  const double d = l->mesh->bounds().diagonal();
  const double to_mm = l->units == QLatin1String("m") ? 1000.0
                       : d < 5.0                      ? 1000.0
                       : d > 50.0                     ? 1.0
                                                      : 10.0;
  units_->setCurrentIndex(std::max(0, units_->findData(to_mm)));
}

void HausdorffPickPage::initializePage() {
  fillCombos();
}

bool HausdorffPickPage::isComplete() const {
  if (tasks_->busy() || a_->currentIndex() < 0 || b_->currentIndex() < 0) return false;
  const bool same = a_->currentData() == b_->currentData();
  note_->setText(same ? tr("Choose two different meshes.") : QString());
  return !same;
}

bool HausdorffPickPage::validatePage() {
  const Document* doc = wizard_->context().document;
  const Layer* a = doc->find(a_->currentData().toInt());
  const Layer* b = doc->find(b_->currentData().toInt());
  if (!a || !b || !a->mesh || !b->mesh) return false;
  auto& s = wizard_->state();
  if (s.a != a->mesh || s.b != b->mesh) s.alignment.reset();
  s.a_layer = a->id;
  s.b_layer = b->id;
  s.a = a->mesh;
  s.b = b->mesh;
  s.a_name = a->name;
  s.b_name = b->name;
  s.to_mm = units_->currentData().toDouble();
  s.distance = compare::DistanceParams{};
  s.distance.sampling.method =
      compare::parseSampling(sampling_->currentData().toString().toStdString());
  s.distance.sampling.samples = static_cast<std::size_t>(samples_->value());
  s.distance.both_directions = both_->isChecked();
  s.result.reset();
  return true;
}

void HausdorffPickPage::openReference(const QString& path) {
  Document* doc = wizard_->context().document;
  tasks_->run<LoadedGeometry>(
      tr("Opening %1").arg(QFileInfo(path).fileName()),
      [path](const Progress& p) { return loadGeometry(path, p); },
      [this, doc, path](LoadedGeometry& g) {
        if (!g.mesh) {
          wizard_->context().log->error([path] {
            return tr("%1: a point cloud cannot be a reference; choose a mesh").arg(path);
          });
          return;
        }
        Layer layer;
        layer.name = QFileInfo(path).completeBaseName();
        layer.source = path;
        layer.units = tr("file units");
        layer.mesh = g.mesh;
        layer.colour = QColor(170, 170, 180);
        auto* cmd = new AddLayerCommand(doc, layer);
        doc->undoStack()->push(cmd);
        b_->setCurrentIndex(b_->findData(cmd->layerId()));
      });
}

}  // namespace headscan::studio
