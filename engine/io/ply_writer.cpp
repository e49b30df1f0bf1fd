// PLY writer: binary little-endian by default (what MeshLab, CloudCompare and
// Blender read fastest), ASCII on request. Per-vertex quality is written as
// `property float quality`, the name MeshLab maps to its vertex quality.

#include <bit>
#include <cstring>

#include "engine/io/formats.h"
#include "engine/io/io_detail.h"

namespace headscan::io_detail {

namespace {

struct Layout {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  bool normals = false;
  bool colors = false;
  bool quality = false;
  bool withFaces = true;
};

std::string header(const Layout& l, const MeshWriteOptions& o) {
  std::string h = "ply\nformat ";
  h += o.binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
  h += "comment written by headscan\n";
  if (!o.comment.empty()) {
    // A newline inside a comment would end the header line early.
    std::string c = o.comment;
    for (char& ch : c)
      if (ch == '\n' || ch == '\r') ch = ' ';
    h += "comment " + c + "\n";
  }
  h += "element vertex " + std::to_string(l.vertices) + "\n";
  h += "property float x\nproperty float y\nproperty float z\n";
  if (l.normals) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (l.colors) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (l.quality) h += "property float quality\n";
  if (l.withFaces) {
    h += "element face " + std::to_string(l.faces) + "\n";
    h += "property list uchar int vertex_indices\n";
  }
  h += "end_header\n";
  return h;
}

template <typename T>
void put(char*& p, T v) {
  if constexpr (std::endian::native == std::endian::big && sizeof(T) > 1) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(p, b, sizeof(T));
  } else {
    std::memcpy(p, &v, sizeof(T));
  }
  p += sizeof(T);
}

std::string writeAny(const std::vector<Vec3f>& pos, const std::vector<Vec3f>* normals,
                     const std::vector<Rgb8>* colors, const std::vector<float>* quality,
                     const std::vector<Vec3i>* faces, const MeshWriteOptions& o) {
  Layout l;
  l.vertices = pos.size();
  l.normals = normals && normals->size() == pos.size() && !pos.empty();
  l.colors = colors && colors->size() == pos.size() && !pos.empty();
  l.quality = quality && quality->size() == pos.size() && !pos.empty();
  l.withFaces = faces != nullptr;
  l.faces = faces ? faces->size() : 0;
  std::string out = header(l, o);
  const auto s = static_cast<float>(o.scale);
  const bool scaled = o.scale != 1.0;
  auto position = [&](std::size_t i) -> Vec3f { return scaled ? Vec3f(pos[i] * s) : pos[i]; };

  if (o.binary) {
    const std::size_t vsize = 12 + (l.normals ? 12 : 0) + (l.colors ? 3 : 0) + (l.quality ? 4 : 0);
    const std::size_t head = out.size();
    out.resize(head + vsize * l.vertices + 13 * l.faces);
    char* p = out.data() + head;
    for (std::size_t i = 0; i < l.vertices; ++i) {
      const Vec3f v = position(i);
      put(p, v.x());
      put(p, v.y());
      put(p, v.z());
      if (l.normals) {
        const Vec3f& n = (*normals)[i];
        put(p, n.x());
        put(p, n.y());
        put(p, n.z());
      }
      if (l.colors) {
        const Rgb8& c = (*colors)[i];
        put(p, c[0]);
        put(p, c[1]);
        put(p, c[2]);
      }
      if (l.quality) put(p, (*quality)[i]);
    }
    for (std::size_t f = 0; f < l.faces; ++f) {
      const Vec3i& t = (*faces)[f];
      put(p, static_cast<std::uint8_t>(3));
      put(p, static_cast<std::int32_t>(t[0]));
      put(p, static_cast<std::int32_t>(t[1]));
      put(p, static_cast<std::int32_t>(t[2]));
    }
    return out;
  }

  out.reserve(out.size() + 40 * l.vertices + 24 * l.faces);
  for (std::size_t i = 0; i < l.vertices; ++i) {
    const Vec3f v = position(i);
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      appendFloat(out, v[k]);
    }
    if (l.normals)
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        appendFloat(out, (*normals)[i][k]);
      }
    if (l.colors)
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        appendInt(out, (*colors)[i][k]);
      }
    if (l.quality) {
      out += ' ';
      appendFloat(out, (*quality)[i]);
    }
    out += '\n';
  }
  for (std::size_t f = 0; f < l.faces; ++f) {
    out += '3';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendInt(out, (*faces)[f][k]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace

std::string writePly(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  return writeAny(mesh.vertices, &mesh.normals, &mesh.colors, &mesh.quality, &mesh.faces, options);
}

std::string writePlyPointCloud(const PointCloud& cloud, const MeshWriteOptions& options) {
  return writeAny(cloud.points, &cloud.normals, &cloud.colors, nullptr, nullptr, options);
}

}  // namespace headscan::io_detail
