#include "widgets/session_layer.h"

#include <QDir>
#include <QFileInfo>

#include "engine/session/session.h"

namespace headscan::studio {

Layer loadSessionLayer(const QString& dir, const Progress& progress) {
  progress.report(0.0, "reading the session");
  const Session session = Session::open(dir.toStdString());
  progress.checkCancelled();
  auto cloud = std::make_shared<PointCloud>();
  const auto& poses =
      session.estimatedPoses().empty() ? session.groundTruthPoses() : session.estimatedPoses();
  for (const auto& [index, pose] : poses)
    cloud->points.push_back(pose.translation().cast<float>());
  Layer layer;
  layer.kind = LayerKind::Session;
  layer.name = QFileInfo(dir).fileName();
  layer.source = QDir::cleanPath(dir);
  layer.colour = QColor(255, 170, 60);
  layer.cloud = std::move(cloud);
  progress.report(1.0, "reading the session");
  return layer;
}

}  // namespace headscan::studio
