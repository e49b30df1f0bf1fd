#pragma once
// Head crop wizard, page 2: the selection on the mesh and its edits. The
// kept part is drawn in colour, the rest faded, the plane translucent and
// the prism as lines, both only round the kept part (the camera loop's
// polygon is metres wide), and the camera is framed on the kept part. Each spin box change is an
// undoable edit and re-crops on a worker (a change during a crop is applied when that crop ends).

#include <Eigen/Core>
#include <QWizardPage>
#include <memory>

#include "widgets/wizards/head_crop_wizard.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace headscan::studio {

class TaskRunner;
class View3D;

class HeadCropEditPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit HeadCropEditPage(HeadCropWizard* wizard);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;

  /// Sets the adjustment as an undoable edit (what the spin boxes do).
  void edit(const CropAdjustment& adjustment, int field);
  /// Applies an adjustment without an undo entry (the undo commands call it).
  void apply(const CropAdjustment& adjustment);
  /// Back to the automatic selection (undoable).
  void reset();

  QDoubleSpinBox* planeHeight() const { return height_; }
  TaskRunner* tasks() const { return tasks_; }
  View3D* view() const { return view_; }
  QLabel* reportLabel() const { return report_; }
  bool planeFrame() const;
  /// The kept part's box in the world frame (what the camera is framed on);
  /// empty before the first crop.
  const AxisBox& keptBounds() const { return kept_bounds_; }
  /// World box of the plane patch and prism wireframe as drawn (clipped to
  /// the kept part's surroundings); the view keeps it and the kept part in sight.
  const AxisBox& drawnSelectionBounds() const { return drawn_bounds_; }
  /// The prism's heights as the spin boxes show them: millimetres above the
  /// plane (negative below it), the automatic value plus the adjustment.
  QDoubleSpinBox* bottomSpin() const { return bottom_; }
  QDoubleSpinBox* topSpin() const { return top_; }

 private:
  void recrop();
  void showSelection();
  /// Reframes the view when the kept part or the drawn selection left it.
  void keepInView();
  void syncSpins();

  HeadCropWizard* wizard_;
  View3D* view_;
  QDoubleSpinBox* height_;
  QDoubleSpinBox* tilt_x_;
  QDoubleSpinBox* tilt_y_;
  QDoubleSpinBox* bottom_;
  QDoubleSpinBox* top_;
  QDoubleSpinBox* scale_;
  QDoubleSpinBox* shift_x_;
  QDoubleSpinBox* shift_y_;
  QCheckBox* plane_frame_;
  QLabel* report_;
  TaskRunner* tasks_;
  bool dirty_ = false;
  bool syncing_ = false;
  std::shared_ptr<const TriangleMesh> plane_frame_mesh_;
  AxisBox kept_bounds_;  // world frame
  // The kept part's footprint in the plane frame (x, y), grown a little: the
  // plane and the prism are drawn within it, not over the whole camera loop.
  Eigen::Vector2d footprint_lo_ = Eigen::Vector2d::Zero(), footprint_hi_ = Eigen::Vector2d::Zero();
  bool have_footprint_ = false;
  // The kept part's height range in the plane frame, grown like the footprint.
  double drawn_z_lo_ = 0, drawn_z_hi_ = 0;
  AxisBox drawn_bounds_;       // world frame
  bool frame_camera_ = false;  // frame the view on the next crop's kept part
  friend class HeadCropWizard;
};

}  // namespace headscan::studio
