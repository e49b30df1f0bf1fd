#pragma once
// One QUndoCommand per kind of document edit (Tiled's habit): adding and
// removing layers, visibility, colour, renaming, and replacing a layer's
// geometry (crop, scale, alignment). Commands hold everything they need to
// go both ways; geometry is shared, so undo costs no copy.

#include <QUndoCommand>
#include <functional>

#include "widgets/document.h"

namespace headscan::studio {

/// A document edit whose text (History dock, Edit menu) follows the
/// language: the text is built by a function of the command's own
/// arguments, called again by retranslate() when the language changes.
class StudioCommand : public QUndoCommand {
 public:
  explicit StudioCommand(QUndoCommand* parent = nullptr) : QUndoCommand(parent) {}
  /// Sets the text now and whenever retranslate() is called.
  void setTextFunction(std::function<QString()> text) {
    text_ = std::move(text);
    retranslate();
  }
  void retranslate() {
    if (text_) setText(text_());
  }
  /// Calls retranslate() on every StudioCommand of `stack` (main window, on
  /// a language change).
  static void retranslateStack(const QUndoStack* stack);

 private:
  std::function<QString()> text_;
};

class AddLayerCommand : public StudioCommand {
 public:
  AddLayerCommand(Document* doc, Layer layer, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  /// The id the layer has in the document (valid after the first redo).
  int layerId() const { return layer_.id; }

 private:
  Document* doc_;
  Layer layer_;
  int row_ = -1;
};

class RemoveLayerCommand : public StudioCommand {
 public:
  RemoveLayerCommand(Document* doc, int id, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  Layer layer_;
  int row_ = -1;
};

class SetVisibilityCommand : public StudioCommand {
 public:
  SetVisibilityCommand(Document* doc, int id, bool visible, QUndoCommand* parent = nullptr);
  void redo() override { doc_->setVisible(id_, visible_); }
  void undo() override { doc_->setVisible(id_, !visible_); }

 private:
  Document* doc_;
  int id_;
  bool visible_;
};

class SetColourCommand : public StudioCommand {
 public:
  SetColourCommand(Document* doc, int id, const QColor& colour, QUndoCommand* parent = nullptr);
  void redo() override { doc_->setColour(id_, new_); }
  void undo() override { doc_->setColour(id_, old_); }
  int id() const override { return 1001; }
  /// Successive colour picks on one layer undo as one step.
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* doc_;
  int id_;
  QColor old_, new_;
};

class RenameLayerCommand : public StudioCommand {
 public:
  RenameLayerCommand(Document* doc, int id, const QString& name, QUndoCommand* parent = nullptr);
  void redo() override { doc_->setName(id_, new_); }
  void undo() override { doc_->setName(id_, old_); }

 private:
  Document* doc_;
  int id_;
  QString old_, new_;
};

/// Replaces a layer's mesh (and point cloud), e.g. after a crop or a scale;
/// `text` names the edit in the Edit menu ("Crop head"); give it as a
/// function (`[] { return tr("Crop head"); }`) for a text that follows
/// the language.
class ReplaceGeometryCommand : public StudioCommand {
 public:
  ReplaceGeometryCommand(Document* doc, int id, std::shared_ptr<const TriangleMesh> mesh,
                         std::shared_ptr<const PointCloud> cloud, bool use_vertex_colours,
                         const QString& text, QUndoCommand* parent = nullptr);
  ReplaceGeometryCommand(Document* doc, int id, std::shared_ptr<const TriangleMesh> mesh,
                         std::shared_ptr<const PointCloud> cloud, bool use_vertex_colours,
                         std::function<QString()> text, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  Document* doc_;
  int id_;
  std::shared_ptr<const TriangleMesh> old_mesh_, new_mesh_;
  std::shared_ptr<const PointCloud> old_cloud_, new_cloud_;
  bool old_vc_ = false, new_vc_ = false;
};

}  // namespace headscan::studio
