#include "widgets/lod_proxy.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "engine/core/error.h"

namespace headscan::studio {

namespace {
// 21 bits per axis packs a cell into one 64-bit key; a grid never needs more
// (the cell size follows the target, not the input).
constexpr std::int64_t kAxisCells = std::int64_t(1) << 21;

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (std::uint64_t(x) << 42) | (std::uint64_t(y) << 21) | std::uint64_t(z);
}
}  // namespace

TriangleMesh makeInteractionProxy(const TriangleMesh& mesh, std::size_t target_triangles,
                                  const Progress& progress) {
  if (target_triangles == 0)
    throw InputError(std::string("interaction proxy"), "target_triangles is 0");
  const std::size_t nv = mesh.vertices.size();
  double area = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Vec3i& t = mesh.faces[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= nv)
        throw InputError(std::string("interaction proxy"),
                         "face " + std::to_string(f) + " indexes vertex " + std::to_string(t[k]) +
                             " of " + std::to_string(nv));
    const Vec3f& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    area += 0.5 * double((mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                             .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                             .norm());
  }
  if (mesh.faces.size() <= target_triangles || !(area > 0) || !std::isfinite(area)) return mesh;
  progress.checkCancelled();

  const AxisBox box = mesh.bounds();
  double h = std::sqrt(2.0 * area / double(target_triangles));
  // Never more cells along an axis than a key holds.
  h = std::max(h, box.size().maxCoeff() / double(kAxisCells - 1));
  const Vec3d origin = box.min;

  std::unordered_map<std::uint64_t, std::uint32_t> cells;
  cells.reserve(std::min(nv, target_triangles));
  std::vector<std::uint32_t> cellOf(nv);
  std::vector<Vec3d> sum;
  std::vector<Vec3d> colourSum;
  std::vector<Vec3f> normalSum;
  std::vector<std::uint32_t> members;
  const bool colours = mesh.hasColors();
  const bool normals = mesh.hasNormals();
  for (std::size_t i = 0; i < nv; ++i) {
    if ((i & 0xffff) == 0) {
      progress.checkCancelled();
      progress.report(0.5 * double(i) / double(nv), "Clustering vertices");
    }
    const Vec3d p = mesh.vertices[i].cast<double>();
    const Vec3d c = ((p - origin) / h).array().floor();
    const auto key = cellKey(std::clamp<std::int64_t>(std::int64_t(c.x()), 0, kAxisCells - 1),
                             std::clamp<std::int64_t>(std::int64_t(c.y()), 0, kAxisCells - 1),
                             std::clamp<std::int64_t>(std::int64_t(c.z()), 0, kAxisCells - 1));
    auto [it, inserted] = cells.try_emplace(key, static_cast<std::uint32_t>(sum.size()));
    if (inserted) {
      sum.emplace_back(Vec3d::Zero());
      members.push_back(0);
      if (colours) colourSum.emplace_back(Vec3d::Zero());
      if (normals) normalSum.emplace_back(Vec3f::Zero());
    }
    const std::uint32_t cell = it->second;
    cellOf[i] = cell;
    sum[cell] += p;
    ++members[cell];
    if (colours) colourSum[cell] += mesh.colors[i].cast<double>();
    if (normals) normalSum[cell] += mesh.normals[i];
  }

  TriangleMesh out;
  out.vertices.resize(sum.size());
  for (std::size_t c = 0; c < sum.size(); ++c)
    out.vertices[c] = (sum[c] / double(members[c])).cast<float>();
  if (colours) {
    out.colors.resize(sum.size());
    for (std::size_t c = 0; c < sum.size(); ++c)
      out.colors[c] = (colourSum[c] / double(members[c])).array().round().cast<std::uint8_t>();
  }

  // Triangles that keep three distinct cells, each once (the same triple
  // arrives from every fine triangle that spans those cells).
  const bool dedupe = sum.size() < std::size_t(kAxisCells);  // the key holds the triple
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(target_triangles * 2);
  out.faces.reserve(target_triangles * 2);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if ((f & 0xffff) == 0) {
      progress.checkCancelled();
      progress.report(0.5 + 0.5 * double(f) / double(mesh.faces.size()), "Linking cells");
    }
    const Vec3i& t = mesh.faces[f];
    const std::uint32_t a = cellOf[static_cast<std::size_t>(t[0])];
    const std::uint32_t b = cellOf[static_cast<std::size_t>(t[1])];
    const std::uint32_t c = cellOf[static_cast<std::size_t>(t[2])];
    if (a == b || b == c || a == c) continue;
    std::uint32_t s[3] = {a, b, c};
    std::sort(s, s + 3);
    // Orientation matters for lighting, so the key is the sorted triple but
    // the face keeps its winding.
    if (dedupe && !seen.insert(cellKey(s[0], s[1], s[2])).second) continue;
    out.faces.emplace_back(int(a), int(b), int(c));
  }

  out.normals.assign(out.vertices.size(), Vec3f::Zero());
  if (normals) {
    for (std::size_t c = 0; c < normalSum.size(); ++c)
      out.normals[c] = normalSum[c];
  } else {
    for (const Vec3i& t : out.faces) {
      const Vec3f& p0 = out.vertices[static_cast<std::size_t>(t[0])];
      const Vec3f n = (out.vertices[static_cast<std::size_t>(t[1])] - p0)
                          .cross(out.vertices[static_cast<std::size_t>(t[2])] - p0);
      for (int k = 0; k < 3; ++k)
        out.normals[static_cast<std::size_t>(t[k])] += n;  // area-weighted: |n| = 2 area
    }
  }
  for (Vec3f& n : out.normals) {
    const float len = n.norm();
    n = len > 0 ? Vec3f(n / len) : Vec3f(0, 0, 1);
  }
  return out;
}

}  // namespace headscan::studio
