#pragma once
// Reading and writing meshes and point clouds.
//
// Readers: PLY (ASCII, binary little/big endian, extra properties, faces as
// lists or as one `tristrips` element with -1 restarts), OBJ (comments,
// materials ignored, polygons fan-triangulated, negative indices), STL (ASCII
// and binary), OFF; point clouds from PCD (every PCL encoding, including
// binary_compressed) and PLY with vertices only. Writers: binary PLY (with
// normals, colours and per-vertex quality), binary STL, OBJ, ASCII OFF.
//
// Units are not converted: a mesh keeps the units of its file. `scale` in
// MeshWriteOptions multiplies positions on the way out (1000 writes a mesh
// in metres as an STL in millimetres).
//
// Every reader validates what it reads and throws InputError naming the file
// and the problem (truncated, counts larger than the file, indices out of
// range, non-finite coordinates, not a regular file, unreadable). Problems a
// user can live with (zero-area faces, unused vertices) become warnings.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/mesh.h"

namespace headscan {

struct MeshReadReport {
  std::string format;                 // "ply", "obj", "stl", "off", "pcd"
  std::vector<std::string> warnings;  // each names the file
};

/// Reads a triangle mesh; the format comes from the extension (case-insensitive),
/// and for STL from the content (ASCII or binary).
/// @throws InputError for a missing, unreadable or malformed file.
TriangleMesh readMesh(const std::filesystem::path& file, MeshReadReport* report = nullptr);

/// Reads a point cloud: .pcd, or .ply whose vertex element has no faces.
/// Points with non-finite coordinates are dropped (PCD clouds mark missing
/// depth with NaN) and counted in a warning.
PointCloud readPointCloud(const std::filesystem::path& file, MeshReadReport* report = nullptr);

/// True when the file is a point cloud rather than a mesh (.pcd, or a PLY
/// without faces), judged from the extension and the header only.
bool isPointCloudFile(const std::filesystem::path& file);

struct MeshWriteOptions {
  double scale = 1.0;   // positions are multiplied by this on output
  bool binary = true;   // PLY and STL: binary (default) or ASCII
  std::string comment;  // a header comment where the format has one
};

/// Writes by extension: .ply, .stl, .obj, .off.
/// @throws InputError when the file cannot be written or the extension is unknown.
void writeMesh(const std::filesystem::path& file, const TriangleMesh& mesh,
               const MeshWriteOptions& options = {});

/// Writes a point cloud as binary PLY (normals and colours when present).
void writePointCloud(const std::filesystem::path& file, const PointCloud& cloud,
                     const MeshWriteOptions& options = {});

}  // namespace headscan
