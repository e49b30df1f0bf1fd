#include "widgets/file_formats.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "widgets/document.h"

namespace headscan::studio {

QStringList readableExtensions() {
  return {QStringLiteral("ply"), QStringLiteral("obj"), QStringLiteral("stl"),
          QStringLiteral("off"), QStringLiteral("pcd")};
}

QString openFilter() {
  return QCoreApplication::translate("FileFormats",
                                     "All supported (*.ply *.obj *.stl *.off *.pcd)") +
         QStringLiteral(";;") +
         QCoreApplication::translate("FileFormats", "PLY meshes and clouds (*.ply)") +
         QStringLiteral(";;") +
         QCoreApplication::translate("FileFormats", "Wavefront OBJ (*.obj)") +
         QStringLiteral(";;") + QCoreApplication::translate("FileFormats", "STL (*.stl)") +
         QStringLiteral(";;") + QCoreApplication::translate("FileFormats", "OFF (*.off)") +
         QStringLiteral(";;") +
         QCoreApplication::translate("FileFormats", "PCL point clouds (*.pcd)");
}

QString saveMeshFilter() {
  return QCoreApplication::translate("FileFormats", "PLY, binary (*.ply)") + QStringLiteral(";;") +
         QCoreApplication::translate("FileFormats", "STL, binary (*.stl)") + QStringLiteral(";;") +
         QCoreApplication::translate("FileFormats", "Wavefront OBJ (*.obj)") +
         QStringLiteral(";;") + QCoreApplication::translate("FileFormats", "OFF (*.off)");
}

QString saveCloudFilter() {
  return QCoreApplication::translate("FileFormats", "PLY, binary (*.ply)");
}

bool isReadable(const QString& path) {
  return readableExtensions().contains(QFileInfo(path).suffix().toLower());
}

LoadedGeometry loadGeometry(const QString& path, const Progress& progress) {
  const std::filesystem::path file = path.toStdString();
  LoadedGeometry out;
  MeshReadReport report;
  progress.report(0.0, "reading");
  if (isPointCloudFile(file)) {
    out.cloud = std::make_shared<PointCloud>(readPointCloud(file, &report));
  } else {
    out.mesh = std::make_shared<TriangleMesh>(readMesh(file, &report));
  }
  progress.checkCancelled();
  out.format = QString::fromStdString(report.format);
  for (const auto& w : report.warnings)
    out.warnings << QString::fromStdString(w);
  progress.report(1.0, "reading");
  return out;
}

void writeLayerGeometry(const Layer& layer, const QString& path) {
  const std::filesystem::path file = path.toStdString();
  if (layer.mesh && !layer.mesh->empty()) {
    writeMesh(file, *layer.mesh);
  } else if (layer.cloud && !layer.cloud->empty()) {
    if (QFileInfo(path).suffix().toLower() != QLatin1String("ply"))
      throw InputError(file, "point clouds are written as .ply");
    writePointCloud(file, *layer.cloud);
  } else {
    throw InputError(layer.name.toStdString(), "the layer has no geometry to save");
  }
}

}  // namespace headscan::studio
