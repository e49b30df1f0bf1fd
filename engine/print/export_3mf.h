#pragma once
// 3MF export (3MF Consortium, "3D Manufacturing Format, core specification"
// 1.2): an OPC package, i.e. a ZIP holding [Content_Types].xml, _rels/.rels
// and 3D/3dmodel.model with one mesh object in millimetres. The ZIP is
// written "stored" (no compression), its CRC-32 computed here (the ZIP
// APPNOTE's polynomial 0xEDB88320); slicers read it as they read any 3MF.

#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/core/mesh.h"

namespace headscan {

/// Writes `mesh` as a 3MF file; positions are multiplied by `scale` (1000 for
/// an engine mesh in metres) and written in millimetres. The file is written
/// beside the target and renamed over it, so a failed write leaves no half
/// file. @throws InputError naming `file` when the mesh has no faces, a
/// vertex is not finite, a face index is out of range, the package would
/// exceed 4 GiB (no ZIP64), or the file cannot be written.
void write3mf(const std::filesystem::path& file, const TriangleMesh& mesh, double scale = 1000.0);

/// CRC-32 of `size` bytes (ZIP, PNG and zlib's crc32), continuing from `crc`.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace headscan
