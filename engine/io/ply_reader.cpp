// PLY reader (Greg Turk's format as documented by Paul Bourke and used by the
// Stanford 3D Scanning Repository): ASCII and binary of either byte order,
// any scalar type for any property, extra properties skipped, polygons
// fan-triangulated, and the `tristrips` element (one list of indices with -1
// restarting a strip) that Cyberware scans such as igea.ply use. assimp 5.2
// reads igea.ply as a single triangle, which is why this reader exists.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "engine/io/io_detail.h"

namespace headscan::io_detail {

namespace {

enum class PType : std::uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };

int typeSize(PType t) {
  switch (t) {
    case PType::I8:
    case PType::U8:
      return 1;
    case PType::I16:
    case PType::U16:
      return 2;
    case PType::I32:
    case PType::U32:
    case PType::F32:
      return 4;
    case PType::F64:
      return 8;
  }
  return 1;
}

bool parseType(std::string_view s, PType& t) {
  static const std::array<std::pair<std::string_view, PType>, 16> names{{
      {"char", PType::I8},
      {"int8", PType::I8},
      {"uchar", PType::U8},
      {"uint8", PType::U8},
      {"short", PType::I16},
      {"int16", PType::I16},
      {"ushort", PType::U16},
      {"uint16", PType::U16},
      {"int", PType::I32},
      {"int32", PType::I32},
      {"uint", PType::U32},
      {"uint32", PType::U32},
      {"float", PType::F32},
      {"float32", PType::F32},
      {"double", PType::F64},
      {"float64", PType::F64},
  }};
  for (const auto& [name, type] : names)
    if (s == name) {
      t = type;
      return true;
    }
  return false;
}

struct Prop {
  std::string name;
  PType type = PType::F32;
  bool list = false;
  PType countType = PType::U8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Prop> props;
};

enum class Format { Ascii, BinaryLE, BinaryBE };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t bodyOffset = 0;
};

std::vector<std::string_view> splitBlank(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i]))
      ++i;
    const std::size_t s = i;
    while (i < line.size() && !isSpace(line[i]))
      ++i;
    if (i > s) out.push_back(line.substr(s, i - s));
  }
  return out;
}

// A header longer than this is not a PLY header; stops a binary file that
// happens to start with "ply" from being scanned to its end line by line.
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

