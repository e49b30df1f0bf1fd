// Dispatch by extension to the format readers and writers.

#include "engine/io/mesh_io.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "engine/io/io_detail.h"

namespace headscan {

using namespace io_detail;

namespace {

const char* kReadable = "ply, obj, stl, off (meshes), pcd (point clouds)";

[[noreturn]] void unknownExtension(const fs::path& file, const char* what) {
  const std::string ext = file.extension().string();
  throw InputError(file, "unknown extension " + (ext.empty() ? std::string("(none)") : shown(ext)) +
                             "; " + what);
}

}  // namespace

TriangleMesh readMesh(const fs::path& file, MeshReadReport* report) {
  const std::string ext = lowerExtension(file);
  if (ext != "ply" && ext != "obj" && ext != "stl" && ext != "off") {
    if (ext == "pcd") throw InputError(file, "a PCD file is a point cloud, not a mesh");
    unknownExtension(file, (std::string("readable: ") + kReadable).c_str());
  }
  const std::string bytes = readFileBytes(file);
  if (report) report->format = ext;
  if (ext == "ply") return readPly(file, bytes, report);
  if (ext == "obj") return readObj(file, bytes, report);
  if (ext == "stl") return readStl(file, bytes, report);
  return readOff(file, bytes, report);
}

bool isPointCloudFile(const fs::path& file) {
  const std::string ext = lowerExtension(file);
  if (ext == "pcd") return true;
  if (ext != "ply") return false;
  try {
    // A PLY header is a few hundred bytes; 64 KiB covers any with long comments.
    return plyIsPointCloud(file, readFileBytes(file, 64 * 1024));
  } catch (const InputError&) {
    return false;  // readMesh will say what is wrong with it
  }
}

void writeMesh(const fs::path& file, const TriangleMesh& mesh, const MeshWriteOptions& options) {
  const std::string ext = lowerExtension(file);
  if (!std::isfinite(options.scale) || options.scale == 0.0)
    throw InputError(file, "scale must be finite and non-zero");
  std::string bytes;
  if (ext == "ply")
    bytes = writePly(mesh, options);
  else if (ext == "stl")
    bytes = writeStl(mesh, options);
  else if (ext == "obj")
    bytes = writeObj(mesh, options);
  else if (ext == "off")
    bytes = writeOff(mesh, options);
  else
    unknownExtension(file, "writable: ply, stl, obj, off");
  writeFileAtomic(file, bytes);
}

void writePointCloud(const fs::path& file, const PointCloud& cloud,
                     const MeshWriteOptions& options) {
  if (lowerExtension(file) != "ply") unknownExtension(file, "a point cloud is written as .ply");
  if (!std::isfinite(options.scale) || options.scale == 0.0)
    throw InputError(file, "scale must be finite and non-zero");
  writeFileAtomic(file, writePlyPointCloud(cloud, options));
}

}  // namespace headscan
