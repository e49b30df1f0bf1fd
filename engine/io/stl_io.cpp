// STL, ASCII and binary. A binary file is recognised by its size (84 bytes
// of header and count plus 50 per triangle), not by the word "solid": many
// binary writers start their 80-byte header with "solid". Triangles are
// welded into an indexed mesh by exact position, so shared corners become
// shared vertices and the mesh's topology (boundary, manifoldness) is that
// of the surface, not of a triangle soup.

#include <bit>
#include <cstring>
#include <unordered_map>

#include <Eigen/Geometry>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "engine/io/io_detail.h"

namespace headscan::io_detail {

namespace {

struct Key {
  std::uint32_t x, y, z;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ULL;
    h ^= (k.y + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2));
    h ^= (k.z + 0x85EBCA77C2B2AE63ULL + (h << 6) + (h >> 2));
    return static_cast<std::size_t>(h * 0xFF51AFD7ED558CCDULL);
  }
};

std::uint32_t bitsOf(float v) {
  v += 0.0f;  // -0 and +0 are the same point
  return std::bit_cast<std::uint32_t>(v);
}

// Welds corners with identical coordinates into one vertex, in order of first use.
class Welder {
 public:
  explicit Welder(TriangleMesh& m, std::size_t triangles) : m_(m) {
    map_.reserve(triangles / 2 + 16);
    m_.faces.reserve(triangles);
    m_.vertices.reserve(triangles / 2 + 16);
  }
  int vertex(const Vec3f& p) {
    const Key k{bitsOf(p.x()), bitsOf(p.y()), bitsOf(p.z())};
    const auto [it, inserted] = map_.try_emplace(k, static_cast<int>(m_.vertices.size()));
    if (inserted) m_.vertices.push_back(p);
    return it->second;
  }
  void triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c) {
    // Sequenced on purpose: argument evaluation order is unspecified, and
    // vertices are numbered in order of first use.
    const int ia = vertex(a);
    const int ib = vertex(b);
    const int ic = vertex(c);
    m_.faces.emplace_back(ia, ib, ic);
  }

 private:
  TriangleMesh& m_;
  std::unordered_map<Key, int, KeyHash> map_;
};

float loadFloat(const char* p) {
  std::uint32_t u;
  std::memcpy(&u, p, 4);
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  return std::bit_cast<float>(u);
}

std::uint32_t loadU32(const char* p) {
  std::uint32_t u;
  std::memcpy(&u, p, 4);
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  return u;
}

// Text that an ASCII STL is made of; a binary body has NULs and high bytes.
bool looksAscii(const std::string& bytes) {
  const std::size_t n = std::min<std::size_t>(bytes.size(), 4096);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c == 0 || c > 126 || (c < 32 && !isSpace(static_cast<char>(c)))) return false;
  }
  return true;
}

bool startsWithSolid(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && isSpace(bytes[i]))
    ++i;
  return bytes.compare(i, 5, "solid") == 0;
}

TriangleMesh readBinary(const fs::path& file, const std::string& bytes, std::uint32_t n) {
  TriangleMesh m;
  Welder w(m, n);
  const char* p = bytes.data() + 84;
  for (std::uint32_t i = 0; i < n; ++i, p += 50) {
    // The stored facet normal (p[0..11]) is ignored: it is often zero or
    // stale, and the corner order defines the orientation.
    const char* q = p + 12;
    const Vec3f a(loadFloat(q), loadFloat(q + 4), loadFloat(q + 8));
    const Vec3f b(loadFloat(q + 12), loadFloat(q + 16), loadFloat(q + 20));
    const Vec3f c(loadFloat(q + 24), loadFloat(q + 28), loadFloat(q + 32));
    w.triangle(a, b, c);
  }
  (void)file;
  return m;
}