Header parseHeader(const fs::path& file, const std::string& bytes, bool checkSizes = true) {
  if (bytes.size() < 3 || bytes.compare(0, 3, "ply") != 0 ||
      (bytes.size() > 3 && !isSpace(bytes[3])))
    throw InputError(file, "not a PLY file (it does not start with 'ply')");
  Header h;
  bool haveFormat = false;
  std::size_t pos = bytes.find('\n');
  std::size_t lineNo = 1;
  while (true) {
    if (pos == std::string::npos || pos + 1 >= bytes.size() || pos > kMaxHeaderBytes)
      throw InputError(file, "truncated header (no 'end_header' line)");
    const std::size_t start = pos + 1;
    std::size_t stop = bytes.find('\n', start);
    ++lineNo;
    const std::string_view line(bytes.data() + start,
                                (stop == std::string::npos ? bytes.size() : stop) - start);
    const auto tok = splitBlank(line);
    const std::string where = " (header line " + std::to_string(lineNo) + ")";
    if (tok.empty() || tok[0] == "comment" || tok[0] == "obj_info") {
      // nothing to read
    } else if (tok[0] == "end_header") {
      if (stop == std::string::npos) {
        if (checkSizes && !h.elements.empty() &&
            std::any_of(h.elements.begin(), h.elements.end(),
                        [](const Element& e) { return e.count > 0; }))
          throw InputError(file, "truncated body (the file ends after the header)");
        h.bodyOffset = bytes.size();
      } else {
        h.bodyOffset = stop + 1;
      }
      break;
    } else if (tok[0] == "format") {
      if (tok.size() < 2) throw InputError(file, "format line without a format" + where);
      if (tok[1] == "ascii")
        h.format = Format::Ascii;
      else if (tok[1] == "binary_little_endian")
        h.format = Format::BinaryLE;
      else if (tok[1] == "binary_big_endian")
        h.format = Format::BinaryBE;
      else
        throw InputError(file, "unsupported PLY format " + shown(tok[1]) +
                                   " (ascii, binary_little_endian or binary_big_endian)" + where);
      if (tok.size() >= 3 && tok[2] != "1.0")
        throw InputError(file, "unsupported PLY version " + shown(tok[2]) + where);
      haveFormat = true;
    } else if (tok[0] == "element") {
      Element e;
      if (tok.size() != 3 || !parseNumber(tok[2], e.count))
        throw InputError(file, "bad element line " + shown(line) + where);
      e.name = std::string(tok[1]);
      h.elements.push_back(std::move(e));
    } else if (tok[0] == "property") {
      if (h.elements.empty()) throw InputError(file, "property before any element" + where);
      Prop p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.list = true;
        if (!parseType(tok[2], p.countType) || !parseType(tok[3], p.type))
          throw InputError(file, "unknown property type in " + shown(line) + where);
        if (p.countType == PType::F32 || p.countType == PType::F64)
          throw InputError(file, "list count of a floating type in " + shown(line) + where);
        p.name = std::string(tok[4]);
      } else if (tok.size() == 3) {
        if (!parseType(tok[1], p.type))
          throw InputError(file, "unknown property type " + shown(tok[1]) + where);
        p.name = std::string(tok[2]);
      } else {
        throw InputError(file, "bad property line " + shown(line) + where);
      }
      h.elements.back().props.push_back(std::move(p));
    } else {
      throw InputError(file, "unknown header keyword " + shown(tok[0]) + where);
    }
    pos = stop;
  }
  if (!haveFormat) throw InputError(file, "no 'format' line in the PLY header");

  if (!checkSizes) return h;
  // Check the declared counts against the bytes that follow before anything
  // is allocated: a corrupt count must not reserve gigabytes.
  const auto body = static_cast<long double>(bytes.size() - h.bodyOffset);
  long double need = 0;  // binary: bytes; ASCII: tokens, each a digit and a separator
  for (const Element& e : h.elements) {
    long double perItem = 0;
    for (const Prop& p : e.props) {
      if (h.format == Format::Ascii)
        perItem += 1;
      else
        perItem += p.list ? typeSize(p.countType) : typeSize(p.type);
    }
    need += perItem * static_cast<long double>(e.count);
    const long double needBytes = h.format == Format::Ascii ? 2 * need - 1 : need;
    if (needBytes > body)
      throw InputError(file, "header declares " + std::to_string(e.count) + " '" + e.name +
                                 "' elements, more than the file holds (" +
                                 std::to_string(bytes.size() - h.bodyOffset) +
                                 " bytes after the header)");
  }
  return h;
}

// Binary values, either byte order.
class BinarySource {
 public:
  BinarySource(const char* p, const char* end, bool swap) : p_(p), end_(end), swap_(swap) {}
  bool number(PType t, double& v) {
    const int n = typeSize(t);
    if (end_ - p_ < n) return false;
    unsigned char b[8];
    std::memcpy(b, p_, static_cast<std::size_t>(n));
    p_ += n;
    if (swap_) std::reverse(b, b + n);
    switch (t) {
      case PType::I8:
        v = static_cast<std::int8_t>(b[0]);
        break;
      case PType::U8:
        v = b[0];
        break;
      case PType::I16:
        v = load<std::int16_t>(b);
        break;
      case PType::U16:
        v = load<std::uint16_t>(b);
        break;
      case PType::I32:
        v = load<std::int32_t>(b);
        break;
      case PType::U32:
        v = load<std::uint32_t>(b);
        break;
      case PType::F32:
        v = load<float>(b);
        break;
      case PType::F64:
        v = load<double>(b);
        break;
    }
    return true;
  }
  bool atEnd() const { return p_ >= end_; }
  bool isText() const { return false; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  std::string where() const { return ""; }

 private:
  template <typename T>
  static T load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  const char* p_;
  const char* end_;
  bool swap_;
};

// ASCII values: whitespace-separated tokens, parsed with from_chars.
class AsciiSource {
 public:
  AsciiSource(const char* begin, const char* p, const char* end) : s_(begin, end) { s_.p = p; }
  bool number(PType t, double& v) {
    const std::string_view tok = s_.token();
    last_ = tok;
    if (tok.empty()) return false;
    if (t == PType::F32 || t == PType::F64) return parseNumber(tok, v);
    long long i = 0;
    if (parseNumber(tok, i)) {
      v = static_cast<double>(i);
      return true;
    }
    // Some writers print integers as "3.0"; accept integral values.
    return parseNumber(tok, v) && v == std::floor(v);
  }
  bool isText() const { return true; }
  bool atEnd() {
    s_.skipSpace();
    return s_.atEnd();
  }
  std::size_t remaining() const { return static_cast<std::size_t>(s_.end - s_.p); }
  std::string where() const {
    return last_.empty() ? ""
                         : ": bad number " + shown(last_) + " on line " + std::to_string(s_.line());
  }

