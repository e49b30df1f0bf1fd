#include "widgets/wizards/hausdorff_wizard.h"

#include <Eigen/Geometry>
#include <QLocale>
#include <algorithm>

#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
#include "widgets/wizards/hausdorff_align_page.h"
#include "widgets/wizards/hausdorff_pick_page.h"
#include "widgets/wizards/hausdorff_result_page.h"

// engine/compare/sampling.cpp calls MatrixBase::cross on vector differences
// with only <Eigen/Core> included, where cross() is declared but not
// defined (<Eigen/Geometry> defines it), so its object needs the function
// from elsewhere; the command line gets it from another of its objects, the
// studio had only a PCL library to offer (link error). This instantiation
// provides it until that file includes <Eigen/Geometry>.
using HeadscanVec3dDifference =
    Eigen::CwiseBinaryOp<Eigen::internal::scalar_difference_op<double, double>,
                         const Eigen::Vector3d, const Eigen::Vector3d>;
template Eigen::MatrixBase<HeadscanVec3dDifference>::cross_product_return_type<
    HeadscanVec3dDifference>::type
Eigen::MatrixBase<HeadscanVec3dDifference>::cross<HeadscanVec3dDifference>(
    const Eigen::MatrixBase<HeadscanVec3dDifference>&) const;

namespace headscan::studio {

double exactHausdorff(const HausdorffState& s) {
  if (!s.exact_a_to_b) return -1;
  return std::max(s.exact_a_to_b->distance, s.exact_b_to_a ? s.exact_b_to_a->distance : 0.0);
}

HausdorffWizard::HausdorffWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("hausdorffWizard"));
  setWindowTitle(tr("Hausdorff comparison"));
  // Numbers in the language's own form (a decimal comma in French), in the
  // spin boxes and in the texts (the pages format with locale()).
  setLocale(QLocale(installedLanguage()));
  pick_ = new HausdorffPickPage(this);
  align_ = new HausdorffAlignPage(this);
  result_ = new HausdorffResultPage(this);
  setPage(PickPage, pick_);
  setPage(AlignPage, align_);
  setPage(ResultPage, result_);
  resize(1280, 800);
}

HausdorffWizard::~HausdorffWizard() = default;

void HausdorffWizard::accept() {
  const auto& s = state_;
  if (s.result && s.coloured) {
    auto figures = std::make_shared<ComparisonFigures>();
    const double k = s.to_mm;
    const auto& r = *s.result;
    figures->reference = s.b_name;
    figures->hausdorff_mm = r.hausdorff * k;
    const double exact = exactHausdorff(s);
    figures->hausdorff_every_point_mm = exact >= 0 ? exact * k : -1;
    figures->a_to_b_min_mm = r.a_to_b.stats.min * k;
    figures->a_to_b_max_mm = r.a_to_b.stats.max * k;
    figures->a_to_b_mean_mm = r.a_to_b.stats.mean * k;
    figures->a_to_b_rms_mm = r.a_to_b.stats.rms * k;
    figures->b_to_a_min_mm = r.b_to_a.stats.min * k;
    figures->b_to_a_max_mm = r.b_to_a.stats.max * k;
    figures->b_to_a_mean_mm = r.b_to_a.stats.mean * k;
    figures->b_to_a_rms_mm = r.b_to_a.stats.rms * k;
    figures->colour_lo_mm = s.range.lo * k;
    figures->colour_hi_mm = s.range.hi * k;
    figures->histogram = r.a_to_b.histogram.counts;
    figures->histogram_lower_mm = r.a_to_b.histogram.lower * k;
    figures->histogram_bin_mm = r.a_to_b.histogram.bin_width * k;
    Layer layer;
    layer.kind = LayerKind::Comparison;
    layer.name = tr("%1 vs %2").arg(s.a_name, s.b_name);
    layer.mesh = s.coloured;
    layer.use_vertex_colours = true;
    layer.comparison = figures;
    if (const Layer* a = context_.document->find(s.a_layer)) layer.units = a->units;
    context_.document->undoStack()->push(new AddLayerCommand(context_.document, layer));
    // The layer's name as given (it is the technician's to rename); the
    // figure in the present language's decimals.
    context_.log->info([name = layer.name, mm = figures->hausdorff_mm] {
      return tr("Comparison %1: Hausdorff %2 mm").arg(name, QLocale().toString(mm, 'f', 3));
    });
  }
  QWizard::accept();
}

}  // namespace headscan::studio
