#include "widgets/wizards/head_crop_edit_page.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QUndoCommand>
#include <QVBoxLayout>

#include "engine/core/error.h"
#include "widgets/log_widget.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/view3d.h"

namespace headscan::studio {

namespace {
/// One edit of the selection; successive changes of one spin box merge.
class AdjustCropCommand : public QUndoCommand {
 public:
  AdjustCropCommand(HeadCropEditPage* page, CropAdjustment before, CropAdjustment after, int field,
                    const QString& text)
      : QUndoCommand(text), page_(page), before_(before), after_(after), field_(field) {}
  void redo() override { page_->apply(after_); }
  void undo() override { page_->apply(before_); }
  int id() const override { return 2001; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const AdjustCropCommand*>(other);
    if (o->field_ != field_ || field_ < 0) return false;
    after_ = o->after_;
    return true;
  }

 private:
  HeadCropEditPage* page_;
  CropAdjustment before_, after_;
  int field_;
};

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, double step, int decimals,
                     const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  return s;
}
}  // namespace

HeadCropEditPage::HeadCropEditPage(HeadCropWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Adjust the selection"));
  setSubTitle(
      tr("The kept part is in colour, the rest is faded. Move the plane or the prism; the crop "
         "follows."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QHBoxLayout(this);
  view_ = new View3D(this);
  view_->setObjectName(QStringLiteral("cropView"));
  layout->addWidget(view_, 1);
  auto* side = new QVBoxLayout();
  auto* planeBox = new QGroupBox(tr("Plane"), this);
  auto* pf = new QFormLayout(planeBox);
  const QString mm = tr(" mm"), deg = tr(" °");
  height_ = spin(planeBox, -300, 300, 1, 1, mm);
  height_->setObjectName(QStringLiteral("planeHeight"));
  tilt_x_ = spin(planeBox, -45, 45, 0.5, 1, deg);
  tilt_y_ = spin(planeBox, -45, 45, 0.5, 1, deg);
  pf->addRow(tr("Height along the normal:"), height_);
  pf->addRow(tr("Tilt about x:"), tilt_x_);
  pf->addRow(tr("Tilt about y:"), tilt_y_);
  side->addWidget(planeBox);
  auto* prismBox = new QGroupBox(tr("Prism"), this);
  auto* rf = new QFormLayout(prismBox);
  bottom_ = spin(prismBox, -500, 500, 5, 0, mm);
  top_ = spin(prismBox, -500, 500, 5, 0, mm);
  scale_ = spin(prismBox, 10, 300, 5, 0, tr(" %"));
  scale_->setValue(100);
  shift_x_ = spin(prismBox, -500, 500, 5, 0, mm);
  shift_y_ = spin(prismBox, -500, 500, 5, 0, mm);
  rf->addRow(tr("Bottom (offset):"), bottom_);
  rf->addRow(tr("Top:"), top_);
  rf->addRow(tr("Polygon size:"), scale_);
  rf->addRow(tr("Polygon shift x:"), shift_x_);
  rf->addRow(tr("Polygon shift y:"), shift_y_);
  side->addWidget(prismBox);
  auto* buttons = new QHBoxLayout();
  auto* undo = new QPushButton(tr("Undo"), this);
  auto* redo = new QPushButton(tr("Redo"), this);
  auto* reset = new QPushButton(tr("Reset"), this);
  undo->setObjectName(QStringLiteral("cropUndo"));
  reset->setObjectName(QStringLiteral("cropReset"));
  buttons->addWidget(undo);
  buttons->addWidget(redo);
  buttons->addWidget(reset);
  side->addLayout(buttons);
  plane_frame_ = new QCheckBox(tr("Result in the plane frame (z up, plane at z = 0)"), this);
  plane_frame_->setChecked(true);
  side->addWidget(plane_frame_);
  report_ = new QLabel(this);
  report_->setWordWrap(true);
  report_->setMinimumWidth(300);
  side->addWidget(report_);
  side->addWidget(new TaskStatus(tasks_, this));
  side->addStretch(1);
  layout->addLayout(side);

  QUndoStack* edits = wizard_->edits();
  connect(undo, &QPushButton::clicked, edits, &QUndoStack::undo);
  connect(redo, &QPushButton::clicked, edits, &QUndoStack::redo);
  connect(edits, &QUndoStack::canUndoChanged, undo, &QPushButton::setEnabled);
  connect(edits, &QUndoStack::canRedoChanged, redo, &QPushButton::setEnabled);
  undo->setEnabled(false);
  redo->setEnabled(false);
  connect(reset, &QPushButton::clicked, this, &HeadCropEditPage::reset);
  connect(plane_frame_, &QCheckBox::toggled, this, [this] { recrop(); });
  QDoubleSpinBox* spins[] = {height_, tilt_x_, tilt_y_, bottom_, top_, scale_, shift_x_, shift_y_};
  for (int field = 0; field < 8; ++field) {
    connect(spins[field], qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, field] {
      if (syncing_) return;
      CropAdjustment a;
      a.plane_height_mm = height_->value();
      a.tilt_x_deg = tilt_x_->value();
      a.tilt_y_deg = tilt_y_->value();
      a.bottom_mm = bottom_->value();
      a.top_mm = top_->value();
      a.polygon_scale = scale_->value() / 100.0;
      a.shift_x_mm = shift_x_->value();
      a.shift_y_mm = shift_y_->value();
      edit(a, field);
    });
  }
  connect(tasks_, &TaskRunner::failed, this, [this](const QString&, const QString& m) {
    report_->setText(tr("Nothing to keep: %1").arg(m));
    wizard_->state().cropped.reset();
    view_->removeOverlay(QStringLiteral("kept"));
    view_->render();
  });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    if (dirty_) recrop();
    emit completeChanged();
  });
}