 private:
  TextScanner s_;
  std::string_view last_;
};

enum class VRole : std::uint8_t { X, Y, Z, NX, NY, NZ, R, G, B, Q, Skip };

VRole vertexRole(const Prop& p) {
  if (p.list) return VRole::Skip;
  const std::string& n = p.name;
  if (n == "x") return VRole::X;
  if (n == "y") return VRole::Y;
  if (n == "z") return VRole::Z;
  if (n == "nx") return VRole::NX;
  if (n == "ny") return VRole::NY;
  if (n == "nz") return VRole::NZ;
  if (n == "red" || n == "r" || n == "diffuse_red") return VRole::R;
  if (n == "green" || n == "g" || n == "diffuse_green") return VRole::G;
  if (n == "blue" || n == "b" || n == "diffuse_blue") return VRole::B;
  if (n == "quality" || n == "scalar_quality") return VRole::Q;
  return VRole::Skip;
}

// Colours come as uchar 0..255, ushort, or float 0..1 (Easy3D's mannequin).
std::uint8_t toColorByte(double v, PType t) {
  double c = v;
  if (t == PType::F32 || t == PType::F64)
    c = v * 255.0;
  else if (t == PType::U16 || t == PType::I16)
    c = v / 257.0;
  if (!(c >= 0)) c = 0;  // NaN too
  if (c > 255) c = 255;
  return static_cast<std::uint8_t>(std::lround(c));
}

// A list value as a vertex index. Values outside int's range (and NaN, from a
// float-typed list) become -2, which finishMesh reports as out of range; a
// plain cast of them is undefined (found by tests/fuzz/fuzz_ply: an ASCII
// index "-9999999999" or "-1e300").
int toIndex(double v) {
  if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max())) return -2;
  return static_cast<int>(v);
}

struct PlyContent {
  TriangleMesh mesh;
  std::size_t shortFaces = 0;        // polygons with fewer than 3 corners
  std::size_t stripDegenerates = 0;  // swap triangles of strips, dropped
  bool hasFaceElement = false;
};

template <typename Source>
[[noreturn]] void failRead(const fs::path& file, Source& src, const Element& e,
                           std::uint64_t item) {
  const std::string pos =
      "element '" + e.name + "' " + std::to_string(item) + " of " + std::to_string(e.count);
  // A binary value only fails to read at the end of the data.
  if (src.atEnd() || !src.isText())
    throw InputError(file, "truncated body: the file ends in " + pos);
  throw InputError(file, "unreadable value in " + pos + src.where());
}

