// Wavefront OBJ: positions and faces. Comments, groups, smoothing groups and
// materials (mtllib/usemtl) are ignored; texture coordinates and normals in
// face corners (v/vt/vn, v//vn) are skipped; negative indices count back from
// the last vertex read; polygons are fan-triangulated. Own code rather than
// assimp: it is several times faster on the bundled heads and keeps the
// file's vertex order, which assimp does not.

#include <cmath>

#include "engine/core/error.h"
#include "engine/io/formats.h"
#include "engine/io/io_detail.h"

namespace headscan::io_detail {

TriangleMesh readObj(const fs::path& file, const std::string& bytes, MeshReadReport* report) {
  TriangleMesh m;
  std::vector<Vec3f> colors;  // the common "v x y z r g b" extension
  bool allColored = true;
  std::size_t shortFaces = 0;
  std::vector<int> poly;
  TextScanner s(bytes.data(), bytes.data() + bytes.size());
  std::size_t line = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(file, what + " on line " + std::to_string(line));
  };
  while (!s.atEnd()) {
    ++line;
    const std::string_view key = s.lineToken();
    if (key == "v") {
      float c[6];
      int n = 0;
      for (; n < 6; ++n) {
        const std::string_view t = s.lineToken();
        if (t.empty()) break;
        if (!parseNumber(t, c[n])) fail("bad vertex coordinate " + shown(t));
      }
      if (n < 3) fail("vertex with fewer than 3 coordinates");
      m.vertices.emplace_back(c[0], c[1], c[2]);
      if (n == 6)
        colors.emplace_back(c[3], c[4], c[5]);
      else
        allColored = false;
    } else if (key == "f") {
      poly.clear();
      const int nv = static_cast<int>(m.vertices.size());
      while (true) {
        const std::string_view t = s.lineToken();
        if (t.empty()) break;
        const std::size_t slash = t.find('/');
        const std::string_view head = t.substr(0, slash);
        long long idx = 0;
        if (!parseNumber(head, idx)) fail("bad face index " + shown(t));
        if (idx == 0) fail("face index 0 (OBJ indices start at 1)");
        // Negative: relative to the vertices read so far (-1 is the last one).
        const long long abs = idx > 0 ? idx - 1 : nv + idx;
        if (abs < 0 || abs > std::numeric_limits<int>::max())
          fail("face index " + std::to_string(idx) + " out of range");
        poly.push_back(static_cast<int>(abs));
      }
      if (poly.size() < 3) {
        ++shortFaces;
      } else {
        for (std::size_t k = 1; k + 1 < poly.size(); ++k)
          m.faces.emplace_back(poly[0], poly[k], poly[k + 1]);
      }
    }
    // Everything else (#, vt, vn, g, o, s, mtllib, usemtl, l, p) carries
    // nothing a triangle mesh keeps.
    s.skipLine();
  }
  if (allColored && !colors.empty() && colors.size() == m.vertices.size()) {
    m.colors.reserve(colors.size());
    for (const Vec3f& c : colors) {
      const Vec3f k = (c * 255.0f).cwiseMax(0.0f).cwiseMin(255.0f);
      m.colors.emplace_back(static_cast<std::uint8_t>(std::lround(k.x())),
                            static_cast<std::uint8_t>(std::lround(k.y())),
                            static_cast<std::uint8_t>(std::lround(k.z())));
    }
  }
  if (shortFaces > 0)
    warn(report, file, std::to_string(shortFaces) + " faces with fewer than 3 vertices (skipped)");
  finishMesh(file, m, report);
  return m;
}

std::string writeObj(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  std::string out = "# written by headscan\n";
  if (!options.comment.empty()) {
    std::string c = options.comment;
    for (char& ch : c)
      if (ch == '\n' || ch == '\r') ch = ' ';
    out += "# " + c + "\n";
  }
  out.reserve(out.size() + mesh.vertices.size() * 40 + mesh.faces.size() * 24);
  const auto s = static_cast<float>(options.scale);
  const bool colors = mesh.hasColors();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3f v = options.scale != 1.0 ? Vec3f(mesh.vertices[i] * s) : mesh.vertices[i];
    out += 'v';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendFloat(out, v[k]);
    }
    if (colors)
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        appendFloat(out, static_cast<float>(mesh.colors[i][k]) / 255.0f);
      }
    out += '\n';
  }
  for (const Vec3i& f : mesh.faces) {
    out += 'f';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendInt(out, static_cast<long long>(f[k]) + 1);
    }
    out += '\n';
  }
  return out;
}

}  // namespace headscan::io_detail
