#pragma once
// Head crop wizard: the automatic selection of the paper's Algorithms 1
// (table) and 2 (seated) from engine/selection, shown on the mesh (kept
// part in colour, the rest faded, the plane and the prism drawn), then
// edited by the technician: move and tilt the plane, change the heights,
// scale or shift the polygon; every edit re-crops at once and can be undone.
// Finish adds the cropped mesh as a layer and records the selection in the
// session when the poses came from one.

#include <QUndoStack>
#include <QWizard>
#include <memory>
#include <optional>
#include <vector>

#include "engine/core/camera.h"
#include "engine/selection/selection.h"
#include "widgets/studio_context.h"

namespace headscan::studio {

class HeadCropSourcePage;
class HeadCropEditPage;

/// The technician's changes to the automatic selection, in the plane frame
/// of the automatic one. Millimetres and degrees, as the spin boxes show.
struct CropAdjustment {
  double plane_height_mm = 0;             // along the plane normal
  double tilt_x_deg = 0;                  // about the plane's x axis
  double tilt_y_deg = 0;                  // about the plane's y axis
  double bottom_mm = 0;                   // added to the prism's bottom height
  double top_mm = 0;                      // added to the prism's top height
  double polygon_scale = 1.0;             // about the subject's position
  double shift_x_mm = 0, shift_y_mm = 0;  // of the polygon, in the plane
  bool operator==(const CropAdjustment&) const = default;
};

/// The automatic selection with `adj` applied. Pure value arithmetic on the
/// selection's fields (no geometry processing).
Selection adjustedSelection(const Selection& automatic, const CropAdjustment& adj);

struct HeadCropState {
  int layer = 0;
  QString name;
  std::shared_ptr<const TriangleMesh> mesh;
  std::vector<Pose> poses;  // camera poses (from a session, or an assumed loop)
  QString session_dir;      // where the poses came from (empty: assumed)
  SelectionMode mode = SelectionMode::Table;
  SelectionParams params;
  std::optional<Selection> automatic;
  CropAdjustment adjustment;
  std::shared_ptr<const TriangleMesh> cropped;  // the current result
  CropReport report;
};

class HeadCropWizard : public QWizard {
  Q_OBJECT
 public:
  enum { SourcePage, EditPage };
  HeadCropWizard(const StudioContext& context, QWidget* parent = nullptr);
  ~HeadCropWizard() override;
  HeadCropState& state() { return state_; }
  const StudioContext& context() const { return context_; }
  /// Undo stack of the edits on the edit page (separate from the document's).
  QUndoStack* edits() { return &edits_; }
  HeadCropSourcePage* sourcePage() const { return source_; }
  HeadCropEditPage* editPage() const { return edit_; }
  void accept() override;

 private:
  StudioContext context_;
  HeadCropState state_;
  QUndoStack edits_;
  HeadCropSourcePage* source_;
  HeadCropEditPage* edit_;
};

}  // namespace headscan::studio
