#include "widgets/wizards/scale_wizard.h"

#include <Eigen/Geometry>
#include <QLocale>
#include <cmath>

#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/translations.h"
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

std::vector<std::pair<Vec3d, Vec3d>> buildVolumeEdges(const Eigen::Vector3d& v) {
  const Eigen::Vector3d lo(-v.x() / 2, -v.y() / 2, 0), hi(v.x() / 2, v.y() / 2, v.z());
  std::vector<std::pair<Vec3d, Vec3d>> edges;
  for (int axis = 0; axis < 3; ++axis)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        Vec3d p0, p1;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        p0[axis] = lo[axis];
        p1[axis] = hi[axis];
        p0[u] = p1[u] = a ? hi[u] : lo[u];
        p0[w] = p1[w] = b ? hi[w] : lo[w];
        edges.emplace_back(p0, p1);
      }
  return edges;
}

PrintableParams printableParams(const ScaleState& state) {
  PrintableParams params;
  params.resolution = state.resolution;
  params.wall_thickness = state.wall_thickness_mm;
  params.base_cut = PrintableParams{}.base_cut * 1000.0;
  params.drain_hole_diameter = PrintableParams{}.drain_hole_diameter * 1000.0;
  return params;
}

QString scaledSizeText(const ScaleDecision& d, const QLocale& locale) {
  const QString size =
      ScaleWizard::tr("%1 × %2 × %3 mm")
          .arg(locale.toString(d.size_mm.x(), 'f', 1), locale.toString(d.size_mm.y(), 'f', 1),
               locale.toString(d.size_mm.z(), 'f', 1));
  return d.rotate_90 ? ScaleWizard::tr("%1, turned 90°").arg(size) : size;
}

QString scaleFactorText(const ScaleDecision& d, const QLocale& locale) {
  return ScaleWizard::tr("Scale: %1").arg(locale.toString(d.factor, 'f', 4));
}

ScaleWizard::ScaleWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("scaleWizard"));
  setWindowTitle(tr("Scale to printer"));
  // Numbers in the language's own form (a decimal comma in French), in the
  // spin boxes and in the texts (the pages format with locale()).
  setLocale(QLocale(installedLanguage()));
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
