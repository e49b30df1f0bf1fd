#include "widgets/wizards/hausdorff_align_page.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QRadioButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/colour_bar.h"
#include "widgets/log_widget.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/view3d.h"
#include "widgets/wizards/hausdorff_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

HausdorffAlignPage::HausdorffAlignPage(HausdorffWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Alignment"));
  setSubTitle(
      tr("Scans from different devices sit in different frames: bring the mesh onto the reference "
         "before measuring."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout();
  auto* modes = new QGroupBox(tr("Method"), this);
  auto* ml = new QVBoxLayout(modes);
  mode_ = new QButtonGroup(this);
  const QString labels[] = {tr("None: the meshes are already aligned"),
                            tr("Automatic: principal axes, then ICP"),
                            tr("Point pairs picked on both meshes, then ICP")};
  for (int i = 0; i < 3; ++i) {
    auto* r = new QRadioButton(labels[i], modes);
    r->setObjectName(QStringLiteral("alignMode%1").arg(i));
    mode_->addButton(r, i);
    ml->addWidget(r);
  }
  mode_->button(Automatic)->setChecked(true);
  scale_ = new QCheckBox(tr("Solve a uniform scale too"), modes);
  scale_->setToolTip(tr("For a reference in other units or a print of another size"));
  refine_ = new QCheckBox(tr("Refine point pairs with ICP"), modes);
  refine_->setChecked(true);
  ml->addWidget(scale_);
  ml->addWidget(refine_);
  left->addWidget(modes);
  align_ = new QPushButton(tr("Align"), this);
  padButton(align_);
  align_->setObjectName(QStringLiteral("alignButton"));
  left->addWidget(align_);
  result_ = new QLabel(this);
  result_->setObjectName(QStringLiteral("alignResult"));
  result_->setWordWrap(true);
  result_->setMinimumWidth(260);
  left->addWidget(result_);
  left->addWidget(new TaskStatus(tasks_, this));
  left->addStretch(1);
  layout->addLayout(left, 0);

  auto* right = new QVBoxLayout();
  preview_ = new View3D(this);
  preview_->setObjectName(QStringLiteral("alignPreview"));
  right->addWidget(preview_, 3);
  pairs_box_ = new QGroupBox(
      tr("Point pairs: click a point on A (left), then the same point on B (right)"), this);
  auto* pl = new QHBoxLayout(pairs_box_);
  pick_a_ = new View3D(pairs_box_);
  pick_b_ = new View3D(pairs_box_);
  pick_a_->setPicking(true);
  pick_b_->setPicking(true);
  pairs_ = new QTableWidget(0, 2, pairs_box_);
  pairs_->setHorizontalHeaderLabels({tr("on A"), tr("on B")});
  pairs_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  pairs_->setMaximumWidth(260);
  auto* pairButtons = new QVBoxLayout();
  pairButtons->addWidget(pairs_);
  auto* clear = new QPushButton(tr("Clear pairs"), pairs_box_);
  padButton(clear);
  pairButtons->addWidget(clear);
  pl->addWidget(pick_a_, 1);
  pl->addWidget(pick_b_, 1);
  pl->addLayout(pairButtons);
  right->addWidget(pairs_box_, 2);
  layout->addLayout(right, 1);

  connect(mode_, &QButtonGroup::idClicked, this, [this](int) {
    pairs_box_->setVisible(mode() == PointPairs);
    invalidate();
  });
  connect(scale_, &QCheckBox::toggled, this, [this] { invalidate(); });
  connect(refine_, &QCheckBox::toggled, this, [this] { invalidate(); });
  connect(align_, &QPushButton::clicked, this, [this] { runAlignment(); });
  connect(pick_a_, &View3D::pointPicked, this, [this](const Vec3d& p) { addPairPoint(true, p); });
  connect(pick_b_, &View3D::pointPicked, this, [this](const Vec3d& p) { addPairPoint(false, p); });
  connect(clear, &QPushButton::clicked, this, [this] {
    points_a_.clear();
    points_b_.clear();
    refreshPairs();
    invalidate();
  });
  connect(tasks_, &TaskRunner::failed, this, [this](const QString&, const QString& m) {
    result_->setText(tr("Alignment failed: %1").arg(m));
    wizard_->context().log->error([m] { return tr("Alignment failed: %1").arg(m); });
  });
  connect(tasks_, &TaskRunner::cancelled, this,
          [this] { result_->setText(tr("Alignment cancelled.")); });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    align_->setEnabled(true);
    emit completeChanged();
  });
  pairs_box_->setVisible(false);
}

HausdorffAlignPage::Mode HausdorffAlignPage::mode() const {
  return static_cast<Mode>(mode_->checkedId());
}

void HausdorffAlignPage::setMode(Mode m) {
  mode_->button(m)->setChecked(true);
  pairs_box_->setVisible(m == PointPairs);
  invalidate();
}

void HausdorffAlignPage::initializePage() {
  const auto& s = wizard_->state();
  pick_a_->setOverlayMesh(QStringLiteral("a"), s.a, QColor(235, 150, 70));
  pick_b_->setOverlayMesh(QStringLiteral("b"), s.b, QColor(170, 170, 180));
  pick_a_->resetCamera();
  pick_b_->resetCamera();
  done_ = s.alignment.has_value();
  if (!done_) wizard_->state().a_aligned = s.a;
  showPreview();
  preview_->resetCamera();
  if (!done_) result_->setText(mode() == None ? QString() : tr("Press Align to start."));
}

