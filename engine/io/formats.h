#pragma once
// Internal: one reader/writer pair per format, dispatched by mesh_io.cpp.
// Readers get the file's bytes (already checked to exist and be non-empty)
// and the path for messages; writers return the bytes to write.

#include <filesystem>
#include <string>

#include "engine/core/mesh.h"
#include "engine/io/mesh_io.h"

namespace headscan::io_detail {

namespace fs = std::filesystem;

// PLY (ply_reader.cpp, ply_writer.cpp)
TriangleMesh readPly(const fs::path& file, const std::string& bytes, MeshReadReport* report);
PointCloud readPlyPointCloud(const fs::path& file, const std::string& bytes,
                             MeshReadReport* report);
/// From the header only (`head` may be just the file's first bytes): true
/// when no face or tristrips element has a non-zero count.
bool plyIsPointCloud(const fs::path& file, const std::string& head);
std::string writePly(const TriangleMesh& mesh, const MeshWriteOptions& options);
std::string writePlyPointCloud(const PointCloud& cloud, const MeshWriteOptions& options);

// OBJ (obj_io.cpp)
TriangleMesh readObj(const fs::path& file, const std::string& bytes, MeshReadReport* report);
std::string writeObj(const TriangleMesh& mesh, const MeshWriteOptions& options);

// STL (stl_io.cpp)
TriangleMesh readStl(const fs::path& file, const std::string& bytes, MeshReadReport* report);
std::string writeStl(const TriangleMesh& mesh, const MeshWriteOptions& options);

// OFF (off_io.cpp)
TriangleMesh readOff(const fs::path& file, const std::string& bytes, MeshReadReport* report);
std::string writeOff(const TriangleMesh& mesh, const MeshWriteOptions& options);

// PCD (pcd_reader.cpp, the only file that includes PCL; it is a library of
// its own and uses only inline helpers of io_detail.h, hence `bytes` here).
PointCloud readPcd(const fs::path& file, const std::string& bytes, MeshReadReport* report);

}  // namespace headscan::io_detail
