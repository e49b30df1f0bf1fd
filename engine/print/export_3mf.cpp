// 3MF as a stored ZIP (see export_3mf.h).

#include "engine/print/export_3mf.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <vector>

#include "engine/core/error.h"

namespace headscan {

namespace {

const std::array<std::uint32_t, 256>& crcTable() {
  static const std::array<std::uint32_t, 256> t = [] {
    std::array<std::uint32_t, 256> a{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k)
        c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      a[n] = c;
    }
    return a;
  }();
  return t;
}

void put16(std::string& b, std::uint32_t v) {
  b.push_back(static_cast<char>(v & 0xff));
  b.push_back(static_cast<char>((v >> 8) & 0xff));
}
void put32(std::string& b, std::uint32_t v) {
  put16(b, v & 0xffff);
  put16(b, v >> 16);
}

std::string modelXml(const TriangleMesh& mesh, double scale) {
  std::string x;
  x.reserve(mesh.vertices.size() * 60 + mesh.faces.size() * 50 + 1024);
  x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<model unit=\"millimeter\" xml:lang=\"en-US\" "
       "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
       " <metadata name=\"Application\">headscan</metadata>\n"
       " <resources>\n  <object id=\"1\" type=\"model\">\n   <mesh>\n    <vertices>\n";
  char buf[160];
  for (const auto& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "     <vertex x=\"%.6g\" y=\"%.6g\" z=\"%.6g\"/>\n",
                  v.x() * scale, v.y() * scale, v.z() * scale);
    x += buf;
  }
  x += "    </vertices>\n    <triangles>\n";
  for (const auto& f : mesh.faces) {
    std::snprintf(buf, sizeof buf, "     <triangle v1=\"%d\" v2=\"%d\" v3=\"%d\"/>\n", f[0], f[1],
                  f[2]);
    x += buf;
  }
  x += "    </triangles>\n   </mesh>\n  </object>\n </resources>\n"
       " <build>\n  <item objectid=\"1\"/>\n </build>\n</model>\n";
  return x;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  const auto& t = crcTable();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i)
    crc = t[(crc ^ p[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

void write3mf(const std::filesystem::path& file, const TriangleMesh& mesh, double scale) {
  if (mesh.faces.empty()) throw InputError(file, "no triangles to write");
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError(file, "the scale must be positive");
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) throw InputError(file, "a vertex is not finite");
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || f[k] >= nv) throw InputError(file, "a face index is out of range");

  struct Entry {
    std::string name, data;
    std::uint32_t crc = 0, offset = 0;
  };
  std::vector<Entry> entries(3);
  entries[0].name = "[Content_Types].xml";
  entries[0].data =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\n"
      " <Default Extension=\"rels\" "
      "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\n"
      " <Default Extension=\"model\" "
      "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>\n"
      "</Types>\n";
  entries[1].name = "_rels/.rels";
  entries[1].data =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\n"
      " <Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
      "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>\n"
      "</Relationships>\n";
  entries[2].name = "3D/3dmodel.model";
  entries[2].data = modelXml(mesh, scale);

  // 1980-01-01 00:00 in DOS time: the same bytes for the same mesh.
  const std::uint32_t dosTime = 0, dosDate = (0u << 9) | (1u << 5) | 1u;
  std::string zip;
  std::size_t total = 0;
  for (const auto& e : entries)
    total += e.data.size() + 2 * e.name.size() + 128;
  if (total >= std::numeric_limits<std::uint32_t>::max())
    throw InputError(file, "the 3MF would exceed 4 GiB (ZIP64 is not written); use STL");
  zip.reserve(total);
  for (auto& e : entries) {
    e.crc = crc32(e.data.data(), e.data.size());
    e.offset = static_cast<std::uint32_t>(zip.size());
    put32(zip, 0x04034b50);  // local file header
    put16(zip, 20);          // version needed: 2.0
    put16(zip, 0);           // flags
    put16(zip, 0);           // method: stored
    put16(zip, dosTime);
    put16(zip, dosDate);
    put32(zip, e.crc);
    put32(zip, static_cast<std::uint32_t>(e.data.size()));
    put32(zip, static_cast<std::uint32_t>(e.data.size()));
    put16(zip, static_cast<std::uint32_t>(e.name.size()));
    put16(zip, 0);
    zip += e.name;
    zip += e.data;
  }
  const std::uint32_t cdOffset = static_cast<std::uint32_t>(zip.size());
  for (const auto& e : entries) {
    put32(zip, 0x02014b50);  // central directory header
    put16(zip, 20);          // made by
    put16(zip, 20);          // needed
    put16(zip, 0);
    put16(zip, 0);
    put16(zip, dosTime);
    put16(zip, dosDate);
    put32(zip, e.crc);
    put32(zip, static_cast<std::uint32_t>(e.data.size()));
    put32(zip, static_cast<std::uint32_t>(e.data.size()));
    put16(zip, static_cast<std::uint32_t>(e.name.size()));
    put16(zip, 0);  // extra
    put16(zip, 0);  // comment
    put16(zip, 0);  // disk
    put16(zip, 0);  // internal attributes
    put32(zip, 0);  // external attributes
    put32(zip, e.offset);
    zip += e.name;
  }
  const std::uint32_t cdSize = static_cast<std::uint32_t>(zip.size()) - cdOffset;
  put32(zip, 0x06054b50);  // end of central directory
  put16(zip, 0);
  put16(zip, 0);
  put16(zip, static_cast<std::uint32_t>(entries.size()));
  put16(zip, static_cast<std::uint32_t>(entries.size()));
  put32(zip, cdSize);
  put32(zip, cdOffset);
  put16(zip, 0);

  const std::filesystem::path tmp = file.string() + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(file, "cannot create the file");
    out.write(zip.data(), static_cast<std::streamsize>(zip.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(file, "write failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(file, "cannot replace the file: " + ec.message());
  }
}

}  // namespace headscan
