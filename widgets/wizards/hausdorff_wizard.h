#pragma once
// Hausdorff comparison wizard: pick the mesh (A) and the reference (B),
// align A onto B (automatic, by picked point pairs, or not at all), then
// the distance map on A with its colour bar, histogram and the paper-style
// table, and an exported report. Every figure comes from engine/compare,
// the same calls `headscan compare` makes.

#include <QWizard>
#include <memory>
#include <optional>

#include "engine/compare/alignment.h"
#include "engine/compare/colormap.h"
#include "engine/compare/distance.h"
#include "engine/compare/hausdorff.h"
#include "widgets/studio_context.h"

namespace headscan::studio {

class HausdorffPickPage;
class HausdorffAlignPage;
class HausdorffResultPage;

/// What the pages share.
struct HausdorffState {
  int a_layer = 0, b_layer = 0;
  std::shared_ptr<const TriangleMesh> a, b;  // as in the document
  QString a_name, b_name;
  /// Multiplies the meshes' coordinates to give millimetres (1000 for metres).
  double to_mm = 1000.0;
  compare::DistanceParams distance;
  std::optional<compare::AlignResult> alignment;  // none: compare as they are
  std::shared_ptr<const TriangleMesh> a_aligned;  // A after the alignment (or A)
  std::optional<compare::ComparisonResult> result;
  /// Each direction's largest distance over every point, to 0.01 mm (the
  /// samples' max only bounds it from below); B -> A only both ways.
  std::optional<compare::DirectedHausdorff> exact_a_to_b, exact_b_to_a;
  std::shared_ptr<const TriangleMesh> coloured;  // A aligned, coloured by distance
  compare::ColourRange range;                    // of the colour map, mesh units
};

/// The larger of the two directions' exact maxima (mesh units); -1 before
/// they are known.
double exactHausdorff(const HausdorffState& s);

class HausdorffWizard : public QWizard {
  Q_OBJECT
 public:
  enum { PickPage, AlignPage, ResultPage };
  HausdorffWizard(const StudioContext& context, QWidget* parent = nullptr);
  ~HausdorffWizard() override;

  HausdorffState& state() { return state_; }
  const StudioContext& context() const { return context_; }
  HausdorffPickPage* pickPage() const { return pick_; }
  HausdorffAlignPage* alignPage() const { return align_; }
  HausdorffResultPage* resultPage() const { return result_; }

  /// Adds the coloured mesh with its figures to the document (one undo step).
  void accept() override;

 private:
  StudioContext context_;
  HausdorffState state_;
  HausdorffPickPage* pick_;
  HausdorffAlignPage* align_;
  HausdorffResultPage* result_;
};

}  // namespace headscan::studio