TriangleMesh readAscii(const fs::path& file, const std::string& bytes, MeshReadReport* report) {
  TriangleMesh m;
  // About 250 bytes per facet in typical files: a reservation, not a limit.
  Welder w(m, bytes.size() / 200);
  TextScanner s(bytes.data(), bytes.data() + bytes.size());
  const std::string_view first = s.token();
  if (first != "solid")
    throw InputError(file, "not an STL file (no 'solid' and wrong size for binary)");
  s.skipLine();  // the solid's name
  Vec3f corner[3];
  int corners = 0;
  bool inFacet = false;
  bool ended = false;
  std::size_t facets = 0;
  while (true) {
    const std::string_view t = s.token();
    if (t.empty()) break;
    if (t == "vertex") {
      if (!inFacet)
        throw InputError(file, "'vertex' outside a facet on line " + std::to_string(s.line()));
      Vec3f v;
      for (int k = 0; k < 3; ++k) {
        const std::string_view num = s.token();
        if (num.empty())
          throw InputError(file,
                           "truncated body: the file ends inside facet " + std::to_string(facets));
        if (!parseNumber(num, v[k]))
          throw InputError(file,
                           "bad number " + shown(num) + " on line " + std::to_string(s.line()));
      }
      if (corners >= 3)
        throw InputError(file, "facet " + std::to_string(facets) +
                                   " has more than 3 vertices (line " + std::to_string(s.line()) +
                                   ")");
      corner[corners++] = v;
    } else if (t == "facet") {
      if (inFacet)
        throw InputError(file, "'facet' inside a facet on line " + std::to_string(s.line()));
      inFacet = true;
      corners = 0;
      s.skipLine();  // "normal nx ny nz": ignored like the binary normal
    } else if (t == "endfacet") {
      if (!inFacet || corners != 3)
        throw InputError(file, "facet " + std::to_string(facets) + " has " +
                                   std::to_string(corners) + " vertices, not 3 (line " +
                                   std::to_string(s.line()) + ")");
      w.triangle(corner[0], corner[1], corner[2]);
      inFacet = false;
      ++facets;
    } else if (t == "outer" || t == "loop" || t == "endloop") {
      // structure only
    } else if (t == "endsolid") {
      ended = true;
      s.skipLine();
      // A second solid may follow (some exporters write one per part).
      const std::string_view next = s.token();
      if (next.empty()) break;
      if (next != "solid")
        throw InputError(file, "unexpected " + shown(next) + " after endsolid on line " +
                                   std::to_string(s.line()));
      ended = false;
      s.skipLine();
    } else {
      throw InputError(file, "unexpected " + shown(t) + " on line " + std::to_string(s.line()));
    }
  }
  if (inFacet)
    throw InputError(file, "truncated body: the file ends inside facet " + std::to_string(facets));
  if (!ended) warn(report, file, "no 'endsolid' line: the file may be truncated");
  return m;
}

}  // namespace

TriangleMesh readStl(const fs::path& file, const std::string& bytes, MeshReadReport* report) {
  TriangleMesh m;
  if (bytes.size() >= 84) {
    const std::uint32_t n = loadU32(bytes.data() + 80);
    if (84 + 50 * static_cast<std::uint64_t>(n) == bytes.size()) {
      m = readBinary(file, bytes, n);
      finishMesh(file, m, report);
      return m;
    }
  }
  if (startsWithSolid(bytes) && looksAscii(bytes)) {
    m = readAscii(file, bytes, report);
    finishMesh(file, m, report);
    return m;
  }
  if (bytes.size() < 84)
    throw InputError(file, "truncated header: " + std::to_string(bytes.size()) +
                               " bytes, too short for a binary STL and not ASCII STL");
  const std::uint32_t n = loadU32(bytes.data() + 80);
  throw InputError(file, "binary STL triangle count " + std::to_string(n) + " needs " +
                             std::to_string(84 + 50 * static_cast<std::uint64_t>(n)) +
                             " bytes, but the file has " + std::to_string(bytes.size()));
}

std::string writeStl(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  const auto s = static_cast<float>(options.scale);
  auto pos = [&](int i) -> Vec3f {
    return options.scale != 1.0 ? Vec3f(mesh.vertices[i] * s) : mesh.vertices[i];
  };
  auto normalOf = [&](const Vec3f& a, const Vec3f& b, const Vec3f& c) -> Vec3f {
    const Vec3d n = (b - a).cast<double>().cross((c - a).cast<double>());
    const double len = n.norm();
    return len > 0 ? Vec3f((n / len).cast<float>()) : Vec3f::Zero();
  };
  if (options.binary) {
    std::string out(84 + 50 * mesh.faces.size(), '\0');
    // The header must not start with "solid", or readers that trust the
    // keyword take the file for ASCII.
    std::string head = "binary STL written by headscan";
    if (!options.comment.empty()) head += ": " + options.comment;
    std::memcpy(out.data(), head.data(), std::min<std::size_t>(head.size(), 80));
    const auto n = static_cast<std::uint32_t>(mesh.faces.size());
    auto putU32 = [](char* p, std::uint32_t v) {
      if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
      std::memcpy(p, &v, 4);
    };
    auto putF = [&](char*& p, float v) {
      putU32(p, std::bit_cast<std::uint32_t>(v));
      p += 4;
    };
    putU32(out.data() + 80, n);
    char* p = out.data() + 84;
    for (const Vec3i& f : mesh.faces) {
      const Vec3f a = pos(f[0]), b = pos(f[1]), c = pos(f[2]);
      const Vec3f nn = normalOf(a, b, c);
      for (const Vec3f* v : {&nn, &a, &b, &c})
        for (int k = 0; k < 3; ++k)
          putF(p, (*v)[k]);
      p += 2;  // attribute byte count: zero
    }
    return out;
  }
  std::string out = "solid headscan\n";
  out.reserve(mesh.faces.size() * 220 + 64);
  auto vec = [&](const Vec3f& v) {
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendFloat(out, v[k]);
    }
    out += '\n';
  };
  for (const Vec3i& f : mesh.faces) {
    const Vec3f a = pos(f[0]), b = pos(f[1]), c = pos(f[2]);
    out += "facet normal";
    vec(normalOf(a, b, c));
    out += "outer loop\n";
    for (const Vec3f* v : {&a, &b, &c}) {
      out += "vertex";
      vec(*v);
    }
    out += "endloop\nendfacet\n";
  }
  out += "endsolid headscan\n";
  return out;
}

}  // namespace headscan::io_detail
