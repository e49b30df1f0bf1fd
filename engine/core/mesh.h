#pragma once
// The indexed triangle mesh and the point cloud every stage passes around.
// Positions are metres unless the file they came from says otherwise (a mesh
// read from a file keeps the file's units; see io/mesh_io.h).

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace headscan {

using Vec3f = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;
using Vec3i = Eigen::Vector3i;
using Rgb8 = Eigen::Matrix<std::uint8_t, 3, 1>;

struct AxisBox {
  Vec3d min{Vec3d::Constant(std::numeric_limits<double>::infinity())};
  Vec3d max{Vec3d::Constant(-std::numeric_limits<double>::infinity())};

  bool empty() const { return (max.array() < min.array()).any(); }
  void extend(const Vec3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  Vec3d size() const { return empty() ? Vec3d::Zero() : Vec3d(max - min); }
  double diagonal() const { return size().norm(); }
  Vec3d center() const { return 0.5 * (min + max); }
};

/// Indexed triangle mesh. `normals` and `colors` are per vertex and either
/// empty or the same length as `vertices`; `quality` likewise (a scalar per
/// vertex, e.g. a distance for a colour map).
struct TriangleMesh {
  std::vector<Vec3f> vertices;
  std::vector<Vec3i> faces;
  std::vector<Vec3f> normals;
  std::vector<Rgb8> colors;
  std::vector<float> quality;

  bool empty() const { return faces.empty(); }
  bool hasNormals() const { return !normals.empty() && normals.size() == vertices.size(); }
  bool hasColors() const { return !colors.empty() && colors.size() == vertices.size(); }
  bool hasQuality() const { return !quality.empty() && quality.size() == vertices.size(); }

  AxisBox bounds() const;
  /// Area-weighted vertex normals, normalised (zero for isolated vertices).
  void computeVertexNormals();
  /// Applies p' = R p + t (normals rotated).
  void transform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);
  void scale(double factor);
  /// Appends `other` (its faces re-indexed); attributes kept only when both have them.
  void append(const TriangleMesh& other);
};

/// Unorganised point cloud; attributes per point, each empty or full length.
struct PointCloud {
  std::vector<Vec3f> points;
  std::vector<Vec3f> normals;
  std::vector<Rgb8> colors;

  bool empty() const { return points.empty(); }
  bool hasNormals() const { return !normals.empty() && normals.size() == points.size(); }
  bool hasColors() const { return !colors.empty() && colors.size() == points.size(); }
  AxisBox bounds() const;
};

}  // namespace headscan
