#include "widgets/undo_commands.h"

#include <QUndoStack>

namespace headscan::studio {

void StudioCommand::retranslateStack(const QUndoStack* stack) {
  for (int i = 0; i < stack->count(); ++i)
    // The stack hands out const commands; the text is all that changes.
    if (auto* c = dynamic_cast<StudioCommand*>(const_cast<QUndoCommand*>(stack->command(i))))
      c->retranslate();
}

AddLayerCommand::AddLayerCommand(Document* doc, Layer layer, QUndoCommand* parent)
    : StudioCommand(parent), doc_(doc), layer_(std::move(layer)) {
  // The layer's present name: the bust's default name follows the language.
  setTextFunction([this] {
    const Layer* l = layer_.id ? doc_->find(layer_.id) : nullptr;
    return QObject::tr("Add layer \"%1\"").arg(l ? l->name : layer_.name);
  });
}

void AddLayerCommand::redo() {
  // The id is kept across undo/redo so later commands that name it stay valid.
  layer_.id = doc_->insertLayer(layer_, row_);
  row_ = doc_->rowOf(layer_.id);
  doc_->setCurrentLayer(layer_.id);
}

void AddLayerCommand::undo() {
  layer_ = doc_->takeLayer(layer_.id);
}

RemoveLayerCommand::RemoveLayerCommand(Document* doc, int id, QUndoCommand* parent)
    : StudioCommand(parent), doc_(doc) {
  layer_.id = id;
  const Layer* l = doc->find(id);
  setTextFunction(
      [name = l ? l->name : QString()] { return QObject::tr("Delete layer \"%1\"").arg(name); });
}

void RemoveLayerCommand::redo() {
  row_ = doc_->rowOf(layer_.id);
  if (row_ >= 0) layer_ = doc_->takeLayer(layer_.id);
}

void RemoveLayerCommand::undo() {
  if (row_ < 0) return;
  doc_->insertLayer(layer_, row_);
  doc_->setCurrentLayer(layer_.id);
}

SetVisibilityCommand::SetVisibilityCommand(Document* doc, int id, bool visible,
                                           QUndoCommand* parent)
    : StudioCommand(parent), doc_(doc), id_(id), visible_(visible) {
  const Layer* l = doc->find(id);
  setTextFunction([visible, name = l ? l->name : QString()] {
    return (visible ? QObject::tr("Show \"%1\"") : QObject::tr("Hide \"%1\"")).arg(name);
  });
}

SetColourCommand::SetColourCommand(Document* doc, int id, const QColor& colour,
                                   QUndoCommand* parent)
    : StudioCommand(parent), doc_(doc), id_(id), new_(colour) {
  const Layer* l = doc->find(id);
  old_ = l ? l->colour : colour;
  setTextFunction(
      [name = l ? l->name : QString()] { return QObject::tr("Colour of \"%1\"").arg(name); });
}

bool SetColourCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetColourCommand*>(other);
  if (o->id_ != id_) return false;
  new_ = o->new_;
  return true;
}

RenameLayerCommand::RenameLayerCommand(Document* doc, int id, const QString& name,
                                       QUndoCommand* parent)
    : StudioCommand(parent), doc_(doc), id_(id), new_(name) {
  const Layer* l = doc->find(id);
  old_ = l ? l->name : QString();
  setTextFunction([this] { return QObject::tr("Rename \"%1\" to \"%2\"").arg(old_, new_); });
}

ReplaceGeometryCommand::ReplaceGeometryCommand(Document* doc, int id,
                                               std::shared_ptr<const TriangleMesh> mesh,
                                               std::shared_ptr<const PointCloud> cloud,
                                               bool use_vertex_colours, const QString& text,
                                               QUndoCommand* parent)
    : ReplaceGeometryCommand(doc, id, std::move(mesh), std::move(cloud), use_vertex_colours,
                             std::function<QString()>([text] { return text; }), parent) {}

ReplaceGeometryCommand::ReplaceGeometryCommand(Document* doc, int id,
                                               std::shared_ptr<const TriangleMesh> mesh,
                                               std::shared_ptr<const PointCloud> cloud,
                                               bool use_vertex_colours,
                                               std::function<QString()> text, QUndoCommand* parent)
    : StudioCommand(parent),
      doc_(doc),
      id_(id),
      new_mesh_(std::move(mesh)),
      new_cloud_(std::move(cloud)),
      new_vc_(use_vertex_colours) {
  if (const Layer* l = doc->find(id)) {
    old_mesh_ = l->mesh;
    old_cloud_ = l->cloud;
    old_vc_ = l->use_vertex_colours;
  }
  setTextFunction(std::move(text));
}

void ReplaceGeometryCommand::redo() {
  doc_->setGeometry(id_, new_mesh_, new_cloud_, new_vc_);
}
void ReplaceGeometryCommand::undo() {
  doc_->setGeometry(id_, old_mesh_, old_cloud_, old_vc_);
}

}  // namespace headscan::studio
