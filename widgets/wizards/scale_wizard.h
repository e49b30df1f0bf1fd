#pragma once
// Scale to printer wizard: the printer profile and the scale rule (fit, a
// height, life size, or the paper's sf = l_vol / d_loop) with the build
// volume drawn round the model, then the printable shell (closed, flat
// base, optionally hollow), the STL in millimetres, slicing with the
// estimated print time, and sending to a printer host. The engine's
// engine/print does all of it; the pages only ask and show.

#include <QLocale>
#include <QString>
#include <QWizard>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "engine/print/printable.h"
#include "engine/print/printer_profile.h"
#include "engine/print/slicer.h"
#include "widgets/studio_context.h"

namespace headscan::studio {

class ScaleSetupPage;
class ScaleExportPage;

struct ScaleState {
  int layer = 0;
  QString name;
  std::shared_ptr<const TriangleMesh> mesh;  // as in the document
  double to_m = 1.0;                         // mesh units -> metres
  PrinterProfile printer;
  ScaleParams params;
  ScaleDecision decision;
  double wall_thickness_mm = 0;  // 0: solid
  int resolution = 256;
  std::shared_ptr<const TriangleMesh> printable;  // millimetres, on the bed
  PrintableReport printable_report;
  QString stl;
  std::optional<SliceResult> slice;
};

class ScaleWizard : public QWizard {
  Q_OBJECT
 public:
  enum { SetupPage, ExportPage };
  ScaleWizard(const StudioContext& context, QWidget* parent = nullptr);
  ~ScaleWizard() override;
  ScaleState& state() { return state_; }
  const StudioContext& context() const { return context_; }
  ScaleSetupPage* setupPage() const { return setup_; }
  ScaleExportPage* exportPage() const { return export_; }
  /// Adds the printable model (millimetres) as a layer.
  void accept() override;

 private:
  StudioContext context_;
  ScaleState state_;
  ScaleSetupPage* setup_;
  ScaleExportPage* export_;
};

/// The mesh scaled by `factor` (and turned 90 degrees about z when asked),
/// its base on z = 0 and its box centred on x = y = 0: how it sits on the bed.
TriangleMesh placedOnBed(const TriangleMesh& mesh, double factor, bool rotate_90);

/// The twelve edges of a build volume (mm), its floor centred on x = y = 0,
/// as placedOnBed() puts the model.
std::vector<std::pair<Vec3d, Vec3d>> buildVolumeEdges(const Eigen::Vector3d& volume_mm);

/// The parameters of the printable shell the export page builds: the grid
/// and the wall of the setup page, the engine's base cut and drain hole at
/// print size (the engine's defaults are metres, the shell is millimetres).
PrintableParams printableParams(const ScaleState& state);

/// "226,6 × 132,6 × 246,0 mm" written in `locale`, with ", turned 90°" when
/// the decision turns the model: the scaled model's box, before the shell
/// is built.
QString scaledSizeText(const ScaleDecision& decision, const QLocale& locale);
/// "Scale: 0,5515" in `locale`: shown on a line of its own, so that no
/// language breaks a line inside it.
QString scaleFactorText(const ScaleDecision& decision, const QLocale& locale);

}  // namespace headscan::studio