template <typename Source>
void readBody(const fs::path& file, const Header& h, Source& src, bool wantFaces, PlyContent& out) {
  TriangleMesh& m = out.mesh;
  bool haveVertices = false;
  for (const Element& e : h.elements) {
    const bool isVertex = e.name == "vertex" && !haveVertices;
    const bool isFace = wantFaces && (e.name == "face");
    const bool isStrip = wantFaces && (e.name == "tristrips");
    if (e.name == "face" || e.name == "tristrips")
      out.hasFaceElement = out.hasFaceElement || e.count > 0;

    std::vector<VRole> roles(e.props.size(), VRole::Skip);
    int indexProp = -1;
    if (isVertex) {
      if (e.count > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        throw InputError(file, "too many vertices (" + std::to_string(e.count) + ")");
      bool x = false, y = false, z = false, nx = false, ny = false, nz = false, r = false,
           g = false, b = false, q = false;
      for (std::size_t i = 0; i < e.props.size(); ++i) {
        roles[i] = vertexRole(e.props[i]);
        switch (roles[i]) {
          case VRole::X:
            x = true;
            break;
          case VRole::Y:
            y = true;
            break;
          case VRole::Z:
            z = true;
            break;
          case VRole::NX:
            nx = true;
            break;
          case VRole::NY:
            ny = true;
            break;
          case VRole::NZ:
            nz = true;
            break;
          case VRole::R:
            r = true;
            break;
          case VRole::G:
            g = true;
            break;
          case VRole::B:
            b = true;
            break;
          case VRole::Q:
            q = true;
            break;
          case VRole::Skip:
            break;
        }
      }
      if (!(x && y && z)) throw InputError(file, "vertex element lacks x, y or z");
      m.vertices.assign(e.count, Vec3f::Zero());
      if (nx && ny && nz) m.normals.assign(e.count, Vec3f::Zero());
      if (r && g && b) m.colors.assign(e.count, Rgb8::Zero());
      if (q) m.quality.assign(e.count, 0.0f);
      haveVertices = true;
    }
    if (isFace || isStrip) {
      for (std::size_t i = 0; i < e.props.size(); ++i)
        if (e.props[i].list &&
            (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
          indexProp = static_cast<int>(i);
      if (indexProp < 0)
        throw InputError(file, "element '" + e.name + "' has no vertex_indices list");
      if (isFace) m.faces.reserve(m.faces.size() + e.count);
    }

    std::vector<int> poly;
    for (std::uint64_t item = 0; item < e.count; ++item) {
      for (std::size_t pi = 0; pi < e.props.size(); ++pi) {
        const Prop& p = e.props[pi];
        double v = 0;
        if (!p.list) {
          if (!src.number(p.type, v)) failRead(file, src, e, item);
          if (!isVertex) continue;
          const auto vi = static_cast<std::size_t>(item);
          switch (roles[pi]) {
            case VRole::X:
              m.vertices[vi].x() = static_cast<float>(v);
              break;
            case VRole::Y:
              m.vertices[vi].y() = static_cast<float>(v);
              break;
            case VRole::Z:
              m.vertices[vi].z() = static_cast<float>(v);
              break;
            case VRole::NX:
              if (!m.normals.empty()) m.normals[vi].x() = static_cast<float>(v);
              break;
            case VRole::NY:
              if (!m.normals.empty()) m.normals[vi].y() = static_cast<float>(v);
              break;
            case VRole::NZ:
              if (!m.normals.empty()) m.normals[vi].z() = static_cast<float>(v);
              break;
            case VRole::R:
              if (!m.colors.empty()) m.colors[vi][0] = toColorByte(v, p.type);
              break;
            case VRole::G:
              if (!m.colors.empty()) m.colors[vi][1] = toColorByte(v, p.type);
              break;
            case VRole::B:
              if (!m.colors.empty()) m.colors[vi][2] = toColorByte(v, p.type);
              break;
            case VRole::Q:
              m.quality[vi] = static_cast<float>(v);
              break;
            case VRole::Skip:
              break;
          }
          continue;
        }
        double countValue = 0;
        if (!src.number(p.countType, countValue)) failRead(file, src, e, item);
        if (countValue < 0)
          throw InputError(
              file, "negative list length in element '" + e.name + "' " + std::to_string(item));
        // Each list item needs at least one byte; checked before growing
        // anything, and before the conversion, which is undefined for an ASCII
        // count beyond uint64 such as 1.5e71 (found by tests/fuzz/fuzz_ply).
        if (countValue > static_cast<double>(src.remaining()))
          throw InputError(
              file, "truncated body: a list of " +
                        (countValue < 1e15 ? std::to_string(static_cast<std::uint64_t>(countValue))
                                           : std::string("more than 10^15")) +
                        " items in element '" + e.name + "' " + std::to_string(item) +
                        " runs past the end of the file");
        const auto count = static_cast<std::uint64_t>(countValue);
        const bool keep = static_cast<int>(pi) == indexProp;
        if (!keep) {
          for (std::uint64_t k = 0; k < count; ++k)
            if (!src.number(p.type, v)) failRead(file, src, e, item);
          continue;
        }
        if (isFace) {
          poly.clear();
          for (std::uint64_t k = 0; k < count; ++k) {
            if (!src.number(p.type, v)) failRead(file, src, e, item);
            poly.push_back(toIndex(v));
          }
          if (poly.size() < 3) {
            ++out.shortFaces;
            continue;
          }
          for (std::size_t k = 1; k + 1 < poly.size(); ++k)
            m.faces.emplace_back(poly[0], poly[k], poly[k + 1]);
          continue;
        }
        // A strip: every index after the first two closes a triangle with the
        // two before it; odd triangles are flipped so that all keep the
        // strip's orientation. -1 starts a new strip.
        // At most count - 2 triangles; count is bounded by the file size above.
        // Reserving avoids regrowing a 3 MB array (page faults are slow here).
        m.faces.reserve(m.faces.size() + count);
        int a = -1, b = -1;
        std::uint64_t inStrip = 0;
        for (std::uint64_t k = 0; k < count; ++k) {
          if (!src.number(p.type, v)) failRead(file, src, e, item);
          const int c = toIndex(v);
          if (c == -1) {
            inStrip = 0;
            continue;
          }
          if (inStrip >= 2) {
            const bool odd = ((inStrip - 2) & 1U) != 0;
            if (a == b || b == c || a == c)
              ++out.stripDegenerates;
            else if (odd)
              m.faces.emplace_back(b, a, c);
            else
              m.faces.emplace_back(a, b, c);
          }
          a = b;
          b = c;
          ++inStrip;
        }
      }
    }
  }
  if (!haveVertices) throw InputError(file, "no 'vertex' element in the PLY header");
}

PlyContent parsePly(const fs::path& file, const std::string& bytes, bool wantFaces) {
  const Header h = parseHeader(file, bytes);
  PlyContent out;
  const char* begin = bytes.data();
  const char* body = begin + h.bodyOffset;
  const char* end = begin + bytes.size();
  if (h.format == Format::Ascii) {
    AsciiSource src(begin, body, end);
    readBody(file, h, src, wantFaces, out);
  } else {
    const bool hostLittle = std::endian::native == std::endian::little;
    BinarySource src(body, end, (h.format == Format::BinaryLE) != hostLittle);
    readBody(file, h, src, wantFaces, out);
  }
  return out;
}

}  // namespace

TriangleMesh readPly(const fs::path& file, const std::string& bytes, MeshReadReport* report) {
  PlyContent c = parsePly(file, bytes, true);
  if (c.shortFaces > 0)
    warn(report, file,
         std::to_string(c.shortFaces) + " faces with fewer than 3 vertices (skipped)");
  finishMesh(file, c.mesh, report);
  return std::move(c.mesh);
}

PointCloud readPlyPointCloud(const fs::path& file, const std::string& bytes,
                             MeshReadReport* report) {
  PlyContent c = parsePly(file, bytes, false);
  PointCloud cloud;
  const TriangleMesh& m = c.mesh;
  cloud.points.reserve(m.vertices.size());
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    if (!m.vertices[i].allFinite()) {
      ++dropped;
      continue;
    }
    cloud.points.push_back(m.vertices[i]);
    if (m.hasNormals()) cloud.normals.push_back(m.normals[i]);
    if (m.hasColors()) cloud.colors.push_back(m.colors[i]);
  }
  if (dropped > 0)
    warn(report, file,
         "dropped " + std::to_string(dropped) + " of " + std::to_string(m.vertices.size()) +
             " points with non-finite coordinates");
  if (cloud.points.empty()) throw InputError(file, "no finite points");
  return cloud;
}

bool plyIsPointCloud(const fs::path& file, const std::string& head) {
  const Header h = parseHeader(file, head, false);
  for (const Element& e : h.elements)
    if ((e.name == "face" || e.name == "tristrips") && e.count > 0) return false;
  return true;
}

}  // namespace headscan::io_detail
