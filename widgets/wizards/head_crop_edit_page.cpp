#include "widgets/wizards/head_crop_edit_page.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QUndoCommand>
#include <QVBoxLayout>
#include <algorithm>
#include <vector>

#include "engine/core/error.h"
#include "widgets/log_widget.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/view3d.h"
#include "widgets/wizards/wizards.h"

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

/// The convex polygon `poly` clipped to the box [lo, hi] (Sutherland and
/// Hodgman 1974, one box side at a time); drawing only.
std::vector<Eigen::Vector2d> clipToBox(std::vector<Eigen::Vector2d> poly, const Eigen::Vector2d& lo,
                                       const Eigen::Vector2d& hi) {
  for (int side = 0; side < 4 && !poly.empty(); ++side) {
    const int axis = side % 2;
    const double limit = side < 2 ? lo[axis] : hi[axis];
    const double sign = side < 2 ? 1.0 : -1.0;  // inside: sign * (p - limit) >= 0
    auto inside = [&](const Eigen::Vector2d& p) { return sign * (p[axis] - limit) >= 0; };
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) {
        const double t = (limit - a[axis]) / (b[axis] - a[axis]);
        out.push_back(a + t * (b - a));
      }
    }
    poly = std::move(out);
  }
  return poly;
}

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
  bottom_ = spin(prismBox, -3000, 3000, 5, 1, mm);
  bottom_->setObjectName(QStringLiteral("prismBottom"));
  top_ = spin(prismBox, -3000, 3000, 5, 1, mm);
  top_->setObjectName(QStringLiteral("prismTop"));
  scale_ = spin(prismBox, 10, 300, 5, 0, tr(" %"));
  scale_->setValue(100);
  shift_x_ = spin(prismBox, -500, 500, 5, 0, mm);
  shift_y_ = spin(prismBox, -500, 500, 5, 0, mm);
  const QString above = tr("Height above the plane (below it when negative)");
  bottom_->setToolTip(above);
  top_->setToolTip(above);
  rf->addRow(tr("Bottom:"), bottom_);
  rf->addRow(tr("Top:"), top_);
  rf->addRow(tr("Polygon size:"), scale_);
  rf->addRow(tr("Polygon shift x:"), shift_x_);
  rf->addRow(tr("Polygon shift y:"), shift_y_);
  side->addWidget(prismBox);
  alignFormLabels({pf, rf});
  auto* buttons = new QHBoxLayout();
  auto* undo = new QPushButton(tr("Undo"), this);
  padButton(undo);
  auto* redo = new QPushButton(tr("Redo"), this);
  padButton(redo);
  auto* reset = new QPushButton(tr("Reset"), this);
  padButton(reset);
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
    connect(spins[field], qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, field](double v) {
              if (syncing_ || !wizard_->state().automatic) return;
              // Only the field that changed: the others keep their exact values
              // (the spin boxes round them).
              const Selection& automatic = *wizard_->state().automatic;
              CropAdjustment a = wizard_->state().adjustment;
              switch (field) {
                case 0:
                  a.plane_height_mm = v;
                  break;
                case 1:
                  a.tilt_x_deg = v;
                  break;
                case 2:
                  a.tilt_y_deg = v;
                  break;
                case 3:
                  a.bottom_mm = v - automatic.bottom_m * 1000.0;
                  break;
                case 4:
                  a.top_mm = v - automatic.top_m * 1000.0;
                  break;
                case 5:
                  a.polygon_scale = v / 100.0;
                  break;
                case 6:
                  a.shift_x_mm = v;
                  break;
                default:
                  a.shift_y_mm = v;
                  break;
              }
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
  have_footprint_ = false;
  kept_bounds_ = AxisBox{};
  frame_camera_ = true;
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
  const auto& automatic = wizard_->state().automatic;
  bottom_->setValue((automatic ? automatic->bottom_m * 1000.0 : 0.0) + a.bottom_mm);
  top_->setValue((automatic ? automatic->top_m * 1000.0 : 0.0) + a.top_mm);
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
        kept_bounds_ = out.world->bounds();
        const AxisBox foot = out.plane->bounds();
        if (!foot.empty()) {
          // A margin of a quarter of the part (at least 20 mm) round its footprint.
          const Eigen::Vector2d lo = foot.min.head<2>(), hi = foot.max.head<2>();
          const Eigen::Vector2d grow = (0.25 * (hi - lo)).cwiseMax(Eigen::Vector2d::Constant(0.02));
          footprint_lo_ = lo - grow;
          footprint_hi_ = hi + grow;
          // The same margin in height: the prism's walls are drawn that far
          // above and below the kept part, not to its real bottom and top,
          // which may lie far off (the seated bust depth is 300 mm).
          const double grow_z = std::max(0.25 * (foot.max.z() - foot.min.z()), 0.02);
          drawn_z_lo_ = foot.min.z() - grow_z;
          drawn_z_hi_ = foot.max.z() + grow_z;
          have_footprint_ = true;
        }
        view_->setOverlayMesh(QStringLiteral("kept"), out.world, QColor(225, 185, 150));
        showSelection();
        if (frame_camera_ && !kept_bounds_.empty()) {
          frame_camera_ = false;
          view_->frameBox(kept_bounds_);
        }
        keepInView();
        view_->render();
        const QLocale loc = locale();
        // Two strings for the two English forms (no translator picks them in English).
        const int pieces = int(out.report.components_in_prism);
        const QString piecesText =
            pieces == 1 ? tr("%n piece", nullptr, pieces) : tr("%n pieces", nullptr, pieces);
        report_->setText(tr("Kept %1 of %2 triangles (%3 in the prism, %4); area %5 cm².")
                             .arg(loc.toString(qulonglong(out.report.faces_kept)),
                                  loc.toString(qulonglong(st.mesh->faces.size())),
                                  loc.toString(qulonglong(out.report.faces_in_prism)), piecesText,
                                  loc.toString(out.report.area_kept * 1e4, 'f', 1)));
      });
}