bool HeadCropEditPage::planeFrame() const {
  return plane_frame_->isChecked();
}

void HeadCropEditPage::initializePage() {
  auto& s = wizard_->state();
  view_->clearOverlays();
  view_->setOverlayMesh(QStringLiteral("rest"), s.mesh, QColor(150, 150, 160), 0.18);
  syncSpins();
  recrop();
  view_->setStandardView(StandardView::Front);  // selection works z up
}

void HeadCropEditPage::cleanupPage() {
  tasks_->cancel();
}

bool HeadCropEditPage::isComplete() const {
  return !tasks_->busy() && !dirty_ && wizard_->state().cropped != nullptr;
}

void HeadCropEditPage::edit(const CropAdjustment& adjustment, int field) {
  const CropAdjustment before = wizard_->state().adjustment;
  if (before == adjustment) return;
  wizard_->edits()->push(
      new AdjustCropCommand(this, before, adjustment, field, tr("Adjust the selection")));
}

void HeadCropEditPage::reset() {
  const CropAdjustment before = wizard_->state().adjustment;
  if (before == CropAdjustment{}) return;
  wizard_->edits()->push(
      new AdjustCropCommand(this, before, CropAdjustment{}, -1, tr("Reset the selection")));
}

void HeadCropEditPage::apply(const CropAdjustment& adjustment) {
  wizard_->state().adjustment = adjustment;
  syncSpins();
  recrop();
}

void HeadCropEditPage::syncSpins() {
  const auto& a = wizard_->state().adjustment;
  syncing_ = true;
  height_->setValue(a.plane_height_mm);
  tilt_x_->setValue(a.tilt_x_deg);
  tilt_y_->setValue(a.tilt_y_deg);
  bottom_->setValue(a.bottom_mm);
  top_->setValue(a.top_mm);
  scale_->setValue(a.polygon_scale * 100.0);
  shift_x_->setValue(a.shift_x_mm);
  shift_y_->setValue(a.shift_y_mm);
  syncing_ = false;
}

void HeadCropEditPage::recrop() {
  auto& s = wizard_->state();
  if (!s.automatic || !s.mesh) return;
  if (tasks_->busy()) {
    dirty_ = true;  // applied when the running crop ends
    emit completeChanged();
    return;
  }
  dirty_ = false;
  const Selection sel = adjustedSelection(*s.automatic, s.adjustment);
  showSelection();
  auto mesh = s.mesh;
  const SelectionParams params = s.params;
  struct Out {
    std::shared_ptr<TriangleMesh> world, plane;
    CropReport report;
  };
  tasks_->run<Out>(
      tr("Cropping"),
      [mesh, sel, params](const Progress& p) {
        Out out;
        const std::string why = sel.validate();
        if (!why.empty()) throw InputError(std::string("selection"), why);
        out.world =
            std::make_shared<TriangleMesh>(cropMesh(*mesh, sel, params, false, &out.report));
        p.checkCancelled();
        out.plane = std::make_shared<TriangleMesh>(*out.world);
        const Eigen::Isometry3d T = sel.planeFromWorld();
        out.plane->transform(T.linear(), T.translation());
        return out;
      },
      [this](Out& out) {
        auto& st = wizard_->state();
        st.report = out.report;
        st.cropped = planeFrame() ? std::shared_ptr<const TriangleMesh>(out.plane) : out.world;
        plane_frame_mesh_ = out.plane;
        view_->setOverlayMesh(QStringLiteral("kept"), out.world, QColor(225, 185, 150));
        view_->render();
        report_->setText(tr("Kept %1 of %2 triangles (%3 in the prism, %4 pieces); area %5 cm².")
                             .arg(out.report.faces_kept)
                             .arg(st.mesh->faces.size())
                             .arg(out.report.faces_in_prism)
                             .arg(out.report.components_in_prism)
                             .arg(out.report.area_kept * 1e4, 0, 'f', 1));
      });
}

void HeadCropEditPage::showSelection() {
  const auto& s = wizard_->state();
  const Selection sel = adjustedSelection(*s.automatic, s.adjustment);
  const Eigen::Isometry3d W = sel.worldFromPlane();
  // The plane: a square round the polygon's box, a little larger.
  Eigen::Vector2d lo = sel.polygon.front(), hi = lo;
  for (const auto& p : sel.polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d c = 0.5 * (lo + hi), h = 0.6 * (hi - lo);
  auto quad = std::make_shared<TriangleMesh>();
  for (const auto& corner : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1),
                             Eigen::Vector2d(-1, 1)}) {
    const Eigen::Vector2d q = c + corner.cwiseProduct(h);
    quad->vertices.push_back((W * Eigen::Vector3d(q.x(), q.y(), 0)).cast<float>());
  }
  quad->faces = {Vec3i(0, 1, 2), Vec3i(0, 2, 3)};
  view_->setOverlayMesh(QStringLiteral("plane"), quad, QColor(70, 140, 230), 0.35);
  std::vector<std::pair<Vec3d, Vec3d>> lines;
  const std::size_t n = sel.polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = sel.polygon[i];
    const auto& b = sel.polygon[(i + 1) % n];
    for (double z : {sel.bottom_m, sel.top_m})
      lines.emplace_back(W * Eigen::Vector3d(a.x(), a.y(), z),
                         W * Eigen::Vector3d(b.x(), b.y(), z));
    lines.emplace_back(W * Eigen::Vector3d(a.x(), a.y(), sel.bottom_m),
                       W * Eigen::Vector3d(a.x(), a.y(), sel.top_m));
  }
  view_->setOverlayLines(QStringLiteral("prism"), lines, QColor(255, 200, 60), 2.0);
  view_->render();
}

}  // namespace headscan::studio
