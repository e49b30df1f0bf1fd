#pragma once
// The studio's document: an ordered list of layers (meshes, point clouds,
// sessions, selections, comparison results). The document only stores; every
// change a user makes goes through an undo command (undo_commands.h), which
// calls the mutators below, so that each edit can be undone.

#include <QColor>
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>
#include <vector>

#include "engine/core/mesh.h"

namespace headscan::studio {

enum class LayerKind { Mesh, PointCloud, Session, Selection, Comparison };

/// Translated name of a layer kind, for panels.
QString layerKindName(LayerKind kind);

/// The figures of a comparison, kept with its coloured mesh so the panels
/// can show them again without recomputing. Distances in millimetres.
struct ComparisonFigures {
  QString reference;                     // name of the reference layer (B)
  double hausdorff_mm = 0;               // the samples' maximum, as MeshLab
  double hausdorff_every_point_mm = -1;  // the farthest point, to 0.01 mm; -1 unknown
  double a_to_b_min_mm = 0, a_to_b_max_mm = 0, a_to_b_mean_mm = 0, a_to_b_rms_mm = 0;
  double b_to_a_min_mm = 0, b_to_a_max_mm = 0, b_to_a_mean_mm = 0, b_to_a_rms_mm = 0;
  double colour_lo_mm = 0, colour_hi_mm = 1;  // the colour bar's range
  std::vector<std::size_t> histogram;         // A->B, counts per bin
  double histogram_lower_mm = 0, histogram_bin_mm = 0;
};

struct Layer {
  int id = 0;  // given by the document, unique for its lifetime
  QString name;
  LayerKind kind = LayerKind::Mesh;
  bool visible = true;
  QColor colour{200, 200, 205};
  bool use_vertex_colours = false;      // draw the mesh's per-vertex colours instead of `colour`
  QString source;                       // file or session directory it came from (may be empty)
  QString units = QStringLiteral("m");  // unit of the coordinates, as shown to people
  // Geometry is shared and immutable: an edit replaces the pointer, so undo
  // keeps the old one alive and workers can read a snapshot without locks.
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<const PointCloud> cloud;
  std::shared_ptr<const ComparisonFigures> comparison;
};

class Document : public QObject {
  Q_OBJECT
 public:
  enum Change { Visibility = 1, Colour = 2, Name = 4, Geometry = 8 };

  explicit Document(QObject* parent = nullptr);

  int count() const { return static_cast<int>(layers_.size()); }
  const Layer& at(int row) const { return layers_.at(static_cast<std::size_t>(row)); }
  /// The layer with this id, or nullptr.
  const Layer* find(int id) const;
  /// Row of the layer with this id, or -1.
  int rowOf(int id) const;
  std::vector<int> ids() const;

  /// Undo stack of every edit of this document.
  QUndoStack* undoStack() { return &undo_; }

  /// The selected layer's id, or 0 when none.
  int currentLayer() const { return current_; }
  void setCurrentLayer(int id);

  // Mutators used by the undo commands; they emit the signals below.
  /// Inserts at `row` (-1: on top) and returns the id (a new one when layer.id is 0).
  int insertLayer(Layer layer, int row = -1);
  /// Removes and returns the layer. @pre the id exists.
  Layer takeLayer(int id);
  void setVisible(int id, bool visible);
  void setColour(int id, const QColor& colour);
  void setName(int id, const QString& name);
  void setGeometry(int id, std::shared_ptr<const TriangleMesh> mesh,
                   std::shared_ptr<const PointCloud> cloud, bool use_vertex_colours);

 signals:
  void layerInserted(int id, int row);
  void layerRemoved(int id);
  void layerChanged(int id, int changes);
  void currentLayerChanged(int id);

 private:
  Layer* findMutable(int id);

  std::vector<Layer> layers_;
  int next_id_ = 1;
  int current_ = 0;
  QUndoStack undo_;
};

}  // namespace headscan::studio
