#include "widgets/wizards/live_scan_wizard.h"

#include <QLocale>

#include "engine/fusion/kinect_fusion.h"
#include "widgets/task_runner.h"
#include "widgets/translations.h"

#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/undo_commands.h"
#include "widgets/wizards/live_scan_run_page.h"
#include "widgets/wizards/live_scan_setup_page.h"

namespace headscan::studio {

sim::SimulationOptions simulationOptions(const LiveScanSettings& settings) {
  sim::SimulationOptions options;
  options.scene = settings.seated ? sim::SceneKind::Seated : sim::SceneKind::Table;
  options.frames = settings.frames;
  options.seed = settings.seed;
  return options;
}

fusion::FusionParams liveFusionParams(const LiveScanSettings& settings,
                                      const Eigen::Vector3d& look_target) {
  fusion::FusionParams params;
  params.volume.resolution = settings.resolution;
  params.volume.voxel_size_m = settings.voxel_mm / 1000.0;
  params.volume.origin_m = fusion::volumeOriginForCentre(params.volume, look_target);
  params.pose.icp_weight = settings.icp_weight;
  params.pose.hardware_weight = 1.0 - settings.icp_weight;
  // As `reconstruct --pose-weights`: a blend is the paper's loop, whose
  // ICP runs without the hardware prior (and so without the anchor).
  if (settings.icp_weight < 1.0) params.pose.prior_in_icp = false;
  params.pose.absolute_prior_scale = kLiveAnchorScale;
  return params;
}

LiveScanWizard::LiveScanWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("liveScanWizard"));
  setWindowTitle(tr("Live scan"));
  // Numbers in the language's own form (a decimal comma in French).
  setLocale(QLocale(installedLanguage()));
  setup_ = new LiveScanSetupPage(this);
  run_ = new LiveScanRunPage(this);
  setPage(SetupPage, setup_);
  setPage(RunPage, run_);
  resize(1280, 800);
}

LiveScanWizard::~LiveScanWizard() = default;

void LiveScanWizard::accept() {
  if (mesh) {
    Layer layer;
    layer.kind = LayerKind::Mesh;
    layer.name = tr("Scan (%1 frames)").arg(settings_.frames);
    layer.mesh = mesh;
    layer.colour = QColor(205, 200, 190);
    context_.document->undoStack()->push(new AddLayerCommand(context_.document, layer));
    context_.log->info([n = qulonglong(mesh->faces.size())] {
      return tr("Scan added: %1 triangles").arg(QLocale().toString(n));
    });
  }
  QWizard::accept();
}

void LiveScanWizard::reject() {
  run_->tasks()->cancel();
  QWizard::reject();
}

}  // namespace headscan::studio
