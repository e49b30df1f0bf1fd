// Geomview OFF (ASCII): "[ST][C][N]OFF", counts, vertex lines
// "x y z [nx ny nz] [r g b [a]] [s t]", face lines "n i0 .. in-1 [colour]".
// Read line by line because a face line may end with a colour whose length
// the header does not give. 4D and binary OFF are not supported.

#include <cmath>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "engine/io/io_detail.h"

namespace headscan::io_detail {

namespace {

// The next line with content, comments cut off; false at the end of the file.
bool nextLine(TextScanner& s, std::string_view& line, std::size_t& lineNo) {
  while (!s.atEnd()) {
    const char* start = s.p;
    s.skipLine();
    ++lineNo;
    std::string_view l(start, static_cast<std::size_t>(s.p - start));
    const std::size_t hash = l.find('#');
    if (hash != std::string_view::npos) l = l.substr(0, hash);
    std::size_t i = 0;
    while (i < l.size() && isSpace(l[i]))
      ++i;
    if (i < l.size()) {
      line = l.substr(i);
      return true;
    }
  }
  return false;
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  TextScanner t(line.data(), line.data() + line.size());
  while (true) {
    const std::string_view tok = t.token();
    if (tok.empty()) break;
    out.push_back(tok);
  }
  return out;
}

}  // namespace

TriangleMesh readOff(const fs::path& file, const std::string& bytes, MeshReadReport* report) {
  TextScanner s(bytes.data(), bytes.data() + bytes.size());
  std::size_t lineNo = 0;
  std::string_view line;
  if (!nextLine(s, line, lineNo)) throw InputError(file, "truncated header (no 'OFF' line)");
  std::vector<std::string_view> tok = tokens(line);
  std::string_view key = tok[0];
  bool hasColor = false, hasNormal = false;
  if (key.substr(0, 2) == "ST") key.remove_prefix(2);
  if (!key.empty() && key[0] == 'C') {
    hasColor = true;
    key.remove_prefix(1);
  }
  if (!key.empty() && key[0] == 'N') {
    hasNormal = true;
    key.remove_prefix(1);
  }
  if (key != "OFF") {
    if (key.find("OFF") != std::string_view::npos)
      throw InputError(file, "unsupported OFF variant " + shown(tok[0]) + " (4D or n-dimensional)");
    throw InputError(file, "not an OFF file (first line is " + shown(line) + ")");
  }
  if (tok.size() >= 2 && tok[1] == "BINARY") throw InputError(file, "binary OFF is not supported");
  std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
  if (counts.empty()) {
    if (!nextLine(s, line, lineNo))
      throw InputError(file, "truncated header (no vertex and face counts)");
    counts = tokens(line);
  }
  std::uint64_t nv = 0, nf = 0;
  if (counts.size() < 2 || !parseNumber(counts[0], nv) || !parseNumber(counts[1], nf))
    throw InputError(file,
                     "bad counts line (vertices faces edges) on line " + std::to_string(lineNo));
  // At least "0 0 0\n" per vertex and "3 0 1 2\n" per face: checked before
  // anything is reserved.
  const auto left =
      static_cast<long double>(bytes.size() - static_cast<std::size_t>(s.p - s.begin));
  if (6.0L * nv + 8.0L * nf > left + 1)
    throw InputError(file, "header declares " + std::to_string(nv) + " vertices and " +
                               std::to_string(nf) + " faces, more than the file holds");
  if (nv > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    throw InputError(file, "too many vertices (" + std::to_string(nv) + ")");

  TriangleMesh m;
  m.vertices.reserve(nv);
  if (hasNormal) m.normals.reserve(nv);
  if (hasColor) m.colors.reserve(nv);
  for (std::uint64_t i = 0; i < nv; ++i) {
    if (!nextLine(s, line, lineNo))
      throw InputError(file, "truncated body: the file ends at vertex " + std::to_string(i) +
                                 " of " + std::to_string(nv));
    tok = tokens(line);
    const std::size_t need = 3 + (hasNormal ? 3 : 0) + (hasColor ? 3 : 0);
    if (tok.size() < need)
      throw InputError(file, "vertex " + std::to_string(i) + " has " + std::to_string(tok.size()) +
                                 " values, needs " + std::to_string(need) + " (line " +
                                 std::to_string(lineNo) + ")");
    float v[9];
    for (std::size_t k = 0; k < need; ++k)
      if (!parseNumber(tok[k], v[k]))
        throw InputError(file,
                         "bad number " + shown(tok[k]) + " on line " + std::to_string(lineNo));
    m.vertices.emplace_back(v[0], v[1], v[2]);
    std::size_t at = 3;
    if (hasNormal) {
      m.normals.emplace_back(v[3], v[4], v[5]);
      at = 6;
    }
    if (hasColor) {
      // Integers are 0..255, decimals 0..1 (both appear in the wild).
      Rgb8 c;
      for (int k = 0; k < 3; ++k) {
        const bool decimal = tok[at + k].find('.') != std::string_view::npos;
        double x = decimal ? v[at + k] * 255.0 : v[at + k];
        x = std::clamp(x, 0.0, 255.0);
        c[k] = static_cast<std::uint8_t>(std::lround(x));
      }
      m.colors.push_back(c);
    }
  }
  m.faces.reserve(nf);
  std::size_t shortFaces = 0;
  for (std::uint64_t f = 0; f < nf; ++f) {
    if (!nextLine(s, line, lineNo))
      throw InputError(file, "truncated body: the file ends at face " + std::to_string(f) + " of " +
                                 std::to_string(nf));
    tok = tokens(line);
    std::uint64_t n = 0;
    if (!parseNumber(tok[0], n) || tok.size() < n + 1)
      throw InputError(file,
                       "bad face " + std::to_string(f) + " on line " + std::to_string(lineNo));
    if (n < 3) {
      ++shortFaces;
      continue;
    }
    int first = 0, prev = 0;
    for (std::uint64_t k = 0; k < n; ++k) {
      long long idx = 0;
      if (!parseNumber(tok[1 + k], idx))
        throw InputError(
            file, "bad vertex index " + shown(tok[1 + k]) + " on line " + std::to_string(lineNo));
      if (idx < 0 || idx > std::numeric_limits<int>::max()) idx = -1;  // finishMesh reports it
      const int i = static_cast<int>(idx);
      if (k == 0)
        first = i;
      else if (k >= 2)
        m.faces.emplace_back(first, prev, i);
      prev = i;
    }
  }
  if (shortFaces > 0)
    warn(report, file, std::to_string(shortFaces) + " faces with fewer than 3 vertices (skipped)");
  finishMesh(file, m, report);
  return m;
}

std::string writeOff(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  std::string out = mesh.hasColors() ? "COFF\n" : "OFF\n";
  if (!options.comment.empty()) {
    std::string c = options.comment;
    for (char& ch : c)
      if (ch == '\n' || ch == '\r') ch = ' ';
    out += "# " + c + "\n";
  }
  out += std::to_string(mesh.vertices.size()) + " " + std::to_string(mesh.faces.size()) + " 0\n";
  out.reserve(out.size() + mesh.vertices.size() * 40 + mesh.faces.size() * 24);
  const auto s = static_cast<float>(options.scale);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3f v = options.scale != 1.0 ? Vec3f(mesh.vertices[i] * s) : mesh.vertices[i];
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      appendFloat(out, v[k]);
    }
    if (mesh.hasColors()) {
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        appendInt(out, mesh.colors[i][k]);
      }
      out += " 255";
    }
    out += '\n';
  }
  for (const Vec3i& f : mesh.faces) {
    out += '3';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendInt(out, f[k]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace headscan::io_detail
