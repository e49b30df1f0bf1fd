#include "widgets/wizards/head_crop_wizard.h"

#include <Eigen/Geometry>
#include <QFileInfo>
#include <QLocale>
#include <cmath>

#include "engine/session/session.h"
#include "widgets/document.h"
#include "widgets/log_widget.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
#include "widgets/wizards/head_crop_edit_page.h"
#include "widgets/wizards/head_crop_source_page.h"

namespace headscan::studio {

Selection adjustedSelection(const Selection& automatic, const CropAdjustment& adj) {
  Selection s = automatic;
  const Eigen::Isometry3d W = automatic.worldFromPlane();
  const Eigen::Vector3d x = W.linear().col(0), y = W.linear().col(1), n = W.linear().col(2);
  const double deg = M_PI / 180.0;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(adj.tilt_x_deg * deg, x) * Eigen::AngleAxisd(adj.tilt_y_deg * deg, y))
          .toRotationMatrix();
  s.plane_normal = R * n;
  s.plane_x_axis = R * x;
  s.plane_origin = automatic.plane_origin + n * (adj.plane_height_mm / 1000.0);
  s.bottom_m = automatic.bottom_m + adj.bottom_mm / 1000.0;
  s.top_m = automatic.top_m + adj.top_mm / 1000.0;
  const Eigen::Vector2d shift(adj.shift_x_mm / 1000.0, adj.shift_y_mm / 1000.0);
  for (auto& p : s.polygon)
    p = automatic.subject_xy + adj.polygon_scale * (p - automatic.subject_xy) + shift;
  s.subject_xy = automatic.subject_xy + shift;
  return s;
}

HeadCropWizard::HeadCropWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("headCropWizard"));
  setWindowTitle(tr("Head crop"));
  // Numbers in the language's own form (a decimal comma in French), in the
  // spin boxes and in the texts (the pages format with locale()).
  setLocale(QLocale(installedLanguage()));
  source_ = new HeadCropSourcePage(this);
  edit_ = new HeadCropEditPage(this);
  setPage(SourcePage, source_);
  setPage(EditPage, edit_);
  resize(1280, 800);
}

HeadCropWizard::~HeadCropWizard() = default;

void HeadCropWizard::accept() {
  const auto& s = state_;
  if (s.cropped && s.automatic) {
    Layer layer;
    layer.kind = LayerKind::Selection;
    layer.name = tr("%1 (head)").arg(s.name);
    layer.mesh = s.cropped;
    layer.colour = QColor(225, 185, 150);
    layer.source = s.session_dir;
    context_.document->undoStack()->push(new AddLayerCommand(context_.document, layer));
    const Selection sel = adjustedSelection(*s.automatic, s.adjustment);
    if (!s.session_dir.isEmpty() &&
        QFileInfo(s.session_dir + QStringLiteral("/manifest.json")).exists()) {
      try {
        const nlohmann::json result = {{"faces_kept", s.report.faces_kept},
                                       {"area_kept_m2", s.report.area_kept}};
        writeStageRecord(s.session_dir.toStdString(), "select",
                         makeSelectionRecord(s.params, sel, result));
        context_.log->info(
            [dir = s.session_dir] { return tr("Selection recorded in %1").arg(dir); });
      } catch (const std::exception& e) {
        context_.log->warning(QString::fromUtf8(e.what()));
      }
    }
    context_.log->info([kept = s.report.faces_kept] {
      return tr("Head cropped: %1 triangles kept").arg(QLocale().toString(qulonglong(kept)));
    });
  }
  QWizard::accept();
}

}  // namespace headscan::studio
