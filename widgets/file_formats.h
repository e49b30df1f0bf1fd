#pragma once
// The file formats of the engine (engine/io/mesh_io.h) as file-dialog
// filters, and loading/saving a layer's geometry through the engine.

#include <QString>
#include <QStringList>
#include <memory>

#include "engine/core/mesh.h"
#include "engine/core/progress.h"

namespace headscan::studio {

struct Layer;

/// Extensions the engine reads (lower case, no dot).
QStringList readableExtensions();
/// "All supported (*.ply *.obj ...);;PLY (*.ply);;..." for QFileDialog.
QString openFilter();
/// Mesh formats the engine writes; point clouds are written as PLY.
QString saveMeshFilter();
QString saveCloudFilter();
/// True when `path`'s extension is one the engine reads.
bool isReadable(const QString& path);

struct LoadedGeometry {
  std::shared_ptr<TriangleMesh> mesh;  // exactly one of mesh / cloud is set
  std::shared_ptr<PointCloud> cloud;
  QString format;
  QStringList warnings;
};

/// Reads a mesh or a point cloud (decided by the engine from the file).
/// Runs on a worker. @throws InputError naming the file.
LoadedGeometry loadGeometry(const QString& path, const Progress& progress);

/// Writes the layer's mesh (.ply .stl .obj .off) or cloud (.ply).
/// @throws InputError when the layer has no geometry or the file cannot be written.
void writeLayerGeometry(const Layer& layer, const QString& path);

}  // namespace headscan::studio