void HeadCropEditPage::showSelection() {
  const auto& s = wizard_->state();
  if (!s.automatic) return;
  if (!have_footprint_) {
    // Nothing kept yet to draw round: the plane and prism come with the crop.
    view_->removeOverlay(QStringLiteral("plane"));
    view_->removeOverlay(QStringLiteral("prism"));
    return;
  }
  const Selection sel = adjustedSelection(*s.automatic, s.adjustment);
  const Eigen::Isometry3d W = sel.worldFromPlane();
  const Eigen::Vector2d lo = footprint_lo_, hi = footprint_hi_;
  drawn_bounds_ = AxisBox{};
  // The plane: the patch under (or over) the kept part, not the whole plane.
  auto quad = std::make_shared<TriangleMesh>();
  for (const auto& q : {Eigen::Vector2d(lo.x(), lo.y()), Eigen::Vector2d(hi.x(), lo.y()),
                        Eigen::Vector2d(hi.x(), hi.y()), Eigen::Vector2d(lo.x(), hi.y())})
    quad->vertices.push_back((W * Eigen::Vector3d(q.x(), q.y(), 0)).cast<float>());
  quad->faces = {Vec3i(0, 1, 2), Vec3i(0, 2, 3)};
  for (const auto& v : quad->vertices)
    drawn_bounds_.extend(v.cast<double>());
  view_->setOverlayMesh(QStringLiteral("plane"), quad, QColor(70, 140, 230), 0.35);
  // The prism as it really is (its bottom and top heights), its polygon
  // clipped to the same patch: a wall far outside the view is not drawn.
  const std::vector<Eigen::Vector2d> poly = clipToBox(sel.polygon, lo, hi);
  // Heights clipped to the kept part's surroundings: a ring is drawn only
  // where the prism really has its bottom or top, the walls up to the clip.
  const double zb = std::clamp(sel.bottom_m, drawn_z_lo_, drawn_z_hi_);
  const double zt = std::clamp(sel.top_m, drawn_z_lo_, drawn_z_hi_);
  std::vector<double> rings;
  if (sel.bottom_m == zb) rings.push_back(zb);
  if (sel.top_m == zt) rings.push_back(zt);
  std::vector<std::pair<Vec3d, Vec3d>> lines;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % n];
    for (double z : rings)
      lines.emplace_back(W * Eigen::Vector3d(a.x(), a.y(), z),
                         W * Eigen::Vector3d(b.x(), b.y(), z));
    if (zt > zb)
      lines.emplace_back(W * Eigen::Vector3d(a.x(), a.y(), zb),
                         W * Eigen::Vector3d(a.x(), a.y(), zt));
  }
  for (const auto& [a, b] : lines) {
    drawn_bounds_.extend(a);
    drawn_bounds_.extend(b);
  }
  if (lines.empty())
    view_->removeOverlay(QStringLiteral("prism"));
  else
    view_->setOverlayLines(QStringLiteral("prism"), lines, QColor(255, 200, 60), 2.0);
  view_->render();
}

void HeadCropEditPage::keepInView() {
  AxisBox all = kept_bounds_;
  if (!drawn_bounds_.empty()) {
    all.extend(drawn_bounds_.min);
    all.extend(drawn_bounds_.max);
  }
  if (all.empty()) return;
  // Reframed only when something left the view, so an orbit the technician
  // chose stays while the edit keeps everything in sight.
  const QRectF view(QPointF(0, 0), QSizeF(view_->size()));
  if (!view.contains(view_->projectedBox(all))) view_->frameBox(all);
}

}  // namespace headscan::studio