void HausdorffAlignPage::showPreview() {
  const auto& s = wizard_->state();
  preview_->setOverlayMesh(QStringLiteral("b"), s.b, QColor(175, 178, 190), 0.45);
  preview_->setOverlayMesh(QStringLiteral("a"), s.a_aligned ? s.a_aligned : s.a,
                           QColor(235, 150, 70));
  preview_->render();
}

void HausdorffAlignPage::invalidate() {
  if (tasks_->busy()) tasks_->cancel();
  done_ = false;
  auto& s = wizard_->state();
  s.alignment.reset();
  s.a_aligned = s.a;
  s.result.reset();
  result_->setText(mode() == None ? QString() : tr("Press Align to start."));
  align_->setEnabled(mode() != None);
  showPreview();
  emit completeChanged();
}

void HausdorffAlignPage::addPairPoint(bool on_a, const Vec3d& p) {
  auto& list = on_a ? points_a_ : points_b_;
  list.push_back(p);
  refreshPairs();
  invalidate();
}

void HausdorffAlignPage::refreshPairs() {
  const std::size_t n = std::max(points_a_.size(), points_b_.size());
  pairs_->setRowCount(static_cast<int>(n));
  const double k = wizard_->state().to_mm;
  auto fmt = [k](const Vec3d& v) {
    return QStringLiteral("%1, %2, %3")
        .arg(v.x() * k, 0, 'f', 1)
        .arg(v.y() * k, 0, 'f', 1)
        .arg(v.z() * k, 0, 'f', 1);
  };
  for (std::size_t i = 0; i < n; ++i) {
    pairs_->setItem(int(i), 0,
                    new QTableWidgetItem(i < points_a_.size() ? fmt(points_a_[i]) : QString()));
    pairs_->setItem(int(i), 1,
                    new QTableWidgetItem(i < points_b_.size() ? fmt(points_b_[i]) : QString()));
  }
  pick_a_->setMarkers(QStringLiteral("pairs"), points_a_, QColor(255, 210, 40));
  pick_b_->setMarkers(QStringLiteral("pairs"), points_b_, QColor(255, 210, 40));
}

bool HausdorffAlignPage::runAlignment() {
  auto& s = wizard_->state();
  if (!s.a || !s.b || mode() == None) return false;
  compare::AlignParams params;
  params.scale = scale_->isChecked();
  if (mode() == PointPairs) {
    params.coarse = compare::CoarseAlignment::PointPairs;
    const std::size_t n = std::min(points_a_.size(), points_b_.size());
    for (std::size_t i = 0; i < n; ++i)
      params.point_pairs.emplace_back(points_a_[i], points_b_[i]);
    params.icp = refine_->isChecked();
  }
  result_->setText(tr("Aligning…"));
  align_->setEnabled(false);
  auto a = s.a, b = s.b;
  struct Out {
    compare::AlignResult result;
    std::shared_ptr<TriangleMesh> aligned;
  };
  return tasks_->run<Out>(
      tr("Aligning"),
      [a, b, params](const Progress& p) {
        Out out;
        out.result = compare::alignMeshes(*a, *b, params, p);
        auto m = std::make_shared<TriangleMesh>(*a);
        compare::applySimilarity(*m, out.result.transform);
        out.aligned = m;
        return out;
      },
      [this](Out& out) {
        auto& st = wizard_->state();
        st.alignment = out.result;
        st.a_aligned = out.aligned;
        st.result.reset();
        done_ = true;
        // One short line per figure, so that none wraps in the side column;
        // a function of the language, so that the log line follows a change.
        const auto lines = [r = out.result, to_mm = st.to_mm] {
          const QLocale loc;
          // English has no translator to pick the plural form of %n, so the
          // two English forms are two strings (each with the forms of every
          // language in the .ts files).
          const int n = r.iterations;
          const DistanceAxis rms = DistanceAxis::forValue(r.rms_point_to_plane * to_mm);
          const QString iterations =
              n == 1 ? tr("ICP: %n iteration", nullptr, n) : tr("ICP: %n iterations", nullptr, n);
          return QStringList{
              tr("Rotation: %1°").arg(loc.toString(r.transform.angle() * 180.0 / M_PI, 'f', 2)),
              tr("Translation: %1 mm")
                  .arg(loc.toString(r.transform.translation.norm() * to_mm, 'f', 2)),
              tr("Scale: %1").arg(loc.toString(r.transform.scale, 'f', 5)),
              r.converged ? tr("%1, converged").arg(iterations)
                          : tr("%1, not converged").arg(iterations),
              tr("RMS point-to-plane: %1").arg(rms.text(r.rms_point_to_plane * to_mm, loc)),
              tr("Pairs kept: %1 %").arg(loc.toString(r.kept_fraction * 100.0, 'f', 0))};
        };
        result_->setText(lines().join(QLatin1Char('\n')));
        wizard_->context().log->info([lines, a = st.a_name, b = st.b_name] {
          return tr("Aligned %1 onto %2: %3").arg(a, b, lines().join(QStringLiteral("; ")));
        });
        showPreview();
      });
}

bool HausdorffAlignPage::isComplete() const {
  return !tasks_->busy() && (mode() == None || done_);
}

bool HausdorffAlignPage::validatePage() {
  auto& s = wizard_->state();
  if (mode() == None) {
    s.alignment.reset();
    s.a_aligned = s.a;
  }
  return true;
}

}  // namespace headscan::studio
