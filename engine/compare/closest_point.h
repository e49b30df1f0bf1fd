#pragma once
// Exact closest point on a triangle (Ericson, "Real-Time Collision
// Detection", 5.1.5: Voronoi regions of the vertices, edges and face).
// Internal to engine/compare; inline so that the BVH callback and the tests
// share one definition.

#include <Eigen/Core>
#include <algorithm>

namespace headscan::compare::detail {

/// Which feature of the triangle the closest point lies on.
enum class Feature { V0, V1, V2, E01, E12, E20, Face };

struct TrianglePoint {
  Eigen::Vector3d point;
  Feature feature;
};

/// Closest point of triangle (a, b, c) to p. Degenerate triangles (collinear
/// or coincident corners) are handled: the result is still a point of the
/// triangle's closed set, on one of its edges or corners.
inline TrianglePoint closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, Feature::V0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, Feature::V1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, Feature::E01};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, Feature::V2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, Feature::E20};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), Feature::E12};
  }
  const double sum = va + vb + vc;
  if (sum > 0.0) {
    const double v = vb / sum, w = vc / sum;
    return {a + ab * v + ac * w, Feature::Face};
  }
  // Zero area: the closest point is on one of the three segments.
  auto onSegment = [&p](const Eigen::Vector3d& s, const Eigen::Vector3d& e) {
    const Eigen::Vector3d d = e - s;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
    return Eigen::Vector3d(s + t * d);
  };
  TrianglePoint best{onSegment(a, b), Feature::E01};
  const Eigen::Vector3d q12 = onSegment(b, c), q20 = onSegment(c, a);
  if ((q12 - p).squaredNorm() < (best.point - p).squaredNorm()) best = {q12, Feature::E12};
  if ((q20 - p).squaredNorm() < (best.point - p).squaredNorm()) best = {q20, Feature::E20};
  return best;
}

}  // namespace headscan::compare::detail
