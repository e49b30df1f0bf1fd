#include "widgets/document.h"

#include <algorithm>
#include <stdexcept>

namespace headscan::studio {

QString layerKindName(LayerKind kind) {
  switch (kind) {
    case LayerKind::Mesh:
      return Document::tr("Mesh");
    case LayerKind::PointCloud:
      return Document::tr("Point cloud");
    case LayerKind::Session:
      return Document::tr("Session");
    case LayerKind::Selection:
      return Document::tr("Selection");
    case LayerKind::Comparison:
      return Document::tr("Comparison");
  }
  return {};
}

Document::Document(QObject* parent) : QObject(parent) {}

const Layer* Document::find(int id) const {
  auto it =
      std::find_if(layers_.begin(), layers_.end(), [id](const Layer& l) { return l.id == id; });
  return it == layers_.end() ? nullptr : &*it;
}

Layer* Document::findMutable(int id) {
  return const_cast<Layer*>(find(id));
}

int Document::rowOf(int id) const {
  for (int i = 0; i < count(); ++i)
    if (at(i).id == id) return i;
  return -1;
}

std::vector<int> Document::ids() const {
  std::vector<int> out;
  for (const auto& l : layers_)
    out.push_back(l.id);
  return out;
}

void Document::setCurrentLayer(int id) {
  if (id != 0 && !find(id)) id = 0;
  if (id == current_) return;
  current_ = id;
  emit currentLayerChanged(id);
}

int Document::insertLayer(Layer layer, int row) {
  if (layer.id == 0) layer.id = next_id_++;
  next_id_ = std::max(next_id_, layer.id + 1);
  if (row < 0 || row > count()) row = count();
  const int id = layer.id;
  layers_.insert(layers_.begin() + row, std::move(layer));
  emit layerInserted(id, row);
  return id;
}

Layer Document::takeLayer(int id) {
  const int row = rowOf(id);
  if (row < 0) throw std::logic_error("Document::takeLayer: no such layer");
  Layer out = std::move(layers_[static_cast<std::size_t>(row)]);
  layers_.erase(layers_.begin() + row);
  if (current_ == id) {
    current_ = 0;
    emit currentLayerChanged(0);
  }
  emit layerRemoved(id);
  return out;
}

void Document::setVisible(int id, bool visible) {
  if (Layer* l = findMutable(id); l && l->visible != visible) {
    l->visible = visible;
    emit layerChanged(id, Visibility);
  }
}

void Document::setColour(int id, const QColor& colour) {
  if (Layer* l = findMutable(id); l && l->colour != colour) {
    l->colour = colour;
    emit layerChanged(id, Colour);
  }
}

void Document::setName(int id, const QString& name) {
  if (Layer* l = findMutable(id); l && l->name != name) {
    l->name = name;
    emit layerChanged(id, Name);
  }
}

void Document::setGeometry(int id, std::shared_ptr<const TriangleMesh> mesh,
                           std::shared_ptr<const PointCloud> cloud, bool use_vertex_colours) {
  if (Layer* l = findMutable(id)) {
    l->mesh = std::move(mesh);
    l->cloud = std::move(cloud);
    l->use_vertex_colours = use_vertex_colours;
    emit layerChanged(id, Geometry);
  }
}

}  // namespace headscan::studio
