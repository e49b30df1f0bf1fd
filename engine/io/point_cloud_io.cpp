// readPointCloud, apart from mesh_io.cpp because it is the one reader that
// reaches PCL (the PCD reader): an executable that only reads meshes (the
// `headscan` front, see app/CMakeLists.txt) then links no PCL at all.

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "engine/io/io_detail.h"
#include "engine/io/mesh_io.h"

namespace headscan {

using namespace io_detail;

PointCloud readPointCloud(const fs::path& file, MeshReadReport* report) {
  const std::string ext = lowerExtension(file);
  if (report) report->format = ext;
  if (ext == "pcd") return readPcd(file, readFileBytes(file), report);
  if (ext == "ply") return readPlyPointCloud(file, readFileBytes(file), report);
  if (ext == "obj" || ext == "stl" || ext == "off") {
    // A mesh read as a cloud: its vertices, with normals and colours.
    TriangleMesh m = readMesh(file, report);
    PointCloud c;
    c.points = std::move(m.vertices);
    c.normals = std::move(m.normals);
    c.colors = std::move(m.colors);
    return c;
  }
  const std::string shown_ext = file.extension().string();
  throw InputError(file, "unknown extension " +
                             (shown_ext.empty() ? std::string("(none)") : shown(shown_ext)) +
                             "; readable: ply, obj, stl, off (meshes), pcd (point clouds)");
}

}  // namespace headscan
