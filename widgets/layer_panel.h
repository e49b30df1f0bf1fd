#pragma once
// The list of layers: a check box per layer for visibility, a colour swatch,
// rename in place, a context menu. Every edit is pushed as an undo command.

#include <QPointer>
#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;

namespace headscan::studio {

class Document;

class LayerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LayerPanel(Document* doc, QWidget* parent = nullptr);
  QTreeWidget* tree() const { return tree_; }

 protected:
  void changeEvent(QEvent* event) override;

 signals:
  /// The user asked to change the current layer's colour / delete it.
  void colourRequested(int id);
  void deleteRequested(int id);

 private:
  void rebuild();
  void refreshItem(int id);
  QTreeWidgetItem* itemFor(int id) const;

  QPointer<Document> doc_;
  QTreeWidget* tree_;
  bool updating_ = false;
};

}  // namespace headscan::studio
