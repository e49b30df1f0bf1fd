// Mesh statistics on meshes built in code, with answers known by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/io/mesh_stats.h"
#include "tests/engine/io/io_test_util.h"

namespace headscan {
namespace {

// The tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), faces outward.
TriangleMesh tetra(const Vec3f& offset = Vec3f::Zero()) {
  TriangleMesh m;
  m.vertices = {offset, offset + Vec3f(1, 0, 0), offset + Vec3f(0, 1, 0), offset + Vec3f(0, 0, 1)};
  m.faces = {Vec3i(0, 2, 1), Vec3i(0, 1, 3), Vec3i(0, 3, 2), Vec3i(1, 2, 3)};
  return m;
}

TEST(MeshStatsTest, TetrahedronAnalytic) {
  const MeshStats s = computeMeshStats(tetra());
  EXPECT_EQ(s.vertices, 4u);
  EXPECT_EQ(s.faces, 4u);
  EXPECT_NEAR(s.volume, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(s.area, 1.5 + std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.non_manifold_edges, 0u);
  EXPECT_EQ(s.non_manifold_vertices, 0u);
  EXPECT_EQ(s.inconsistent_orientation_edges, 0u);
  EXPECT_TRUE(s.watertight);
  EXPECT_NEAR(s.bounds.diagonal(), std::sqrt(3.0), 1e-12);
}

TEST(MeshStatsTest, VolumeIsTranslationInvariantAndSignedByOrientation) {
  TriangleMesh m = test::unitCube();
  for (auto& v : m.vertices)
    v += Vec3f(10, -20, 30);
  EXPECT_NEAR(computeMeshStats(m).volume, 1.0, 1e-9);
  for (auto& f : m.faces)
    std::swap(f[1], f[2]);
  const MeshStats s = computeMeshStats(m);
  EXPECT_NEAR(s.volume, -1.0, 1e-9);
  EXPECT_TRUE(s.watertight);  // consistently inside-out is still closed
}

TEST(MeshStatsTest, OpenFlippedNonManifoldAndBowTie) {
  TriangleMesh open = tetra();
  open.faces.pop_back();
  MeshStats s = computeMeshStats(open);
  EXPECT_EQ(s.boundary_edges, 3u);
  EXPECT_FALSE(s.watertight);

  TriangleMesh flipped = tetra();
  std::swap(flipped.faces[3][1], flipped.faces[3][2]);
  s = computeMeshStats(flipped);
  EXPECT_EQ(s.inconsistent_orientation_edges, 3u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_FALSE(s.watertight);

  // A fin: a third face on the edge (0,1) of the tetrahedron.
  TriangleMesh fin = tetra();
  fin.vertices.emplace_back(0.5f, -1.0f, 0.0f);
  fin.faces.emplace_back(0, 1, 4);
  s = computeMeshStats(fin);
  EXPECT_EQ(s.non_manifold_edges, 1u);
  EXPECT_EQ(s.boundary_edges, 2u);
  EXPECT_FALSE(s.watertight);

  // Two triangles touching at one vertex only: a bow tie, one component.
  TriangleMesh bow;
  bow.vertices = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(-1, 0, 0), Vec3f(0, -1, 0)};
  bow.faces = {Vec3i(0, 1, 2), Vec3i(0, 3, 4)};
  s = computeMeshStats(bow);
  EXPECT_EQ(s.non_manifold_vertices, 1u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.boundary_edges, 6u);
}

TEST(MeshStatsTest, ComponentsAndLabels) {
  TriangleMesh m = tetra();
  m.append(tetra(Vec3f(5, 0, 0)));
  m.append(test::unitCube());
  m.vertices.emplace_back(9.0f, 9.0f, 9.0f);  // isolated: no component
  const MeshStats s = computeMeshStats(m);
  EXPECT_EQ(s.components, 3u);
  EXPECT_NEAR(s.volume, 1.0 / 3.0 + 1.0, 1e-9);
  std::vector<int> labels;
  ASSERT_EQ(labelFaceComponents(m, labels), 3u);
  ASSERT_EQ(labels.size(), m.faces.size());
  for (int f = 0; f < 4; ++f)
    EXPECT_EQ(labels[f], 0);
  for (int f = 4; f < 8; ++f)
    EXPECT_EQ(labels[f], 1);
  for (std::size_t f = 8; f < labels.size(); ++f)
    EXPECT_EQ(labels[f], 2);
}

TEST(MeshStatsTest, DegenerateFaces) {
  TriangleMesh m = tetra();
  m.vertices.emplace_back(2.0f, 0.0f, 0.0f);  // collinear with 0 and 1
  m.faces.emplace_back(0, 1, 4);              // zero area
  m.faces.emplace_back(2, 2, 3);              // repeated index
  const MeshStats s = computeMeshStats(m);
  EXPECT_EQ(s.degenerate_faces, 2u);
}

TEST(MeshStatsTest, SphereApproachesAnalyticValues) {
  // A UV sphere of radius 2 with poles shared: watertight, genus 0.
  const int rings = 64, segs = 128;
  const double r = 2.0;
  TriangleMesh m;
  m.vertices.emplace_back(0.0f, 0.0f, static_cast<float>(r));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segs;
      m.vertices.emplace_back(static_cast<float>(r * std::sin(th) * std::cos(ph)),
                              static_cast<float>(r * std::sin(th) * std::sin(ph)),
                              static_cast<float>(r * std::cos(th)));
    }
  m.vertices.emplace_back(0.0f, 0.0f, static_cast<float>(-r));
  auto at = [&](int i, int j) { return 1 + (i - 1) * segs + (j % segs); };
  const int south = static_cast<int>(m.vertices.size()) - 1;
  for (int j = 0; j < segs; ++j) {
    m.faces.emplace_back(0, at(1, j), at(1, j + 1));
    for (int i = 1; i + 1 < rings; ++i) {
      m.faces.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
    m.faces.emplace_back(south, at(rings - 1, j + 1), at(rings - 1, j));
  }
  const MeshStats s = computeMeshStats(m);
  EXPECT_TRUE(s.watertight);
  EXPECT_EQ(s.non_manifold_vertices, 0u);
  EXPECT_NEAR(s.volume, 4.0 / 3.0 * M_PI * r * r * r, 0.01 * 33.5);
  EXPECT_NEAR(s.area, 4.0 * M_PI * r * r, 0.01 * 50.3);
  // Euler: V - E + F = 2 with E = 3F/2 for a closed triangle mesh.
  EXPECT_EQ(static_cast<long>(s.vertices) - static_cast<long>(3 * s.faces / 2) +
                static_cast<long>(s.faces),
            2);
}

}  // namespace
}  // namespace headscan
