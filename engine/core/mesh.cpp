#include "engine/core/mesh.h"

#include <Eigen/Geometry>

namespace headscan {

AxisBox TriangleMesh::bounds() const {
  AxisBox box;
  for (const auto& v : vertices)
    box.extend(v.cast<double>());
  return box;
}

AxisBox PointCloud::bounds() const {
  AxisBox box;
  for (const auto& p : points)
    box.extend(p.cast<double>());
  return box;
}

void TriangleMesh::computeVertexNormals() {
  std::vector<Vec3d> acc(vertices.size(), Vec3d::Zero());
  for (const auto& f : faces) {
    const Vec3d a = vertices[f[0]].cast<double>();
    const Vec3d b = vertices[f[1]].cast<double>();
    const Vec3d c = vertices[f[2]].cast<double>();
    // The unnormalised cross product weights each face by twice its area.
    const Vec3d n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k)
      acc[f[k]] += n;
  }
  normals.resize(vertices.size());
  for (std::size_t i = 0; i < acc.size(); ++i) {
    const double len = acc[i].norm();
    normals[i] = len > 0 ? Vec3f((acc[i] / len).cast<float>()) : Vec3f::Zero();
  }
}

void TriangleMesh::transform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  for (auto& v : vertices)
    v = (rotation * v.cast<double>() + translation).cast<float>();
  for (auto& n : normals)
    n = (rotation * n.cast<double>()).cast<float>();
}

void TriangleMesh::scale(double factor) {
  for (auto& v : vertices)
    v = (v.cast<double>() * factor).cast<float>();
}

void TriangleMesh::append(const TriangleMesh& other) {
  if (vertices.empty()) {
    *this = other;
    return;
  }
  const int offset = static_cast<int>(vertices.size());
  const bool keepNormals = hasNormals() && other.hasNormals();
  const bool keepColors = hasColors() && other.hasColors();
  const bool keepQuality = hasQuality() && other.hasQuality();
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& f : other.faces)
    faces.push_back(f + Vec3i::Constant(offset));
  if (keepNormals)
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  else
    normals.clear();
  if (keepColors)
    colors.insert(colors.end(), other.colors.begin(), other.colors.end());
  else
    colors.clear();
  if (keepQuality)
    quality.insert(quality.end(), other.quality.begin(), other.quality.end());
  else
    quality.clear();
}

}  // namespace headscan
