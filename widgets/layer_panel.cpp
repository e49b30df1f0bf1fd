#include "widgets/layer_panel.h"

#include <QEvent>
#include <QHeaderView>
#include <QMenu>
#include <QPainter>
#include <QPixmap>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "widgets/document.h"
#include "widgets/undo_commands.h"

namespace headscan::studio {

namespace {
constexpr int kIdRole = Qt::UserRole + 1;

QIcon swatch(const QColor& c, bool vertex_colours) {
  QPixmap pm(16, 16);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  if (vertex_colours) {
    QLinearGradient g(0, 0, 16, 0);
    g.setColorAt(0, QColor(40, 70, 220));
    g.setColorAt(0.5, QColor(60, 200, 80));
    g.setColorAt(1, QColor(220, 50, 40));
    p.setBrush(g);
  } else {
    p.setBrush(c);
  }
  p.setPen(QColor(60, 60, 60));
  p.drawRect(1, 1, 13, 13);
  p.end();
  // The same pixmap when selected: the style's selected tint greyed the
  // swatch of the current layer, whose colour is the one looked for.
  QIcon icon;
  icon.addPixmap(pm, QIcon::Normal);
  icon.addPixmap(pm, QIcon::Selected);
  icon.addPixmap(pm, QIcon::Active);
  return icon;
}
}  // namespace

LayerPanel::LayerPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName(QStringLiteral("layerTree"));
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Layer"), tr("Kind")});
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  layout->addWidget(tree_);

  connect(doc, &Document::layerInserted, this, [this] { rebuild(); });
  connect(doc, &Document::layerRemoved, this, [this] { rebuild(); });
  connect(doc, &Document::layerChanged, this, [this](int id, int) { refreshItem(id); });
  connect(doc, &Document::currentLayerChanged, this, [this](int id) {
    if (updating_) return;
    updating_ = true;
    tree_->setCurrentItem(itemFor(id));
    updating_ = false;
  });
  connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (updating_ || !doc_) return;
    updating_ = true;
    doc_->setCurrentLayer(item ? item->data(0, kIdRole).toInt() : 0);
    updating_ = false;
  });
  connect(tree_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (updating_ || !doc_ || column != 0) return;
    const int id = item->data(0, kIdRole).toInt();
    const Layer* l = doc_->find(id);
    if (!l) return;
    const bool visible = item->checkState(0) == Qt::Checked;
    if (visible != l->visible) doc_->undoStack()->push(new SetVisibilityCommand(doc_, id, visible));
    const QString name = item->text(0).trimmed();
    if (!name.isEmpty() && name != l->name)
      doc_->undoStack()->push(new RenameLayerCommand(doc_, id, name));
    else if (name.isEmpty())
      refreshItem(id);
  });
  connect(tree_, &QTreeWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
    QTreeWidgetItem* item = tree_->itemAt(pos);
    if (!item) return;
    const int id = item->data(0, kIdRole).toInt();
    QMenu menu(this);
    menu.addAction(tr("Rename"), this, [this, item] { tree_->editItem(item, 0); });
    menu.addAction(tr("Colour…"), this, [this, id] { emit colourRequested(id); });
    menu.addSeparator();
    menu.addAction(tr("Delete"), this, [this, id] { emit deleteRequested(id); });
    menu.exec(tree_->viewport()->mapToGlobal(pos));
  });
  rebuild();
}

void LayerPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    tree_->setHeaderLabels({tr("Layer"), tr("Kind")});
    rebuild();
  }
  QWidget::changeEvent(event);
}

QTreeWidgetItem* LayerPanel::itemFor(int id) const {
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    if (tree_->topLevelItem(i)->data(0, kIdRole).toInt() == id) return tree_->topLevelItem(i);
  return nullptr;
}

void LayerPanel::rebuild() {
  updating_ = true;
  tree_->clear();
  // Top of the list is the last layer added, as in image editors.
  for (int row = doc_->count() - 1; row >= 0; --row) {
    auto* item = new QTreeWidgetItem(tree_);
    item->setData(0, kIdRole, doc_->at(row).id);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsUserCheckable |
                   Qt::ItemIsEditable);
  }
  updating_ = false;
  for (int id : doc_->ids())
    refreshItem(id);
  updating_ = true;
  tree_->setCurrentItem(itemFor(doc_->currentLayer()));
  updating_ = false;
}

void LayerPanel::refreshItem(int id) {
  QTreeWidgetItem* item = itemFor(id);
  const Layer* l = doc_->find(id);
  if (!item || !l) return;
  updating_ = true;
  item->setText(0, l->name);
  item->setToolTip(0, l->source.isEmpty() ? l->name : l->source);
  item->setCheckState(0, l->visible ? Qt::Checked : Qt::Unchecked);
  item->setIcon(0, swatch(l->colour, l->use_vertex_colours));
  item->setText(1, layerKindName(l->kind));
  updating_ = false;
}

}  // namespace headscan::studio
