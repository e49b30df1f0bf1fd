#include "widgets/wizards/scale_wizard.h"

#include <Eigen/Geometry>
#include <cmath>

#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/undo_commands.h"
#include "widgets/wizards/scale_export_page.h"
#include "widgets/wizards/scale_setup_page.h"

namespace headscan::studio {

TriangleMesh placedOnBed(const TriangleMesh& mesh, double factor, bool rotate_90) {
  TriangleMesh m = mesh;
  m.scale(factor);
  if (rotate_90)
    m.transform(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                Eigen::Vector3d::Zero());
  const AxisBox b = m.bounds();
  m.transform(Eigen::Matrix3d::Identity(),
              Eigen::Vector3d(-b.center().x(), -b.center().y(), -b.min.z()));
  return m;
}

ScaleWizard::ScaleWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("scaleWizard"));
  setWindowTitle(tr("Scale to printer"));
  setup_ = new ScaleSetupPage(this);
  export_ = new ScaleExportPage(this);
  setPage(SetupPage, setup_);
  setPage(ExportPage, export_);
  resize(1280, 800);
}

ScaleWizard::~ScaleWizard() = default;

void ScaleWizard::accept() {
  if (state_.printable) {
    Layer layer;
    layer.kind = LayerKind::Mesh;
    layer.name = tr("%1 (print, %2)").arg(state_.name, QString::fromStdString(state_.printer.name));
    layer.mesh = state_.printable;
    layer.units = QStringLiteral("mm");
    layer.colour = QColor(120, 200, 160);
    layer.source = state_.stl;
    context_.document->undoStack()->push(new AddLayerCommand(context_.document, layer));
  }
  QWizard::accept();
}

}  // namespace headscan::studio
