#pragma once
// Properties of the current layer: what it is, where it came from, its size
// and the mesh statistics of `headscan mesh-info` (computed by the engine on
// a worker, so a million-triangle mesh does not freeze the panel), and a
// comparison's figures.

#include <QFutureWatcher>
#include <QPointer>
#include <QTimer>
#include <QWidget>
#include <map>
#include <memory>

#include "engine/io/mesh_stats.h"

class QFormLayout;
class QLabel;
class QPushButton;

namespace headscan::studio {

class Document;

class PropertiesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PropertiesPanel(Document* doc, QWidget* parent = nullptr);
  /// The text of a row (tests): "vertices", "faces", "size", "area", "volume",
  /// "watertight", "components", "hausdorff"...
  QString value(const QString& key) const;

 protected:
  void changeEvent(QEvent* event) override;

 signals:
  void colourRequested(int id);
  /// Statistics of the current layer are shown (tests wait for it).
  void statsReady();

 private:
  void showLayer(int id);
  void setRow(const QString& key, const QString& label, const QString& text);
  void clearRows();

  QPointer<Document> doc_;
  QFormLayout* form_;
  QPushButton* colour_;
  QLabel* empty_;
  int shown_ = 0;
  std::map<QString, std::pair<QLabel*, QLabel*>> rows_;
  QFutureWatcher<MeshStats> stats_;
  std::shared_ptr<const TriangleMesh> stats_mesh_;
  QTimer stats_delay_;
};

}  // namespace headscan::studio
