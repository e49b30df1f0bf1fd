#include "widgets/wizards/head_crop_source_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QRadioButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/error.h"
#include "engine/session/session.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/wizards/head_crop_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

namespace {

/// Camera poses of a loop round the mesh's vertical axis (z up), `height_m`
/// above its top, looking at the upper part: what the robot would have
/// driven round a mesh that has no session.
std::vector<Pose> assumedLoop(const TriangleMesh& mesh, double radius_m, double height_m) {
  const AxisBox box = mesh.bounds();
  const Eigen::Vector3d centre = box.center();
  std::vector<Pose> poses;
  for (int i = 0; i < 36; ++i) {
    const double a = 2 * M_PI * i / 36;
    const Eigen::Vector3d eye(centre.x() + radius_m * std::cos(a),
                              centre.y() + radius_m * std::sin(a), box.max.z() + height_m);
    poses.push_back(lookAt(eye, Eigen::Vector3d(centre.x(), centre.y(), box.max.z() - 0.1)));
  }
  return poses;
}
}  // namespace

HeadCropSourcePage::HeadCropSourcePage(HeadCropWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Reconstruction and algorithm"));
  setSubTitle(
      tr("The selection finds the support plane (a table) or the crown (a seated person) and keeps "
         "the prism above or below it."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QVBoxLayout(this);
  auto* box = new QGroupBox(tr("Input"), this);
  auto* form = new QFormLayout(box);
  mesh_ = new QComboBox(box);
  mesh_->setObjectName(QStringLiteral("cropMesh"));
  poses_ = new QComboBox(box);
  poses_->setObjectName(QStringLiteral("cropPoses"));
  loop_height_ = new QDoubleSpinBox(box);
  loop_height_->setRange(-1.0, 2.0);
  loop_height_->setDecimals(2);
  loop_height_->setSingleStep(0.05);
  loop_height_->setValue(0.10);
  loop_height_->setSuffix(tr(" m"));
  form->addRow(tr("Mesh to crop:"), mesh_);
  form->addRow(tr("Camera poses:"), poses_);
  form->addRow(tr("Assumed camera height above the mesh's top:"), loop_height_);
  layout->addWidget(box);

  auto* algo = new QGroupBox(tr("Algorithm"), this);
  auto* al = new QFormLayout(algo);
  table_ =
      new QRadioButton(tr("Head model on a table (Algorithm 1: support plane and prism)"), algo);
  seated_ = new QRadioButton(tr("Seated person (Algorithm 2: crown plane and bust depth)"), algo);
  table_->setChecked(true);
  offset_ = new QDoubleSpinBox(algo);
  offset_->setRange(50, 1000);
  offset_->setDecimals(0);
  offset_->setSingleStep(10);
  offset_->setValue(SelectionParams{}.offset_head_m * 1000);
  offset_->setSuffix(tr(" mm"));
  al->addRow(table_);
  al->addRow(seated_);
  al->addRow(tr("Bust depth below the crown:"), offset_);
  offset_->setToolTip(tr("How far down from the crown the seated person's bust is kept"));
  // Only Algorithm 2 has a bust depth.
  offset_->setEnabled(false);
  if (QWidget* label = al->labelForField(offset_)) label->setEnabled(false);
  layout->addWidget(algo);
  alignFormLabels({form, al});
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addWidget(new TaskStatus(tasks_, this));
  layout->addStretch(1);

  auto changed = [this] {
    selected_ = false;
    wizard_->state().automatic.reset();
    emit completeChanged();
  };
  connect(mesh_, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
  connect(poses_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, changed] {
    loop_height_->setEnabled(poses_->currentData().toInt() == 0);
    changed();
  });
  connect(table_, &QRadioButton::toggled, this, changed);
  connect(seated_, &QRadioButton::toggled, this, [this, al](bool seated) {
    offset_->setEnabled(seated);
    if (QWidget* label = al->labelForField(offset_)) label->setEnabled(seated);
  });
  connect(offset_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
  connect(loop_height_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
  connect(tasks_, &TaskRunner::failed, this, [this](const QString&, const QString& m) {
    status_->setText(tr("The automatic selection failed: %1").arg(m));
    wizard_->context().log->error(m);
  });
  connect(tasks_, &TaskRunner::cancelled, this, [this] { status_->setText(tr("Cancelled.")); });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    emit completeChanged();
    if (selected_) wizard_->next();
  });
}

void HeadCropSourcePage::setSeated(bool seated) {
  (seated ? seated_ : table_)->setChecked(true);
}

void HeadCropSourcePage::initializePage() {
  fill();
}

void HeadCropSourcePage::fill() {
  const Document* doc = wizard_->context().document;
  mesh_->clear();
  poses_->clear();
  poses_->addItem(tr("Assumed: a 1 m circle round the mesh"), 0);
  for (int row = 0; row < doc->count(); ++row) {
    const Layer& l = doc->at(row);
    if (l.mesh && !l.mesh->empty()) mesh_->addItem(l.name, l.id);
    if (l.kind == LayerKind::Session) poses_->addItem(tr("Session %1").arg(l.name), l.id);
  }
  const int i = mesh_->findData(doc->currentLayer());
  if (i >= 0) mesh_->setCurrentIndex(i);
  if (poses_->count() > 1) poses_->setCurrentIndex(1);
}

bool HeadCropSourcePage::isComplete() const {
  return !tasks_->busy() && mesh_->currentIndex() >= 0;
}

bool HeadCropSourcePage::validatePage() {
  if (selected_) return true;
  if (tasks_->busy()) return false;
  auto& s = wizard_->state();
  const Document* doc = wizard_->context().document;
  const Layer* l = doc->find(mesh_->currentData().toInt());
  if (!l || !l->mesh) return false;
  s.layer = l->id;
  s.name = l->name;
  s.mesh = l->mesh;
  s.mode = seated_->isChecked() ? SelectionMode::Seated : SelectionMode::Table;
  s.params = SelectionParams{};
  s.params.offset_head_m = offset_->value() / 1000.0;
  s.adjustment = {};
  wizard_->edits()->clear();
  const Layer* session = doc->find(poses_->currentData().toInt());
  s.session_dir = session ? session->source : QString();
  auto mesh = s.mesh;
  const QString dir = s.session_dir;
  const double height = loop_height_->value();
  const SelectionMode mode = s.mode;
  const SelectionParams params = s.params;
  struct Out {
    std::vector<Pose> poses;
    Selection selection;
  };
  status_->setText(tr("Finding the selection…"));
  tasks_->run<Out>(
      tr("Automatic selection"),
      [mesh, dir, height, mode, params](const Progress& p) {
        Out out;
        if (!dir.isEmpty()) {
          const Session session = Session::open(dir.toStdString());
          const auto& poses = session.estimatedPoses().empty() ? session.groundTruthPoses()
                                                               : session.estimatedPoses();
          for (const auto& [i, pose] : poses)
            out.poses.push_back(pose);
          if (out.poses.empty())
            throw InputError(dir.toStdString(), "the session has no camera poses");
        } else {
          out.poses = assumedLoop(*mesh, 1.0, height);
        }
        out.selection = selectOnMesh(*mesh, out.poses, mode, params, p);
        return out;
      },
      [this](Out& out) {
        auto& st = wizard_->state();
        st.poses = std::move(out.poses);
        st.automatic = out.selection;
        selected_ = true;
        status_->setText(
            tr("Selection found (%1 support points).").arg(out.selection.support_points));
      });
  emit completeChanged();
  return false;  // Next again when the worker is done (finished() calls it)
}

}  // namespace headscan::studio
