// fillHoles on spheres with caps cut off: the faired patch closes the hole
// on the sphere's curvature, outward, and holes over the size limit or bad
// input are left alone or named.

#include "engine/meshing/hole_filling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "engine/meshing/primitives.h"
#include "tests/engine/meshing/mesh_topology.h"

namespace headscan {
namespace {

constexpr double kR = 0.1;

// An icosphere of radius kR without the faces whose centroid lies beyond
// `cut` along `axis` (a round hole; two with `both`).
TriangleMesh sphereWithCap(const Eigen::Vector3d& axis, double cut, bool both = false) {
  TriangleMesh m = icosphere(5, kR);
  std::vector<Vec3i> faces;
  for (const auto& f : m.faces) {
    const Eigen::Vector3d c =
        (m.vertices[f[0]] + m.vertices[f[1]] + m.vertices[f[2]]).cast<double>() / 3.0;
    const double along = c.dot(axis);
    if (along > cut || (both && along < -cut)) continue;
    faces.push_back(f);
  }
  m.faces = faces;
  return m;
}

TEST(HoleFilling, ClosesACapOnTheSphereAndOutward) {
  TriangleMesh m = sphereWithCap(Eigen::Vector3d::UnitZ(), 0.7 * kR);
  ASSERT_GT(test::computeTopology(m).boundary_edges, 0u);
  const std::size_t faces0 = m.faces.size(), vertices0 = m.vertices.size();
  HoleFillParams p;
  p.max_diameter = 2 * kR;
  const HoleFillReport r = fillHoles(m, p);
  EXPECT_EQ(r.holes, 1u);
  EXPECT_EQ(r.filled, 1u);
  EXPECT_EQ(m.faces.size(), faces0 + r.faces_added);
  EXPECT_EQ(m.vertices.size(), vertices0 + r.vertices_added);
  const test::Topology t = test::computeTopology(m);
  EXPECT_TRUE(t.closedManifold()) << t.boundary_edges << " boundary, " << t.misoriented_edges
                                  << " misoriented";
  // The cap is a spherical cap of height 0.3 r: a flat lid would lie 0.3 r
  // inside at its centre; the faired patch follows the curvature to a third
  // of that.
  // (Measured: 0.086 r inside at worst, with uniform umbrella weights.)
  double worst = 0;
  for (std::size_t i = vertices0; i < m.vertices.size(); ++i)
    worst = std::max(worst, std::fabs(m.vertices[i].cast<double>().norm() - kR));
  EXPECT_LT(worst, 0.1 * kR);
  // The patch's faces face out like the sphere's.
  for (std::size_t i = faces0; i < m.faces.size(); ++i) {
    const auto& f = m.faces[i];
    const Eigen::Vector3d a = m.vertices[f[0]].cast<double>(), b = m.vertices[f[1]].cast<double>(),
                          c = m.vertices[f[2]].cast<double>();
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0.0) << "face " << i;
  }
  // Area within 2 % of the whole sphere's.
  EXPECT_NEAR(t.area, 4 * std::numbers::pi * kR * kR, 0.02 * 4 * std::numbers::pi * kR * kR);
}

TEST(HoleFilling, LeavesHolesOverTheLimitOpen) {
  TriangleMesh m = sphereWithCap(Eigen::Vector3d::UnitX(), 0.5 * kR, true);
  const std::size_t faces0 = m.faces.size(), vertices0 = m.vertices.size();
  HoleFillParams p;
  // Each hole is 2 r sin(60 deg) = 0.17 m across.
  p.max_diameter = 0.1;
  HoleFillReport r = fillHoles(m, p);
  EXPECT_EQ(r.holes, 2u);
  EXPECT_EQ(r.filled, 0u);
  EXPECT_EQ(r.skipped_large, 2u);
  EXPECT_EQ(m.faces.size(), faces0);
  EXPECT_EQ(m.vertices.size(), vertices0);
  p.max_diameter = 0.2;
  r = fillHoles(m, p);
  EXPECT_EQ(r.filled, 2u);
  EXPECT_TRUE(test::computeTopology(m).closedManifold());
  // 0 fills nothing.
  TriangleMesh open = sphereWithCap(Eigen::Vector3d::UnitZ(), 0.7 * kR);
  const std::size_t open_faces = open.faces.size();
  EXPECT_EQ(fillHoles(open, HoleFillParams{}).filled, 0u);
  EXPECT_EQ(open.faces.size(), open_faces);
}

TEST(HoleFilling, UnfairedPatchIsFlatBetweenTheLoop) {
  TriangleMesh m = sphereWithCap(Eigen::Vector3d::UnitZ(), 0.7 * kR);
  const std::size_t vertices0 = m.vertices.size();
  HoleFillParams p;
  p.max_diameter = 2 * kR;
  p.fair = false;
  fillHoles(m, p);
  ASSERT_GT(m.vertices.size(), vertices0);
  // The refined triangulation stays in the plane of the loop (z about 0.7 r).
  for (std::size_t i = vertices0; i < m.vertices.size(); ++i)
    EXPECT_LT(m.vertices[i].z(), 0.75 * kR);
  EXPECT_TRUE(test::computeTopology(m).closedManifold());
}

TEST(HoleFilling, BadInputIsNamed) {
  TriangleMesh m = sphereWithCap(Eigen::Vector3d::UnitZ(), 0.7 * kR);
  HoleFillParams p;
  p.max_diameter = -1;
  EXPECT_THROW(fillHoles(m, p), InputError);
  p.max_diameter = std::nan("");
  EXPECT_THROW(fillHoles(m, p), InputError);
  p.max_diameter = 0.2;
  p.max_boundary_edges = 2;
  EXPECT_THROW(fillHoles(m, p), InputError);
  p.max_boundary_edges = 600;
  m.faces.push_back(Vec3i(0, 1, static_cast<int>(m.vertices.size())));
  try {
    fillHoles(m, p);
    ADD_FAILURE() << "a face past the vertices was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("indexes vertex"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace headscan
