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
// Counts in a header are checked against the file's size before anything is
// allocated, so a corrupt count cannot reserve gigabytes.
//
// Stable parts of the messages ("<file>: <reason>"), for callers and tests:
// "no such file", "is a directory", "cannot open for reading (Permission
// denied)", "empty file", "unknown extension", "truncated header", "truncated
// body", "more than the file holds", "out of range", "non-finite coordinate",
// "unsupported PLY format", "binary STL triangle count N needs B bytes".
//
// PLY, OBJ, STL and OFF are parsed by this project's own code: assimp 5.2
// reads igea.ply's `tristrips` element as a single triangle, and is 3 to 15
// times slower on the bundled heads (bench/mesh_io). PCD goes through PCL.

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
/// and for STL from the content (binary when the size is 84 + 50 n for the
/// count n it stores, else ASCII). STL corners are welded by exact position,
/// so the result is indexed. Polygons are fan-triangulated; triangle strips
/// alternate winding and drop their degenerate (swap) triangles.
/// @throws InputError for a missing, unreadable or malformed file, a file
/// without faces, a non-finite vertex or an index out of range.
TriangleMesh readMesh(const std::filesystem::path& file, MeshReadReport* report = nullptr);

/// Reads a point cloud: .pcd, or the vertex element of a .ply (its faces, if
/// any, ignored); .obj/.stl/.off give their mesh's vertices. Points with
/// non-finite coordinates are dropped (PCD clouds mark missing depth with
/// NaN) and counted in a warning; colours and normals come along when the
/// file has them (PCD `rgb`/`rgba`, `normal_x/y/z`).
/// @throws InputError as readMesh, and when no finite point is left.
PointCloud readPointCloud(const std::filesystem::path& file, MeshReadReport* report = nullptr);

/// True when the file is a point cloud rather than a mesh (.pcd, or a PLY
/// without faces), judged from the extension and the header only.
bool isPointCloudFile(const std::filesystem::path& file);

struct MeshWriteOptions {
  double scale = 1.0;   // positions are multiplied by this on output
  bool binary = true;   // PLY and STL: binary (default) or ASCII
  std::string comment;  // a header comment where the format has one
};

/// Writes by extension: .ply (normals, colours, `property float quality`),
/// .stl (facet normals recomputed, header never starts with "solid"), .obj
/// (colours as "v x y z r g b"), .off (COFF with colours). Floats are printed
/// in their shortest exact form, so every format reads back the same
/// positions. The file is written under a temporary name and renamed.
/// @throws InputError when the file cannot be written, the extension is
/// unknown, or the scale is zero or not finite.
void writeMesh(const std::filesystem::path& file, const TriangleMesh& mesh,
               const MeshWriteOptions& options = {});

/// Writes a point cloud as binary PLY (normals and colours when present).
void writePointCloud(const std::filesystem::path& file, const PointCloud& cloud,
                     const MeshWriteOptions& options = {});

}  // namespace headscan
